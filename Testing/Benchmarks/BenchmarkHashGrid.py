#!/usr/bin/env python3
"""Benchmark of vtkParticleHashGrid::Build() against vtkStaticPointLocator::BuildLocator.

A program run by hand (not a test). It times the hash-grid build on the GPU backend (the shared
headless GL context: llvmpipe on a machine without a GPU) and on the CPU reference, and
vtkStaticPointLocator::BuildLocator on the same points with the same divisions, for
(a) real data: Data/bigbox.gro.bz2 (132,303 water atoms, nm, read by vtkParticleGROReader through
    benchlib/scenes.py) tiled 2x2x2 with its box vector (1,058,424 atoms); smaller N are spatially
    compact subsets (benchlib.scenes.SubsetCube), and
(b) uniform random spheres in a cube with the water box's density, radii uniform in [0.1, 0.17].

Every configuration is warmed up once (context creation and shader compilation excluded), then
timed --runs times, the three builds interleaved in each run; the tables show medians, and the
ratios are medians of the per-run ratios. Ratios use the wall time of the Python call
(Build() / BuildLocator(), time.perf_counter). Each configuration is also checked once: the GPU
and CPU grids must agree with each other and with a numpy recomputation of every particle's cell.

Run (from the repository root, after building into build/):

  PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \\
      Testing/Benchmarks/BenchmarkHashGrid.py --runs 9 --markdown /tmp/hashgrid.md
"""

import argparse
import os
import statistics
import sys
import time

import numpy as np

import vtk
from vtkmodules.util import numpy_support

import particleao

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchlib.report import Report  # noqa: E402
from benchlib.scenes import DEFAULT_GRO, MakePolyData, RandomSpheres, SubsetCube, WaterScenes  # noqa: E402


def Check(poly, gpu, cpu):
    """The GPU and CPU grids agree with each other and with numpy; returns a list of problems."""
    problems = []
    n = poly.GetNumberOfPoints()
    ncells = gpu.GetNumberOfCells()
    if cpu.GetNumberOfCells() != ncells:
        problems.append("cell counts differ: GPU %d, CPU %d" % (ncells, cpu.GetNumberOfCells()))
        return problems
    dims = [0, 0, 0]
    gpu.GetDimensions(dims)
    origin = [0.0, 0.0, 0.0]
    gpu.GetOrigin(origin)
    # Expected cell of every particle: float32(p - origin) * float32(1 / cell), floored, clamped.
    p = numpy_support.vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64)
    rel = (p - np.array(origin)).astype(np.float32)
    inv = np.float32(1.0 / gpu.GetCellSize())
    q = np.floor(rel * inv).astype(np.int64)
    q = np.clip(q, 0, np.array(dims) - 1)
    cellOf = q[:, 0] + dims[0] * (q[:, 1] + dims[1] * q[:, 2])
    expectedStarts = np.concatenate(([0], np.cumsum(np.bincount(cellOf, minlength=ncells))))
    radius = numpy_support.vtk_to_numpy(poly.GetPointData().GetArray("radius"))
    for name, grid in (("GPU", gpu), ("CPU", cpu)):
        starts = numpy_support.vtk_to_numpy(grid.GetCellStarts())
        ids = numpy_support.vtk_to_numpy(grid.GetSortedIds())
        sp = numpy_support.vtk_to_numpy(grid.GetSortedParticles()).reshape(-1, 4)
        if len(starts) != ncells + 1 or not np.array_equal(starts, expectedStarts):
            bad = np.flatnonzero(starts[: ncells + 1] != expectedStarts[: len(starts)])
            problems.append("%s cell starts differ from numpy in %d entries" % (name, len(bad)))
            continue
        if len(ids) != n or not np.array_equal(np.sort(ids), np.arange(n)):
            problems.append("%s sorted ids are not a permutation of 0..%d" % (name, n - 1))
            continue
        cellOfSorted = np.repeat(np.arange(ncells), np.diff(starts))
        wrong = np.count_nonzero(cellOf[ids] != cellOfSorted)
        if wrong:
            problems.append("%s: %d particles sorted into the wrong cell" % (name, wrong))
        if not np.array_equal(sp[:, 3], radius[ids]):
            problems.append("%s sorted particles' radii do not match their ids" % name)
        if not np.allclose(sp[:, :3], rel[ids], atol=1e-5):
            problems.append("%s sorted particles' positions do not match their ids" % name)
    return problems


