#!/usr/bin/env python3
"""Benchmark of vtkParticleVoxelizer: gather against scatter, against its peers, time against error.

A program run by hand (not a test). Each part is a file of voxelizerparts/ (their shared state:
voxelizerparts/bench.py; scenes, timing and peers: benchlib/). Parts (--parts, comma-separated;
default all but 'target'; the former part issue16 is BenchmarkTimeVsError.py, with more peers):

matrix     per-stage times (the output field data time_*_ms) of the GPU backend (the shared headless
           GL context: llvmpipe on a machine without a GPU) with Gather, Scatter and ScatterSorted,
           and of the CPU reference, Exact coverage, at resolutions 64, 128, 256 and 1e4, 1e5, 1e6
           particles of three scenes:
             water   Data/bigbox.gro.bz2 tiled 2x2x2 (1,058,424 atoms; smaller N = compact subsets,
                     as BenchmarkHashGrid.py), dense and real;
             sparse  the same atoms with their coordinates scaled by 2 (8x the volume, 1/8 the
                     density, same radii), sparse and real;
             random  uniform random spheres at the water's density, radii uniform in [0.1, 0.17] nm.
           Configurations predicted to take more than --max-run-s (default 10 s, to keep the whole
           run near 10 minutes on 2 cores) per run are skipped (and listed):
           the prediction is (sphere-box voxels of the scene) x (the seconds per box voxel last
           measured for that scene and method, or the slowest for that method on another scene).
           Each configuration is checked once: every density against the CPU reference's (or the
           GPU Gather's where the CPU was skipped), max |difference|.
crossover  fixed grids (SetBounds, h = 0.1) over a fixed box, random spheres of one radius
           (1.5 h) and growing N, on 64^3 and 32^3: Gather vs Scatter vs ScatterSorted, and what
           SetMethodToAuto() picks (field data method_used) at each N; then N fixed (1,000 on
           32^3) and the radius growing (0.5 h to 6 h). Not 128^3: at the same cost per run a
           128^3 grid reaches only 1/8 (64^3: 1/64) of the spheres per voxel, and what sets the
           gather/scatter balance is the spheres per voxel and r / h, not the grid's size.
peers      vtkPointDensityFilter (fixed radius = the mean radius, volume-normalized: the number of
           centres within that radius of each voxel centre / the ball's volume, on the same points
           and the same grid of sample points) and OpenVDB (OpenVDBRasterize.cxx: rasterizeSpheres
           into a narrow-band SDF, then sdfToFogVolume, voxel size h) for every water configuration
           of the matrix, beside the voxelizer's Gather and its fastest method.
error      time against error: Exact and Sampled(k), k = 1..8, against the PyPI package `overlap`
           (exact sphere-hexahedron volumes; needs the venv) on a small scene (200 random
           non-overlapping spheres, radii 0.5 h to 3 h, 32^3), max and RMS error of the density;
           the times on a bigger scene (water, 1e4 atoms, 64^3).
target     the issue's target: Exact Gather on the GPU path of the 1,058,424 water atoms at 256^3
           against vtkPointDensityFilter at the same grid (and ScatterSorted and OpenVDB beside it).
           Expensive (minutes per run on llvmpipe): --target-runs timed runs (default 1).

Warm-up: one vtkParticleVoxelizer per (backend, method, coverage) is reused throughout; each runs
once on a small scene at the start (its GL programs are compiled on its first GPU run); each
configuration predicted under 3 s also gets one untimed run of its own. Times are medians over
--runs timed runs (at least 5 where a run is predicted under 1 s); the methods of one
configuration are timed in turns (Gather, Scatter, ScatterSorted, CPU, Gather, ...), so that a
change of load on the (shared) machine hits them alike. The vtkSMPTools backend is set to STDThread (2 threads; Debian's VTK starts
Sequential) for the CPU reference, vtkPointDensityFilter and everything else.

Run (from the repository root, after building into build/; the venv sees Debian's packages):

  PYTHONPATH=build/lib/python3/dist-packages .venv/bin/python \\
      Testing/Benchmarks/BenchmarkVoxelizer.py --runs 3 --markdown /tmp/voxelizer.md \\
      --plots Testing/Benchmarks
  PYTHONPATH=build/lib/python3/dist-packages .venv/bin/python \\
      Testing/Benchmarks/BenchmarkVoxelizer.py --parts target --markdown /tmp/voxelizer-target.md
"""

import argparse
import os
import sys
import time

import numpy as np

import vtk

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
from benchlib import scenes  # noqa: E402
from benchlib.report import LoadAverage  # noqa: E402
from voxelizerparts import crossover, error, matrix, peers, target  # noqa: E402
from voxelizerparts.bench import Bench  # noqa: E402

