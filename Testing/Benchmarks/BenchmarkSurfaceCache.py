"""ConeTraced frame time with and without vtkParticleAOMapper's surface cache
(SetSurfaceCacheResolution), against vtkOpenGLSphereMapper + vtkSSAOPass (kernel 32), all on one
camera that turns between frames, as a user turning the view does.

    PYTHONPATH=build/lib/python3/dist-packages Utilities/with-xvfb.sh /usr/bin/python3 \\
        Testing/Benchmarks/BenchmarkSurfaceCache.py [--resolutions 0,16,32] [--steps 2,10] \\
        [--frames 5] [--size 1024] [--data Data/1tii.pdb] [--view 35,25,20]

Resolution 0 is the mapper without the cache (its sparse estimate). Each resolution has its own
mapper and window; every window and the SSAO-32 window share the camera. For each step (degrees
of azimuth, and half of it in elevation, per frame) the camera turns `frames` times; each turn
renders every window once, each render ending with a pixel read. "cold": a frame right after the
cache was cleared (the mapper marked modified: what a new time step or a changed setting costs);
"warm": a frame after a turn, the cache kept from the frames before (texels: those it estimated).
Medians over the frames.
"""
import argparse
import os
import statistics
import sys
import time

import vtk

import particleao

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, HERE)
from benchlib.scenes import ReadPolyData  # noqa: E402  (through the project's readers)
from benchlib.ssao import ambient_white, ssao_pass, white_spheres  # noqa: E402


def timed(window, before=None):
    if before:
        before()
    t = time.perf_counter()
    window.Render()
    window.GetPixelData(0, 0, 0, 0, 0, vtk.vtkUnsignedCharArray(), 0)  # waits for the GPU
    return 1000.0 * (time.perf_counter() - t)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--resolutions", default="0,16,32")
    p.add_argument("--steps", default="2,10")
    p.add_argument("--frames", type=int, default=5)
    p.add_argument("--data", default=os.path.join(HERE, "..", "..", "Data", "1tii.pdb"))
    p.add_argument("--size", type=int, default=1024)
    p.add_argument("--view", default="35,25,20", help="azimuth,elevation,roll from VTK's default view")
    args = p.parse_args()
    resolutions = [int(v) for v in args.resolutions.split(",")]
    steps = [float(v) for v in args.steps.split(",")]
    poly = ReadPolyData(args.data)
    view = [float(v) for v in args.view.split(",")]
    ours = {}
    camera = None
    for e in resolutions:
        mapper = particleao.vtkParticleAOMapper()
        mapper.SetInputData(poly)
        mapper.SetAOOnly(True)
        mapper.SetAOModeToConeTraced()
        mapper.SetSurfaceCacheResolution(e)
        window = particleao.OffscreenView(mapper, (args.size, args.size), background=(0, 0, 0))
        if camera is None:
            window.turn(*view, zoom=1.4)
            camera = window.renderer.GetActiveCamera()
        else:
            window.renderer.SetActiveCamera(camera)
        window.renderer.ResetCameraClippingRange()
        window.window.Render()  # the scene and the shaders
        ours[e] = (mapper, window)
    radius = ours[resolutions[0]][0].GetAORadiusUsed()
    ssao_view = particleao.OffscreenView(white_spheres(poly), (args.size, args.size), background=(0, 0, 0))
    ambient_white(ssao_view.actor, ssao_view.renderer)
    ssao_view.renderer.SetActiveCamera(camera)
    ssao = ssao_pass(radius, 32)
    ssao_view.renderer.SetPass(ssao)
    ssao_view.window.Render()

    cold = {e: [] for e in resolutions}
    warm = {(e, s): [] for e in resolutions for s in steps}
    texels = {(e, s): [] for e in resolutions for s in steps}
    ssao_ms = {s: [] for s in steps}
    def turn_and_time(s):
        """The camera turned by step s; every window rendered once (a warm frame), then SSAO-32."""
        camera.Azimuth(s)
        camera.Elevation(0.5 * s)
        camera.OrthogonalizeViewUp()
        for e in resolutions:
            mapper, window = ours[e]
            window.renderer.ResetCameraClippingRange()
            warm[(e, s)].append(timed(window.window))
            texels[(e, s)].append(mapper.GetSurfaceCacheTexelsEstimated())
        ssao_view.renderer.ResetCameraClippingRange()
        ssao_ms[s].append(timed(ssao_view.window, ssao.Modified))

    for s in steps:
        for _ in range(args.frames):  # a cold frame, then a turn: a cache one frame old
            for e in resolutions:
                mapper, window = ours[e]
                cold[e].append(timed(window.window, mapper.Modified))
            turn_and_time(s)
        for _ in range(args.frames):  # then turns in a row
            turn_and_time(s)
    ssao_all = statistics.median([t for s in steps for t in ssao_ms[s]])
    print(f"# {os.path.basename(args.data)}: {poly.GetNumberOfPoints()} particles, {args.size}x{args.size}, "
          f"view {args.view}, {args.frames} frames per row, AO radius {radius:.3g}; "
          f"SSAO-32 median {ssao_all:.0f} ms")
    print("| SurfaceCacheResolution | frame | ms (median) | / SSAO-32 (same frames) | texels estimated (median) |")
    print("|---:|---|---:|---:|---:|")
    for e in resolutions:
        ms = statistics.median(cold[e])
        print(f"| {e} | cold (cache cleared) | {ms:.0f} | {ms / ssao_all:.2f} | - |")
        for s in steps:
            ms = statistics.median(warm[(e, s)])
            ref = statistics.median(ssao_ms[s])
            tx = statistics.median(texels[(e, s)]) if e > 0 else 0
            print(f"| {e} | warm, turned {s:g} deg per frame | {ms:.0f} | {ms / ref:.2f} | "
                  f"{tx:.0f} |")
    print(f"| vtkSSAOPass kernel 32 | every frame | {ssao_all:.0f} | 1.00 | - |")


if __name__ == "__main__":
    main()