def TimeConfiguration(label, poly, runs, check):
    gpu = particleao.vtkParticleHashGrid()
    gpu.SetBackendToGPU()
    gpu.SetDataSet(poly)
    cpu = particleao.vtkParticleHashGrid()
    cpu.SetBackendToCPU()
    cpu.SetDataSet(poly)
    locator = vtk.vtkStaticPointLocator()
    locator.SetDataSet(poly)

    # Warm-up (shaders, buffers, first touch of memory), and the locator's divisions.
    if not gpu.Build() or gpu.GetBackendUsed() != "GPU":
        raise RuntimeError("GPU build failed for %s" % label)
    if not cpu.Build():
        raise RuntimeError("CPU build failed for %s" % label)
    dims = [0, 0, 0]
    gpu.GetDimensions(dims)
    locator.AutomaticOff()
    locator.SetDivisions(dims)
    locator.BuildLocator()
    got = locator.GetDivisions()
    if list(got) != dims:
        print("warning: the locator used divisions %s, not %s" % (list(got), dims), file=sys.stderr)

    problems = Check(poly, gpu, cpu) if check else []

    samples = {k: [] for k in ("prep", "upload", "hash", "scan", "sort", "gpu", "gpuwall", "cpu",
                               "cpuwall", "chash", "cscan", "csort", "loc", "rg", "rc")}
    for _ in range(runs):
        gpu.Modified()
        t = time.perf_counter()
        ok = gpu.Build()
        gw = (time.perf_counter() - t) * 1e3
        cpu.Modified()
        t = time.perf_counter()
        ok = cpu.Build() and ok
        cw = (time.perf_counter() - t) * 1e3
        locator.Modified()
        locator.FreeSearchStructure()
        t = time.perf_counter()
        locator.BuildLocator()
        lw = (time.perf_counter() - t) * 1e3
        if not ok:
            raise RuntimeError("a build failed for %s" % label)
        samples["upload"].append(gpu.GetUploadTime())
        samples["hash"].append(gpu.GetHashTime())
        samples["scan"].append(gpu.GetScanTime())
        samples["sort"].append(gpu.GetSortTime())
        samples["gpu"].append(gpu.GetBuildTime())
        samples["gpuwall"].append(gw)
        samples["cpu"].append(cpu.GetBuildTime())
        samples["prep"].append(cpu.GetUploadTime())  # the CPU backend uploads nothing
        samples["chash"].append(cpu.GetHashTime())
        samples["cscan"].append(cpu.GetScanTime())
        samples["csort"].append(cpu.GetSortTime())
        samples["cpuwall"].append(cw)
        samples["loc"].append(lw)
        samples["rg"].append(gw / lw)
        samples["rc"].append(cw / lw)
    row = {k: statistics.median(v) for k, v in samples.items()}
    row.update(data=label, n=poly.GetNumberOfPoints(), cells=gpu.GetNumberOfCells(),
               dims=dims, problems=problems)
    return row


HEADER = ("| data | N | cells | prepare | GPU upload | hash | scan | sort | GPU total | GPU Build() wall "
          "| CPU total | CPU Build() wall | locator | GPU/locator | CPU/locator |")