DEFAULT_BUILD = os.path.normpath(os.path.join(HERE, "..", "..", "build"))
PARTS = {"matrix": matrix, "crossover": crossover, "peers": peers, "error": error, "target": target}


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true",
                        help="a few small configurations only (a smoke run, minutes at most)")
    parser.add_argument("--runs", type=int, default=3, help="timed runs per configuration (median)")
    parser.add_argument("--markdown", metavar="FILE", help="also write the report to FILE")
    parser.add_argument("--plots", metavar="DIR", help="write voxelizer_*.png into DIR")
    parser.add_argument("--parts", default="matrix,crossover,peers,error",
                        help="comma-separated: matrix, crossover, peers (needs matrix), error, target")
    parser.add_argument("--max-run-s", type=float, default=10.0,
                        help="skip configurations predicted to take longer per run (seconds)")
    parser.add_argument("--crossover-max-run-s", type=float, default=15.0,
                        help="the same for the crossover's points (default 15 s: its densest points "
                             "are the point of it)")
    parser.add_argument("--tolerance", type=float, default=1e-4,
                        help="largest density difference between methods/backends not reported as a "
                             "problem")
    parser.add_argument("--gro", default=scenes.DEFAULT_GRO)
    parser.add_argument("--build", default=DEFAULT_BUILD, help="the build tree (for OpenVDBRasterize)")
    parser.add_argument("--smp", default="STDThread", help="vtkSMPTools backend ('default' = as started)")
    parser.add_argument("--target-runs", type=int, default=1)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()

    args.scenes = ["water", "sparse", "random"]
    args.sizes = [10000, 100000, 10 ** 6]
    args.resolutions = [64, 128, 256]
    args.crossover_sweeps = [("N", 64, [1000, 3000, 10000, 30000, 100000], [1.5]),
                             ("N", 32, [100, 300, 1000, 3000, 10000, 30000, 100000], [1.5]),
                             ("r", 32, [1000], [0.5, 1.0, 2.0, 3.0, 4.0, 6.0])]
    args.peers_max_res = 128
    args.error_res = 32
    args.error_spheres = 200
    args.error_time_scene = ("water", 10000, 64)
    args.error_methods = ["Gather", "ScatterSorted"]
    args.target_methods = ["Gather", "ScatterSorted"]
    args.target_n, args.target_res = 10 ** 9, 256  # all the tiled water atoms
    if args.quick:
        args.scenes = ["water", "random"]
        args.sizes = [10000]
        args.resolutions = [32, 64]
        args.crossover_sweeps = [("N", 32, [100, 1000, 10000], [1.5]),
                                 ("N", 16, [100, 1000], [1.5]),
                                 ("r", 16, [300], [0.5, 1.0, 2.0])]
        args.error_res = 16
        args.error_spheres = 30
        args.error_time_scene = ("water", 10000, 32)
        args.peers_max_res = 64
        args.target_methods = ["Gather"]
        args.target_n, args.target_res = 10000, 64
        args.max_run_s = min(args.max_run_s, 5.0)
        args.crossover_max_run_s = min(args.crossover_max_run_s, 5.0)
    parts = [p.strip() for p in args.parts.split(",") if p.strip()]
    if "issue16" in parts:
        parser.error("the part issue16 is now Testing/Benchmarks/BenchmarkTimeVsError.py (the same "
                     "scenes and peers, and more)")
    unknown = [p for p in parts if p not in PARTS]
    if unknown:
        parser.error("unknown parts %s (known: %s)" % (", ".join(unknown), ", ".join(PARTS)))

    if args.smp != "default":
        vtk.vtkSMPTools.SetBackend(args.smp)
    start = time.perf_counter()
    bench = Bench(args)
    E = bench.Emit
    ctx = bench.context
    bench.Header(ctx)
    E("- Water: %s, %s atoms, tiled 2x2x2 = %s atoms, %.1f atoms/nm^3, mean radius %.4f nm "
      "(Bondi); sparse = the same subsets with coordinates x2; random = uniform at the water's "
      "density, radii U[0.1, 0.17] nm (seed %d)" % (
          os.path.basename(args.gro), format(len(bench.xyz0), ","), format(len(bench.tiled), ","),
          bench.density, float(np.mean(bench.tiledR)), args.seed))
    bench.WarmUpShaders()
    for name, part in PARTS.items():
        if name in parts:
            t = time.perf_counter()
            load = LoadAverage()
            part.Run(bench)
            E("\n(%s: %.1f min; load average %s at its start, %s at its end)" % (
                name, (time.perf_counter() - t) / 60, load, LoadAverage()))
    E("\nCorrectness (density comparisons between methods and backends, tolerance %g): %s"
      % (args.tolerance, "none made in these parts" if not bench.checks and not bench.problems else
         ("all %d agree" % bench.checks) if not bench.problems else
         "PROBLEMS:\n" + "\n".join("- " + p for p in bench.problems)))
    E("\nTotal run time %.1f min; load average at the end %s." % ((time.perf_counter() - start) / 60,
                                                                 LoadAverage()))
    bench.Write(args.markdown)
    return 1 if bench.problems else 0


if __name__ == "__main__":
    sys.exit(main())
