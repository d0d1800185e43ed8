"""ConeTraced frame time with and without vtkParticleAOMapper's surface cache
(SetSurfaceCacheResolution), in still and in interactive renders (SurfaceCacheInteractiveTexels),
against vtkOpenGLSphereMapper + vtkSSAOPass (kernel 32), all on one camera that turns between
frames, as a user turning the view does.

    PYTHONPATH=build/lib/python3/dist-packages Utilities/with-xvfb.sh /usr/bin/python3 \\
        Testing/Benchmarks/BenchmarkSurfaceCache.py [--resolutions 0,16,32] [--budgets still,32768]
        [--steps 2,10] [--frames 5] [--size 1024] [--data Data/1tii.pdb] [--view 35,25,20]

Each configuration (a resolution, and "still" or an interactive budget of texels) has its own
mapper and window; every window and the SSAO-32 window share the camera. "still": the window's
DesiredUpdateRate is VTK's still rate (a script's render, or the one ending an interaction); a
budget N: the window asks for 15 frames a second (what vtkRenderWindowInteractor sets while the
user drags), the mapper's SurfaceCacheInteractiveTexels is N. Resolution 0 is the mapper without
the cache (its sparse estimate), still only. For each step (degrees of azimuth, and half of it in
elevation, per frame) the camera turns `frames` times; each turn renders every window once, each
render ending with a pixel read. "first": the render right after a change (the mapper marked
modified: what a changed setting costs; a still render then takes the sparse estimate, an
interactive one fills what its budget allows), each followed by "cold": a turn, the cache empty
before it (a still render fills it); "Play": frames each after the input was marked modified
(new data: the scene is built again), with no turn between them (an animation's time steps);
"warm": a frame after a turn, the cache kept from the frames before (texels: those it
estimated). For an interactive
configuration the cold frame's A is compared, untimed, with the A it converges to when the
camera stays (renders until IsConverged(): how many, and the RMS and largest difference of the
8-bit grey). Medians over the frames.
"""
import argparse
import os
import statistics
import sys
import time

import numpy as np
import vtk
from vtkmodules.util.numpy_support import vtk_to_numpy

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


def grey(window):
    """The window's grey level (AOOnly: A) as floats in [0, 1]."""
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    return vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())[:, 0].astype(float) / 255.0