def FormatTable(rows):
    out = [HEADER, "|" + "|".join(["---"] * (HEADER.count("|") - 1)) + "|"]
    for r in rows:
        out.append(
            "| %s | %s | %s (%dx%dx%d) | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f "
            "| %.2f | %.2f |"
            % (r["data"], format(r["n"], ","), format(r["cells"], ","), r["dims"][0], r["dims"][1],
               r["dims"][2], r["prep"], r["upload"], r["hash"], r["scan"], r["sort"], r["gpu"], r["gpuwall"],
               r["cpu"], r["cpuwall"], r["loc"], r["rg"], r["rc"]))
    return "\n".join(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", default="10000,100000,300000,all",
                        help="comma-separated particle counts; 'all' = the whole tiled water box "
                             "(1,058,424); real-data sizes above that are clamped to it")
    parser.add_argument("--runs", type=int, default=5, help="timed runs per configuration (median)")
    parser.add_argument("--markdown", metavar="FILE", help="also write the report to FILE")
    parser.add_argument("--gro", default=DEFAULT_GRO, help="the GRO file (default Data/bigbox.gro.bz2)")
    parser.add_argument("--backends", default="default,STDThread",
                        help="vtkSMPTools backends, one table each ('default' = as the process "
                             "starts)")
    parser.add_argument("--no-check", action="store_true", help="skip the correctness checks")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()

    context = particleao.vtkParticleGLContext.GetGlobal()
    if not context.Initialize():
        sys.exit("no headless GL 4.3 context: " + context.GetFailureReason())

    xyz0, box, tiled, tiledR = WaterScenes(args.gro)
    density = len(xyz0) / float(np.prod(box))
    sizes = []
    for s in args.sizes.split(","):
        s = s.strip()
        sizes.append(len(tiled) if s == "all" else int(float(s)))
    rng = np.random.default_rng(args.seed)
    datasets = []
    for n in sizes:
        xyz, r = SubsetCube(tiled, tiledR, n)
        datasets.append(("water", MakePolyData(xyz, r)))
    for n in sizes:
        xyz, r = RandomSpheres(n, density, rng)
        datasets.append(("random", MakePolyData(xyz, r)))

    report = Report()
    Emit = report.Emit
    report.Header(context, vtkNote="vtkStaticPointLocator runs in that build")
    Emit("- Water: %s, %s atoms, box %s nm, density %.1f atoms/nm^3, tiled 2x2x2 = %s atoms; "
         "smaller N = the N atoms nearest a corner in the max-norm (a compact cube), in file order"
         % (os.path.basename(args.gro), format(len(xyz0), ","), " x ".join("%g" % b for b in box),
            density, format(len(tiled), ",")))
    Emit("- Random: uniform in a cube at the same density, radii uniform in [0.1, 0.17] nm, "
         "random order (seed %d)" % args.seed)
    Emit("- Times in ms, median of %d runs after one warm-up build; ratios = median of per-run "
         "(Build() wall) / (BuildLocator() wall). *prepare* = extracting, validating and bounding "
         "the particles on the CPU (ExtractParticles, measured in the CPU build: its whole upload "
         "time); both backends run it, and GPU upload includes it (GPU upload - prepare ~ the "
         "buffer upload). GPU stages end with glFinish. Divisions of the locator = the grid's."
         % args.runs)

    allProblems = []
    for backend in [b.strip() for b in args.backends.split(",") if b.strip()]:
        if backend != "default":
            if not hasattr(vtk.vtkSMPTools, "SetBackend"):
                Emit("\n(vtkSMPTools.SetBackend is not available: no %s table)" % backend)
                continue
            vtk.vtkSMPTools.SetBackend(backend)
            if vtk.vtkSMPTools.GetBackend() != backend:
                Emit("\n(vtkSMPTools backend %s is not available in this VTK)" % backend)
                continue
        rows = []
        for label, poly in datasets:
            row = TimeConfiguration(label, poly, args.runs, not args.no_check)
            rows.append(row)
            for p in row["problems"]:
                allProblems.append("%s N=%d [%s]: %s" % (label, row["n"], backend, p))
            print("  %s N=%d done (GPU %.1f, CPU %.1f, locator %.1f ms)%s"
                  % (label, row["n"], row["gpuwall"], row["cpuwall"], row["loc"],
                     "" if not row["problems"] else " PROBLEMS: " + "; ".join(row["problems"])),
                  file=sys.stderr)
        Emit("\n### vtkSMPTools backend: %s (%d threads)\n"
             % (vtk.vtkSMPTools.GetBackend(), vtk.vtkSMPTools.GetEstimatedNumberOfThreads()))
        Emit(FormatTable(rows))
        Emit("\nCPU reference split at the largest N (medians, ms): "
             + "; ".join("%s: prepare %.1f, hash %.1f, scan %.1f, sort %.1f"
                         % (r["data"], r["prep"], r["chash"], r["cscan"], r["csort"])
                         for r in rows if r["n"] == max(
                             x["n"] for x in rows if x["data"] == r["data"])))

    Emit("\nCorrectness (GPU vs CPU vs numpy, once per configuration): "
         + ("not checked" if args.no_check else
            "all agree" if not allProblems else "PROBLEMS:\n" + "\n".join("- " + p for p in allProblems)))

    report.Write(args.markdown)
    return 1 if allProblems else 0


if __name__ == "__main__":
    sys.exit(main())
