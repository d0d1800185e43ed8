#!/usr/bin/env python3
"""Time against error (issue 16 item 6): the voxelizer against its peers, side by side in one run.

A program run by hand (not a test). On three sizes of real data,
  protein  Data/adk_oplsaa.gro (adenylate kinase in water, 47,681 atoms, nm) at resolution 128,
  membrane Data/rho.pdb (membrane + water, 51,983 atoms, Angstrom) at 256,
  tiled    rho.pdb tiled 3x3x3, 1 Angstrom apart (1,403,541 atoms) at 256,
it times on the same spheres and grid (the voxelizer's: SetResolution, bounds = the spheres' box)
  ours     vtkParticleVoxelizer, Method Auto, Exact and Sampled(1, 2, 4, 8) coverage, on the CPU
           backend and on the GPU backend (the headless GL context: llvmpipe without a GPU);
  fog      OpenVDB points::rasterizeSpheres (half band 1 voxel) + tools::sdfToFogVolume;
  planar   the same SDF, then clamp(0.5 - sdf / h, 0, 1) per voxel (the fraction of the voxel's
           cube behind a plane at the centre's distance: coverage where the surface is flat);
  PDF      vtkPointDensityFilter, fixed radius = the mean atomic radius, volume-normalized, on the
           voxel centres; compared as min(1, value x the ball's volume): the number of centres
           within that radius (a point-sampled union of equal balls, clamped like our sum);
and their errors against our CPU Exact density (the reference; = |ball n voxel| / h^3 summed,
clamped at 1, DESIGN.md): RMSE over all voxels, max |d - ref|, mass error sum(d) / sum(ref) - 1.
OpenVDB runs as the program OpenVDBRasterize (OpenVDBRasterize.cxx), timed inside its process
(points + sdf + fog/planar, no file reading), the second of two runs in each call.

Timing: every configuration runs once untimed (warm-up; its GL programs were compiled beforehand
on a small scene), then --runs rounds, each configuration once per round in turn, so that a load
change on the shared machine hits them alike; medians. A configuration whose warm-up took longer
than --cap-s (the GPU backend's Exact on llvmpipe at the largest size) gets no more runs: its
warm-up is its one timed run (runs = 1* in the tables).

Writes one table per size (--markdown FILE: also to FILE) and, with --plot FILE, time against
RMSE, log-log, one panel per size. Run from the repository root, after building into build/:

  PYTHONPATH=build/lib/python3/dist-packages .venv/bin/python \\
      Testing/Benchmarks/BenchmarkTimeVsError.py --runs 3 --markdown /tmp/time-vs-error.md \\
      --plot Testing/Benchmarks/voxelizer_time_vs_error.png
"""

import argparse
import os
import sys
import tempfile
import time

import numpy as np

import vtk
from vtkmodules.util import numpy_support

import particleao

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchlib import peers, scenes, timing  # noqa: E402
from benchlib.plots import Dress, Figure, Save  # noqa: E402
from benchlib.report import Fmt, LoadAverage, Report, Table  # noqa: E402
from benchlib.voxelizer import Density, Errors, FieldValue, MakeVoxelizer, RunVoxelizer, WarmUp  # noqa: E402

DEFAULT_BUILD = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                              "build"))
SAMPLES = [1, 2, 4, 8]


def Scenes(names, quick):
    """[(name, label, xyz, radii, resolution)] of the asked sizes."""
    out = []
    rho = None
    for name in names:
        if name == "protein":
            xyz, r, _ = scenes.ReadParticles(os.path.join(scenes.DATA, "adk_oplsaa.gro"))
            label, res = "protein in water (adk_oplsaa.gro, %s atoms)", 128
        elif name in ("membrane", "tiled"):
            if rho is None:
                rho = scenes.ReadParticles(os.path.join(scenes.DATA, "rho.pdb"))[:2]
            xyz, r = rho
            label, res = "membrane + water (rho.pdb, %s atoms)", 256
            if name == "tiled":
                span = xyz.max(axis=0) - xyz.min(axis=0) + 1.0  # tiles 1 Angstrom apart
                xyz, r = scenes.Tile(xyz, r, span, (3, 3, 3))
                label = "rho.pdb tiled 3x3x3 (%s atoms)"
        else:
            raise SystemExit("unknown scene %r (protein, membrane, tiled)" % name)
        out.append((name, label % format(len(xyz), ","), xyz, r, 48 if quick else res))
    return out