def converge_from_cold(mapper, window):
    """Untimed: a cold interactive frame against the A it converges to with the camera still."""
    mapper.Modified()
    window.Render()
    first = grey(window)
    renders = 1
    while not mapper.IsConverged():
        window.Render()
        renders += 1
    last = grey(window)
    return renders, float(np.sqrt(np.mean((first - last) ** 2))), float(np.abs(first - last).max())


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--resolutions", default="0,16,32")
    p.add_argument("--budgets", default="still,32768", help="still, and interactive texel budgets")
    p.add_argument("--steps", default="2,10")
    p.add_argument("--frames", type=int, default=5)
    p.add_argument("--data", default=os.path.join(HERE, "..", "..", "Data", "1tii.pdb"))
    p.add_argument("--size", type=int, default=1024)
    p.add_argument("--view", default="35,25,20", help="azimuth,elevation,roll from VTK's default view")
    args = p.parse_args()
    budgets = [0 if b == "still" else int(b) for b in args.budgets.split(",")]
    configs = [(e, b) for e in (int(v) for v in args.resolutions.split(",")) for b in budgets
               if e > 0 or b == 0]
    steps = [float(v) for v in args.steps.split(",")]
    poly = ReadPolyData(args.data)
    view = [float(v) for v in args.view.split(",")]
    ours = {}
    camera = None
    for e, b in configs:
        mapper = particleao.vtkParticleAOMapper()
        mapper.SetInputData(poly)
        mapper.SetAOOnly(True)
        mapper.SetAOModeToConeTraced()
        mapper.SetSurfaceCacheResolution(e)
        mapper.SetSurfaceCacheInteractiveTexels(b)
        window = particleao.OffscreenView(mapper, (args.size, args.size), background=(0, 0, 0))
        if camera is None:
            window.turn(*view, zoom=1.4)
            camera = window.renderer.GetActiveCamera()
        else:
            window.renderer.SetActiveCamera(camera)
        window.renderer.ResetCameraClippingRange()
        window.window.Render()  # the scene and the shaders, at the still rate
        if b > 0:
            window.window.SetDesiredUpdateRate(15.0)
        ours[(e, b)] = (mapper, window)
    radius = ours[configs[0]][0].GetAORadiusUsed()
    ssao_view = particleao.OffscreenView(white_spheres(poly), (args.size, args.size), background=(0, 0, 0))
    ambient_white(ssao_view.actor, ssao_view.renderer)
    ssao_view.renderer.SetActiveCamera(camera)
    ssao = ssao_pass(radius, 32)
    ssao_view.renderer.SetPass(ssao)
    ssao_view.window.Render()

    first = {c: [] for c in configs}
    first_texels = {c: [] for c in configs}
    cold = {(c, s): [] for c in configs for s in steps}
    cold_texels = {(c, s): [] for c in configs for s in steps}
    warm = {(c, s): [] for c in configs for s in steps}
    texels = {(c, s): [] for c in configs for s in steps}
    ssao_ms = {s: [] for s in steps}
    def turn_and_time(s, times, counts):
        """The camera turned by step s; every window rendered once, then SSAO-32."""
        camera.Azimuth(s)
        camera.Elevation(0.5 * s)
        camera.OrthogonalizeViewUp()
        for c in configs:
            mapper, window = ours[c]
            window.renderer.ResetCameraClippingRange()
            times[(c, s)].append(timed(window.window))
            counts[(c, s)].append(mapper.GetSurfaceCacheTexelsEstimated())
        ssao_view.renderer.ResetCameraClippingRange()
        ssao_ms[s].append(timed(ssao_view.window, ssao.Modified))

    for s in steps:
        for _ in range(args.frames):  # a change and its render, then a turn: the cache filled
            for c in configs:
                mapper, window = ours[c]
                first[c].append(timed(window.window, mapper.Modified))
                first_texels[c].append(mapper.GetSurfaceCacheTexelsEstimated())
            turn_and_time(s, cold, cold_texels)
        for _ in range(args.frames):  # then turns in a row
            turn_and_time(s, warm, texels)
    # Play: new input data at every frame (the points marked modified, as a reader's new time
    # step: the scene is built again), the camera still; the first such frame follows a turn
    # and is left out.
    play = {c: [] for c in configs}
    play_ssao = []
    for i in range(args.frames + 1):
        poly.Modified()
        for c in configs:
            ms = timed(ours[c][1].window)
            if i > 0:
                play[c].append(ms)
        ms = timed(ssao_view.window, ssao.Modified)
        if i > 0:
            play_ssao.append(ms)
    settle = {c: converge_from_cold(ours[c][0], ours[c][1].window) for c in configs if c[1] > 0}
    ssao_all = statistics.median([t for s in steps for t in ssao_ms[s]])
    print(f"# {os.path.basename(args.data)}: {poly.GetNumberOfPoints()} particles, {args.size}x{args.size}, "
          f"view {args.view}, {args.frames} frames per row, AO radius {radius:.3g}; "
          f"SSAO-32 median {ssao_all:.0f} ms")
    print("| SurfaceCacheResolution | renders | frame | ms (median) | / SSAO-32 (same frames) | "
          "texels estimated (median) |")
    print("|---:|---|---|---:|---:|---:|")
    for c in configs:
        e, b = c
        kind = "still" if b == 0 else f"interactive, {b} texels"
        ms = statistics.median(first[c])
        tx = f"{statistics.median(first_texels[c]):.0f}" if e > 0 else "-"
        print(f"| {e} | {kind} | first render after a change | {ms:.0f} | {ms / ssao_all:.2f} | {tx} |")
        for s in steps:
            ms = statistics.median(cold[(c, s)])
            tx = f"{statistics.median(cold_texels[(c, s)]):.0f}" if e > 0 else "-"
            print(f"| {e} | {kind} | cold: the turn after it, {s:g} deg | {ms:.0f} | "
                  f"{ms / statistics.median(ssao_ms[s]):.2f} | {tx} |")
        ms = statistics.median(play[c])
        print(f"| {e} | {kind} | Play (new data every frame) | {ms:.0f} | "
              f"{ms / statistics.median(play_ssao):.2f} | - |")
        for s in steps:
            ms = statistics.median(warm[(c, s)])
            ref = statistics.median(ssao_ms[s])
            tx = statistics.median(texels[(c, s)]) if e > 0 else 0
            print(f"| {e} | {kind} | warm, turned {s:g} deg per frame | {ms:.0f} | {ms / ref:.2f} | "
                  f"{tx:.0f} |")
    print(f"| vtkSSAOPass kernel 32 | - | every frame | {ssao_all:.0f} | 1.00 | - |")
    for (e, b), (renders, rms, largest) in settle.items():
        print(f"# {e}, interactive, {b} texels: a cold frame converges in {renders} renders of a still "
              f"camera; its A against the converged A: RMS {rms:.4f}, largest {largest:.3f}")


if __name__ == "__main__":
    main()
