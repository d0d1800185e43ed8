"""ConeTraced frame time against one vtkParticleAOMapper setting, timed in turns with VTK's
vtkOpenGLSphereMapper + vtkSSAOPass (kernel 32) on the same view: the ratio to SSAO-32 that
issue 18 bounds, without the references of BenchmarkAO.py (for accuracy, see
`TestAOAccuracy.py ... --cone-only --set Setter=value`).

    PYTHONPATH=build/lib/python3/dist-packages Utilities/with-xvfb.sh /usr/bin/python3 \\
        Testing/Benchmarks/BenchmarkAOSetting.py NearFieldRays 0,1,8,16,32 [--size 1024] \\
        [--turns 5] [--data Data/1tii.pdb] [--view 35,25,20]

Each value has its own mapper and window, its GPU scene built once before the turns (so that a
setting that rebuilds the scene, ConePyramid or VoxelResolution, is timed by its frames; the
build, measured with MeasureTimes at the first render, is its own column). Each turn renders
every value once (the AO recomputed: the mapper is marked modified) and SSAO-32 once, each ending
with a pixel read; the table gives medians over the turns. Values with a "." are floats, else
integers.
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


def timed(window, before):
    before()
    t = time.perf_counter()
    window.Render()
    window.GetPixelData(0, 0, 0, 0, 0, vtk.vtkUnsignedCharArray(), 0)  # waits for the GPU
    return 1000.0 * (time.perf_counter() - t)


def ssao_view(poly, size, camera, radius):
    """vtkOpenGLSphereMapper + vtkSSAOPass (kernel 32) on `camera` (benchlib/ssao.py)."""
    view = particleao.OffscreenView(white_spheres(poly), (size, size), background=(0, 0, 0))
    ambient_white(view.actor, view.renderer)
    view.renderer.SetActiveCamera(camera)
    ssao = ssao_pass(radius, 32)
    view.renderer.SetPass(ssao)
    return view, ssao


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("setting", help="a vtkParticleAOMapper setter without Set, e.g. NearFieldLength")
    p.add_argument("values", help="comma-separated values")
    p.add_argument("--data", default=os.path.join(HERE, "..", "..", "Data", "1tii.pdb"))
    p.add_argument("--size", type=int, default=1024)
    p.add_argument("--turns", type=int, default=5)
    p.add_argument("--view", default="35,25,20", help="azimuth,elevation,roll from VTK's default view")
    args = p.parse_args()
    values = [float(v) if "." in v else int(v) for v in args.values.split(",")]
    poly = ReadPolyData(args.data)
    view = [float(v) for v in args.view.split(",")]
    ours = {}  # value -> (mapper, view): one per value, each built for its value
    builds = {}
    for v in values:  # build every variant's scene and compile its shader before timing
        mapper = particleao.vtkParticleAOMapper()
        mapper.SetInputData(poly)
        mapper.SetAOOnly(True)
        mapper.SetAOModeToConeTraced()
        mapper.SetMeasureTimes(True)
        getattr(mapper, "Set" + args.setting)(v)
        window = particleao.OffscreenView(mapper, (args.size, args.size), background=(0, 0, 0))
        window.turn(*view, zoom=1.4)
        window.renderer.ResetCameraClippingRange()
        window.window.Render()
        builds[v] = mapper.GetSceneBuildTime()
        mapper.SetMeasureTimes(False)
        ours[v] = (mapper, window)
    mapper = ours[values[0]][0]
    vtk_view, ssao = ssao_view(poly, args.size, ours[values[0]][1].renderer.GetActiveCamera(),
                               mapper.GetAORadiusUsed())
    vtk_view.window.Render()
    times = {v: [] for v in values}
    ssao_times = []
    for _ in range(args.turns):
        for v in values:
            times[v].append(timed(ours[v][1].window, ours[v][0].Modified))
        ssao_times.append(timed(vtk_view.window, ssao.Modified))
    ssao_ms = statistics.median(ssao_times)
    print(f"# {os.path.basename(args.data)}: {poly.GetNumberOfPoints()} particles, {args.size}x{args.size}, "
          f"view {args.view}, {args.turns} turns, AO radius {mapper.GetAORadiusUsed():.3g}")
    print(f"| {args.setting} | frame ms (median) | / SSAO-32 | scene build ms (once) |")
    print("|---|---:|---:|---:|")
    for v in values:
        ms = statistics.median(times[v])
        print(f"| {v} | {ms:.0f} | {ms / ssao_ms:.2f} | {builds[v]:.0f} |")
    print(f"| vtkSSAOPass kernel 32 | {ssao_ms:.0f} | 1.00 | - |")


if __name__ == "__main__":
    main()