def Configurations(poly, res, exactImage, vdb, path, radius):
    """[(key, kind, run)]: run() times one run and returns {'wall': ms}; kind says how to read its
    density afterwards ('voxelizer', 'openvdb', 'pdf') and with what object."""
    configs = []
    for backend in ("CPU", "GPU"):
        for k in [0] + SAMPLES:
            name = "%s %s" % ("Exact" if k == 0 else "Sampled(%d)" % k, backend)
            configs.append((name, MakeVoxelizer(poly, res, backend, "Auto", samples=k)))
    dims = exactImage.GetDimensions()
    h = exactImage.GetSpacing()[0]
    centre0 = exactImage.GetOrigin()
    last = {}

    def VDB(mode):
        def Run():
            ms, values = vdb.Dense(path, h, centre0, dims, mode=mode, halfband=1.0)
            last[mode] = values
            return dict(wall=ms)
        return Run

    items = [(name, (lambda v=v: RunVoxelizer(v)), ("voxelizer", v)) for name, v in configs]
    if vdb.reason is None:
        items.append(("OpenVDB fog", VDB("fog"), ("openvdb", (last, "fog"))))
        items.append(("OpenVDB planar", VDB("planar"), ("openvdb", (last, "planar"))))
    pd = peers.MakeDensityFilter(poly, exactImage, radius)
    items.append(("vtkPointDensityFilter", (lambda: peers.RunDensityFilter(pd)), ("pdf", pd)))
    return items


def DensityOf(kind, radius):
    what, obj = kind
    if what == "voxelizer":
        return Density(obj)
    if what == "openvdb":
        last, mode = obj
        return last[mode]
    counts = numpy_support.vtk_to_numpy(obj.GetOutput().GetPointData().GetScalars())
    return np.minimum(1.0, counts * (4.0 / 3.0 * np.pi * radius ** 3))


def TimeScene(report, args, vdb, label, xyz, r, res):
    poly = scenes.MakePolyData(xyz, r)
    exact = MakeVoxelizer(poly, res, "CPU", "Auto")
    exact.Update()
    image = exact.GetOutput()
    reason = FieldValue(image, "method_reason")
    ref = Density(exact).astype(np.float64)
    radius = float(np.mean(r))
    path = vdb.Prepare(xyz, r) if vdb.reason is None else None
    items = Configurations(poly, res, image, vdb, path, radius)
    # Warm-up runs, and the cap: a configuration slower than --cap-s keeps its warm-up as its run.
    warm, capped = {}, set()
    for key, run, _ in items:
        warm[key] = run()
        report.Log("%s %s: warm-up %.0f ms" % (label, key, warm[key]["wall"]))
        if warm[key]["wall"] > args.cap_s * 1e3:
            capped.add(key)
    timed = timing.TimeInterleaved([(key, run, 0 if key in capped else args.runs, False)
                                    for key, run, _ in items], lambda run: run())
    points = []
    for key, run, kind in items:
        samples = timed[key][1] or [warm[key]]
        rmse, mx, mass = Errors(DensityOf(kind, radius), ref)
        points.append(dict(key=key, samples=[s["wall"] for s in samples], rmse=rmse, max=mx,
                           mass=mass - 1.0, ms=timing.Medians(samples)["wall"]))
    fog = [p["ms"] for p in points if p["key"] == "OpenVDB fog"]
    table = [[p["key"], "%d%s" % (len(p["samples"]), "*" if p["key"] in capped else ""),
              ", ".join(Fmt(t, 0) for t in p["samples"]), Fmt(p["ms"]),
              Fmt(p["ms"] / fog[0], 2) if fog else "-", "%.2e" % p["rmse"], "%.2e" % p["max"],
              "%+.2f%%" % (100 * p["mass"])] for p in points]
    dims = image.GetDimensions()
    report.Emit("\n#### %s, %dx%dx%d (resolution %d), h = %.4g\n" % (label, *dims, res,
                                                                   image.GetSpacing()[0]))
    report.Emit("CPU Exact (the reference): method_reason \"%s\"; PDF radius %.4f. Load average "
                "at the end %s.\n" % (reason, radius, LoadAverage()))
    report.Emit(Table(["what", "runs", "each run, ms", "median, ms", "/ OpenVDB fog", "RMSE",
                       "max", "mass error"], table))
    return points


