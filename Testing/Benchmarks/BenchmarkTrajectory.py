"""Animation: the time from a frame change to the finished ConeTraced image, per stage, for a
trajectory read by particleao.TrajectoryReader (MDAnalysis) and drawn by vtkParticleAOMapper.

    PYTHONPATH=build/lib/python3/dist-packages Utilities/with-xvfb.sh /usr/bin/python3 \\
        Testing/Benchmarks/BenchmarkTrajectory.py [--data Data] [--size 800]

Data/adk_oplsaa.gro + .xtc (47,681 atoms, 10 frames), copied to a temporary folder (MDAnalysis
writes an offsets cache beside the trajectory). Each frame: read (UpdateTimeStep), then one
Render split by the mapper's MeasureTimes (G-buffer, scene build: hash grid + density pyramid,
AO, shade). Prints a table (ms) and the medians.
"""
import argparse
import os
import shutil
import statistics
import sys
import tempfile
import time

import particleao


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--data", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data"))
    p.add_argument("--size", type=int, default=800)
    args = p.parse_args()
    tmp = tempfile.mkdtemp()
    try:
        for name in ("adk_oplsaa.gro", "adk_oplsaa.xtc"):
            shutil.copy(os.path.join(args.data, name), tmp)
        reader = particleao.TrajectoryReader()
        reader.SetFileName(os.path.join(tmp, "adk_oplsaa.gro"))
        reader.SetTrajectoryFileName(os.path.join(tmp, "adk_oplsaa.xtc"))
        t = time.perf_counter()
        reader.UpdateInformation()
        open_ms = 1e3 * (time.perf_counter() - t)
        times = [reader.GetFrameTime(i) for i in range(reader.GetNumberOfFrames())]
        t = time.perf_counter()
        reader.UpdateTimeStep(times[0])
        first_ms = 1e3 * (time.perf_counter() - t)
        mapper = particleao.vtkParticleAOMapper()
        mapper.SetInputConnection(reader.GetOutputPort())
        mapper.SetAOModeToConeTraced()
        mapper.SetMeasureTimes(True)
        mapper.ScalarVisibilityOff()
        view = particleao.OffscreenView(mapper, (args.size, args.size))
        view.renderer.ResetCamera()
        win = view.window
        t = time.perf_counter()
        win.Render()
        renderer = [l for l in win.ReportCapabilities().splitlines() if "renderer string" in l]
        print(f"# {reader.GetOutput().GetNumberOfPoints()} atoms, {len(times)} frames, {args.size}x{args.size}; "
              f"{renderer[0].strip() if renderer else 'unknown renderer'}; scene density on the "
              f"{'CPU' if mapper.GetSceneDensityOnCPU() else 'GPU'}")
        print(f"# open (MDAnalysis import, topology, frame times): {open_ms:.0f} ms; first frame with "
              f"the static arrays: {first_ms:.0f} ms; first render (shaders, GL objects): "
              f"{1e3 * (time.perf_counter() - t):.0f} ms")
        print("| frame | read | render | G-buffer | scene build | AO | shade | frame total |")
        print("|---|---:|---:|---:|---:|---:|---:|---:|")
        rows = []
        for i in list(range(1, len(times))) + [0]:
            t0 = time.perf_counter()
            reader.UpdateTimeStep(times[i])
            reader.GetOutput().GetNumberOfPoints()
            t1 = time.perf_counter()
            win.Render()
            t2 = time.perf_counter()
            row = (1e3 * (t1 - t0), 1e3 * (t2 - t1), mapper.GetGBufferTime(), mapper.GetSceneBuildTime(),
                   mapper.GetAOTime(), mapper.GetShadeTime(), 1e3 * (t2 - t0))
            rows.append(row)
            print(f"| {i} | " + " | ".join(f"{v:.0f}" for v in row) + " |")
        print("| median | " + " | ".join(f"{statistics.median(r[k] for r in rows):.0f}" for k in range(7)) + " |")
    finally:
        shutil.rmtree(tmp)


if __name__ == "__main__":
    sys.exit(main())