def Plot(path, results):
    _, fig, axes = Figure(len(results), (6 * len(results), 5))
    floor = 1e-8  # the reference's own RMSE (0) is drawn here
    styles = {"CPU": ("C0", "o"), "GPU": ("C1", "s")}
    for ax, (label, points) in zip(axes, results):
        byKey = {p["key"]: p for p in points}
        for backend, (color, marker) in styles.items():
            curve = [byKey["Sampled(%d) %s" % (k, backend)] for k in SAMPLES]
            ax.plot([p["ms"] / 1e3 for p in curve], [max(p["rmse"], floor) for p in curve],
                    color=color, marker=marker, label="ours Sampled(1,2,4,8), %s" % backend)
            for k, p in zip(SAMPLES, curve):
                ax.annotate("%d" % k, (p["ms"] / 1e3, max(p["rmse"], floor)), fontsize=7,
                            textcoords="offset points", xytext=(4, 3), color=color)
            e = byKey["Exact %s" % backend]
            ax.plot([e["ms"] / 1e3], [max(e["rmse"], floor)], color=color, marker="*",
                    markersize=15, linestyle="none",
                    label="ours Exact, %s%s" % (backend, " (the reference)" if backend == "CPU" else ""))
        for key, color, marker in (("OpenVDB fog", "C2", "D"), ("OpenVDB planar", "C3", "^"),
                                   ("vtkPointDensityFilter", "C4", "v")):
            if key in byKey:
                p = byKey[key]
                ax.plot([p["ms"] / 1e3], [p["rmse"]], color=color, marker=marker, markersize=9,
                        linestyle="none", label=key)
        Dress(ax, "time, s (median)", "RMSE against our Exact (Exact CPU drawn at %g)" % floor, label,
              titlesize=10)
    Save(fig, path, "Voxelizing spheres: time against error, side by side (2-core CPU, llvmpipe)")


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=3, help="timed rounds (medians)")
    parser.add_argument("--scenes", default="protein,membrane,tiled")
    parser.add_argument("--cap-s", type=float, default=120.0,
                        help="a configuration whose warm-up takes longer is not run again")
    parser.add_argument("--quick", action="store_true", help="resolution 48 (a smoke run)")
    parser.add_argument("--markdown", metavar="FILE", help="also write the report to FILE")
    parser.add_argument("--plot", metavar="FILE.png", help="write the time-against-RMSE plot")
    parser.add_argument("--build", default=DEFAULT_BUILD, help="the build tree (OpenVDBRasterize)")
    parser.add_argument("--openvdb", metavar="EXE", help="the OpenVDBRasterize program to run "
                        "(default: BUILD/bin/OpenVDBRasterize)")
    parser.add_argument("--smp", default="STDThread", help="vtkSMPTools backend ('default' = as started)")
    args = parser.parse_args()
    if args.runs < 1:
        parser.error("--runs must be at least 1")
    if args.smp != "default":
        vtk.vtkSMPTools.SetBackend(args.smp)
    context = particleao.vtkParticleGLContext.GetGlobal()
    if not context.Initialize():
        sys.exit("no headless GL 4.3 context: " + context.GetFailureReason())
    report = Report()
    start = time.perf_counter()
    report.Header(context)
    vdb = peers.OpenVDB(args.build, tempfile.mkdtemp(prefix="timevserror"), report.Log, args.openvdb)
    if vdb.reason:
        report.Emit("- OpenVDB: %s (its rows are missing)" % vdb.reason)
    todo = Scenes([s.strip() for s in args.scenes.split(",") if s.strip()], args.quick)
    small = todo[0]
    report.Log("GL programs and kernels warm-up: %.1f s" % WarmUp(
        scenes.MakePolyData(*scenes.SubsetCube(small[2], small[3], 2000)), ["Auto"], ["Auto"]))
    report.Emit("\n### Time against error: ours, OpenVDB and vtkPointDensityFilter\n")
    report.Emit("Times: ours = the wall time of Update() (hash grid, voxelize, pyramid); OpenVDB = "
                "points + sdf + fog/planar inside its process; vtkPointDensityFilter = Update(). "
                "Medians of --runs %d rounds in turns after a warm-up each; runs 1* = capped (its "
                "warm-up took over %g s). Errors against our CPU Exact on the same grid." %
                (args.runs, args.cap_s))
    results = []
    for name, label, xyz, r, res in todo:
        results.append((label, TimeScene(report, args, vdb, label, xyz, r, res)))
    report.Emit("\nTotal run time %.1f min; load average at the end %s." % (
        (time.perf_counter() - start) / 60, LoadAverage()))
    report.Write(args.markdown)
    if args.plot:
        Plot(args.plot, results)
        report.Log("wrote " + args.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
