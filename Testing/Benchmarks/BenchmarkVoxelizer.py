#!/usr/bin/env python3
"""Benchmark of vtkParticleVoxelizer: gather against scatter, against its peers, time against error.

A program run by hand (not a test). Parts (--parts, comma-separated; default all but 'target'):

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
           the times on a bigger scene (water, 1e5 atoms, 64^3).
issue16    issue 16: Exact on the CPU backend (octant-volume tiles on every core) and Sampled(4)
           against OpenVDB rasterizeSpheres (half band 1) + sdfToFogVolume, side by side: adk in
           water (adk_oplsaa.gro) at 128, rho.pdb at 256, rho.pdb tiled 3x3x3 at 256.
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
import datetime
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import vtk
from vtkmodules.util import numpy_support

import particleao

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
import BenchmarkHashGrid as hashbench  # noqa: E402  (ReadGRO, Tile, SubsetCube, MakePolyData)

DEFAULT_BUILD = os.path.normpath(os.path.join(HERE, "..", "..", "build"))
STAGES = ["hash", "scan", "sort", "voxelize", "pyramid", "readback", "total"]
GPU_METHODS = ["Gather", "Scatter", "ScatterSorted"]


# ------------------------------------------------------------------------------------------------
# Scenes


def WaterScenes(gro):
    xyz0, radii0, box = hashbench.ReadGRO(gro)
    tiled, tiledR = hashbench.Tile(xyz0, radii0, box)
    return xyz0, box, tiled, tiledR


def Scene(kind, n, tiled, tiledR, density, rng):
    """(xyz, radii) of n particles of a scene kind."""
    if kind == "water":
        return hashbench.SubsetCube(tiled, tiledR, n)
    if kind == "sparse":
        xyz, r = hashbench.SubsetCube(tiled, tiledR, n)
        corner = xyz.min(axis=0)
        return corner + 2.0 * (xyz - corner), r
    if kind == "random":
        side = (n / density) ** (1.0 / 3.0)
        return rng.uniform(0.0, side, size=(n, 3)), rng.uniform(0.10, 0.17, size=n)
    raise ValueError(kind)


def GridOf(xyz, radii, res, bounds=None):
    """The voxel grid of DESIGN.md: (origin, h, dims)."""
    if bounds is None:
        lo = (xyz - radii[:, None]).min(axis=0)
        hi = (xyz + radii[:, None]).max(axis=0)
    else:
        lo = np.array(bounds[0::2], dtype=float)
        hi = np.array(bounds[1::2], dtype=float)
    edges = hi - lo
    h = edges.max() / res
    dims = np.maximum(1, np.ceil(edges / h - 1e-9)).astype(int)
    return lo, h, dims


def BoxVoxels(xyz, radii, origin, h, dims):
    """Sum over particles of the voxels that the sphere's box touches (what Scatter visits)."""
    lo = np.clip(np.floor((xyz - radii[:, None] - origin) / h), 0, dims - 1)
    hi = np.clip(np.floor((xyz + radii[:, None] - origin) / h), 0, dims - 1)
    return float(np.prod(hi - lo + 1, axis=1).sum())


def WriteXYZR(path, xyz, radii):
    a = np.empty((len(xyz), 4), dtype="<f4")
    a[:, :3] = xyz
    a[:, 3] = radii
    a.tofile(path)


# ------------------------------------------------------------------------------------------------
# Running the filters


_POOL = {}


def MakeVoxelizer(poly, res, backend, method, samples=0, bounds=None):
    """One vtkParticleVoxelizer per (backend, method, coverage), reused, so that its GL programs
    (compiled on the object's first GPU run) are compiled once, in the warm-up."""
    key = (backend, method, samples)
    if key not in _POOL:
        _POOL[key] = particleao.vtkParticleVoxelizer()
    v = _POOL[key]
    v.SetInputData(poly)
    v.SetResolution(res)
    getattr(v, "SetBackendTo" + backend)()
    getattr(v, "SetMethodTo" + method)()
    if samples:
        v.SetCoverageToSampled()
        v.SetSamplesPerAxis(samples)
    else:
        v.SetCoverageToExact()
    if bounds is not None:
        v.SetBounds(bounds)
    else:
        v.UnsetBounds()
    return v


def FieldValue(image, name):
    a = image.GetFieldData().GetAbstractArray(name)
    if a is None:
        return None
    return a.GetValue(0)


def RunVoxelizer(v):
    """One Update() from scratch: {stage: ms, 'wall': ms, 'method': ..., 'backend': ...}."""
    v.Modified()
    t = time.perf_counter()
    v.Update()
    wall = (time.perf_counter() - t) * 1e3
    out = v.GetOutput()
    if FieldValue(out, "time_total_ms") is None:
        raise RuntimeError("the voxelizer failed (no field data)")
    row = {s: FieldValue(out, "time_%s_ms" % s) for s in STAGES}
    row.update(wall=wall, method=FieldValue(out, "method_used"), backend=FieldValue(out, "backend_used"))
    return row


def Density(v):
    out = v.GetOutput()
    return numpy_support.vtk_to_numpy(out.GetPointData().GetArray("density")).copy()


def Medians(samples):
    keys = [k for k in samples[0] if isinstance(samples[0][k], float)]
    m = {k: statistics.median(s[k] for s in samples) for k in keys}
    for k in samples[0]:
        if k not in m:
            m[k] = samples[0][k]
    return m


def TimeVoxelizer(v, runs, warmup):
    if warmup:
        RunVoxelizer(v)
    samples = [RunVoxelizer(v) for _ in range(runs)]
    return Medians(samples), samples


def TimeInterleaved(items):
    """items: [(key, voxelizer, runs, warmup)]. Warm-ups first, then the timed runs in turns (one
    run of each in every round), so that a load change on the machine hits all of them alike.
    Returns {key: (medians, samples)}."""
    for _, v, _, warmup in items:
        if warmup:
            RunVoxelizer(v)
    samples = {key: [] for key, _, _, _ in items}
    for round_ in range(max([runs for _, _, runs, _ in items] + [0])):
        for key, v, runs, _ in items:
            if round_ < runs:
                samples[key].append(RunVoxelizer(v))
    return {key: (Medians(samples[key]), samples[key]) for key in samples}


def MakeDensityFilter(poly, image, radius):
    """vtkPointDensityFilter on the voxelizer's grid of sample points (its points = voxel centres)."""
    pd = vtk.vtkPointDensityFilter()
    pd.SetInputData(poly)
    pd.SetModelBounds(image.GetBounds())
    pd.SetSampleDimensions(image.GetDimensions())
    pd.SetDensityEstimateToFixedRadius()
    pd.SetRadius(radius)
    pd.SetDensityFormToVolumeNormalized()
    pd.ComputeGradientOff()
    return pd


def TimeDensityFilter(pd, runs):
    pd.Update()  # warm-up
    times = []
    for _ in range(runs):
        pd.Modified()
        t = time.perf_counter()
        pd.Update()
        times.append((time.perf_counter() - t) * 1e3)
    out = pd.GetOutput()
    if list(out.GetDimensions()) != list(pd.GetSampleDimensions()):
        raise RuntimeError("vtkPointDensityFilter made another grid")
    return statistics.median(times), times


class OpenVDB:
    def __init__(self, build, tmp, log):
        self.exe = os.path.join(build, "bin", "OpenVDBRasterize")
        self.tmp = tmp
        self.reason = None
        if not os.path.exists(self.exe):
            log("building OpenVDBRasterize ...")
            r = subprocess.run(["cmake", "--build", build, "--target", "OpenVDBRasterize"],
                               capture_output=True, text=True)
            if r.returncode != 0 or not os.path.exists(self.exe):
                self.reason = ("OpenVDBRasterize could not be built (OpenVDB not found?): "
                               + (r.stdout + r.stderr).strip().splitlines()[-1:][0]
                               if (r.stdout + r.stderr).strip() else "no output")

    def Time(self, xyz, radii, h, origin, runs):
        if self.reason:
            return None
        path = os.path.join(self.tmp, "spheres.xyzr")
        WriteXYZR(path, xyz, radii)
        cmd = [self.exe, path, repr(h), repr(origin[0]), repr(origin[1]), repr(origin[2]),
               str(runs + 1)]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError("OpenVDBRasterize failed: %s" % (r.stdout + r.stderr))
        # The first of runs + 1 is a warm-up (first touch, TBB's threads).
        runsOut = [ln for ln in r.stdout.splitlines() if ln.startswith("run ")][1:]
        totals = [float(re.search(r"total ([0-9.]+) ms", ln).group(1)) for ln in runsOut]
        sdfs = [float(re.search(r"sdf ([0-9.]+) ms", ln).group(1)) for ln in runsOut]
        pts = [float(re.search(r"points ([0-9.]+) ms", ln).group(1)) for ln in runsOut]
        fog = [float(re.search(r"fog ([0-9.]+) ms", ln).group(1)) for ln in runsOut]
        active = re.search(r"active voxels ([0-9]+)", runsOut[-1]).group(1)
        return dict(total=statistics.median(totals), sdf=statistics.median(sdfs),
                    points=statistics.median(pts), fog=statistics.median(fog), active=int(active))


# ------------------------------------------------------------------------------------------------
# Reporting helpers


def Fmt(x, digits=1):
    if x is None:
        return "-"
    if isinstance(x, str):
        return x
    if x >= 100:
        return format(x, ",.0f")
    return ("%%.%df" % digits) % x


def Table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join(["---"] * len(header)) + "|"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def CPUModel():
    return hashbench.CPUModel()


def LoadAverage():
    try:
        return "%.2f %.2f %.2f" % os.getloadavg()
    except OSError:
        return "unknown"


# ------------------------------------------------------------------------------------------------
# Parts


class Bench:
    def __init__(self, args):
        self.args = args
        self.lines = []
        self.problems = []
        self.checks = 0  # density comparisons made
        self.context = particleao.vtkParticleGLContext.GetGlobal()
        if not self.context.Initialize():
            sys.exit("no headless GL 4.3 context: " + self.context.GetFailureReason())
        self.xyz0, self.box, self.tiled, self.tiledR = WaterScenes(args.gro)
        self.density = len(self.xyz0) / float(np.prod(self.box))
        self.rng = np.random.default_rng(args.seed)
        self.scenes = {}
        self.rates = {}  # (scene, method) -> seconds per box voxel of the latest measurement
        self.matrix = []
        self.tmp = tempfile.mkdtemp(prefix="voxbench")
        self.openvdb = None

    def Emit(self, text=""):
        print(text)
        sys.stdout.flush()
        self.lines.append(text)

    def Log(self, text):
        print("  " + text, file=sys.stderr)
        sys.stderr.flush()

    def GetScene(self, kind, n):
        key = (kind, n)
        if key not in self.scenes:
            xyz, r = Scene(kind, n, self.tiled, self.tiledR, self.density, self.rng)
            self.scenes[key] = (xyz, r, hashbench.MakePolyData(xyz, r))
        return self.scenes[key]

    def GetOpenVDB(self):
        if self.openvdb is None:
            self.openvdb = OpenVDB(self.args.build, self.tmp, self.Log)
        return self.openvdb

    def WarmUpShaders(self):
        """Compile every GL program once (first use in the context) on a small scene."""
        xyz, r = hashbench.SubsetCube(self.tiled, self.tiledR, 2000)
        poly = hashbench.MakePolyData(xyz, r)
        t = time.perf_counter()
        for method in GPU_METHODS + ["Auto"]:
            for samples in [0] + list(range(1, 9)):
                RunVoxelizer(MakeVoxelizer(poly, 32, "GPU", method, samples))
        for samples in [0] + list(range(1, 9)):
            RunVoxelizer(MakeVoxelizer(poly, 32, "CPU", "Gather", samples))
        self.Log("shader warm-up: %.1f s" % (time.perf_counter() - t))

    def Predict(self, kind, method, boxVoxels):
        rate = self.rates.get((kind, method))
        if rate is None:
            others = [v for (k, m), v in self.rates.items() if m == method]
            rate = max(others) if others else None
        return None if rate is None else rate * boxVoxels

    def Record(self, kind, method, boxVoxels, seconds):
        # The latest rate (the nearest configuration): a slow outlier run early on (the machine is
        # shared) would otherwise rule out everything after it.
        self.rates[(kind, method)] = seconds / max(boxVoxels, 1.0)

    def Runs(self, predicted):
        return max(self.args.runs, 5) if predicted is not None and predicted < 1.0 else self.args.runs

    # -- matrix --------------------------------------------------------------------------------

    def Matrix(self):
        a = self.args
        self.Emit("\n### Per-stage times (Exact coverage)\n")
        self.Emit("Times in ms (medians); *wall* = the Python `Update()` call; *max abs diff* = the "
                  "largest |density - reference| over all voxels, reference = the CPU backend's "
                  "density (or the GPU Gather's, marked G, where the CPU run was skipped). "
                  "*box voxels* = sum over the spheres of the voxels their bounding boxes touch "
                  "(what Scatter visits; the prediction's unit); *spread* = (slowest - fastest "
                  "run) / median wall. Configurations predicted over "
                  "%g s per run are not run; they are listed under each table." % a.max_run_s)
        variants = [("GPU", m) for m in GPU_METHODS] + [("CPU", "Gather")]
        labels = ["GPU " + m for m in GPU_METHODS] + ["CPU"]
        summary = []
        for kind in a.scenes:
            rows, skipped = [], []
            for n in a.sizes:
                xyz, r, poly = self.GetScene(kind, n)
                for res in a.resolutions:
                    origin, h, dims = GridOf(xyz, r, res)
                    bv = BoxVoxels(xyz, r, origin, h, dims)
                    ref, refName, results, skips = None, None, [], {}
                    items, preds = [], {}
                    for (backend, method), label in zip(variants, labels):
                        pred = self.Predict(kind, label, bv)
                        if pred is not None and pred > a.max_run_s:
                            skips[label] = pred
                            continue
                        preds[label] = pred
                        items.append((label, MakeVoxelizer(poly, res, backend, method), self.Runs(pred),
                                      pred is None or pred < 3.0))
                    timed = TimeInterleaved(items)
                    for label, v, runs, _ in items:
                        med, samples = timed[label]
                        pred = preds[label]
                        walls = [x["wall"] for x in samples]
                        med["spread"] = (max(walls) - min(walls)) / med["wall"]
                        self.Record(kind, label, bv, med["wall"] / 1e3)
                        out = v.GetOutput()
                        if list(out.GetDimensions()) != list(dims):
                            self.problems.append("%s N=%d %d^3 %s: dims %s, expected %s" % (
                                kind, len(xyz), res, label, out.GetDimensions(), list(dims)))
                        results.append((label, med, runs, Density(v), pred))
                        self.Log("%s N=%d %d^3 %s: %.0f ms (predicted %s)" % (
                            kind, len(xyz), res, label, med["wall"],
                            "-" if pred is None else "%.0f ms" % (pred * 1e3)))
                    if skips:
                        skipped.append("N=%s %d^3: %s" % (format(len(xyz), ","), res, ", ".join(
                            "%s %.0f s" % (lb, p) for lb, p in skips.items())))
                    byLabel = {x[0]: x for x in results}
                    if "CPU" in byLabel:
                        ref, refName = byLabel["CPU"][3], ""
                    elif "GPU Gather" in byLabel:
                        ref, refName = byLabel["GPU Gather"][3], " G"
                    for label, med, runs, d, pred in results:
                        diff = float(np.max(np.abs(d - ref))) if ref is not None else None
                        self.checks += diff is not None
                        if diff is not None and diff > a.tolerance:
                            self.problems.append("%s N=%d %d^3 %s: max |density - reference%s| = %.3g"
                                                 % (kind, len(xyz), res, label, refName, diff))
                        rows.append([format(len(xyz), ","), "%d (%dx%dx%d)" % (res, *dims),
                                     "%.2g" % bv, label, str(runs)]
                                    + [Fmt(med[s]) for s in STAGES]
                                    + [Fmt(med["wall"]), "%.0f%%" % (100 * med["spread"]), med["method"],
                                       ("%.1e%s" % (diff, refName)) if diff is not None else "-"])
                    walls = {x[0]: x[1]["wall"] for x in results}
                    summary.append([kind, format(len(xyz), ","), str(res)]
                                   + [Fmt(walls[lb]) if lb in walls else "(%.0f s)" % skips[lb]
                                      for lb in labels])
                    if kind == "water":
                        gpu = {lb: w for lb, w in walls.items() if lb != "CPU"}
                        bestGPU = min(gpu, key=gpu.get) if gpu else None
                        self.matrix.append(dict(
                            n=len(xyz), res=res, gather=walls.get("GPU Gather"),
                            bestGPU=(bestGPU[4:], gpu[bestGPU]) if bestGPU else None,
                            cpu=walls.get("CPU")))
            self.Emit("\n#### %s\n" % kind)
            self.Emit(Table(["N", "res (dims)", "box voxels", "backend method", "runs"]
                            + STAGES + ["wall", "spread", "method_used", "max abs diff"], rows))
            self.Emit("\nNot run (predicted s per run): %s" % ("none" if not skipped else
                                                               "; ".join(skipped)))
        self.Emit("\n#### Summary: `Update()` wall, ms (medians; in parentheses: skipped, "
                  "predicted s per run)\n")
        self.Emit(Table(["scene", "N", "res"] + labels, summary))

    # -- crossover -----------------------------------------------------------------------------

    def Crossover(self):
        a = self.args
        h = 0.1
        self.Emit("\n### Gather / scatter crossover (fixed grids, SetBounds, h = %g, Exact)\n" % h)
        self.Emit("Random uniform centres (seed %d) in a cube of res x h, one radius; the grid is "
                  "fixed with SetBounds to that cube. *phi* = N x sphere volume / box volume "
                  "(volume fraction, overlaps counted twice); *per voxel* = box voxels / voxels "
                  "(how many spheres' boxes touch a voxel on average; water at 256^3 has ~4, at "
                  "128^3 ~8). Times = median `Update()` wall in ms (GPU); *Auto picks* = "
                  "method_used of SetMethodToAuto() on the same input (run only where Gather and "
                  "ScatterSorted both ran); *max diff* = max |density(Scatter*) - density(Gather)|. "
                  "Points predicted over %g s per run are not run." % (a.seed + 7, a.crossover_max_run_s))
        curves = []
        for sweepName, res, ns, rh in a.crossover_sweeps:
            L = res * h
            bounds = [0.0, L, 0.0, L, 0.0, L]
            rows, points = [], []
            for n in ns:
                for rOverH in rh:
                    rng = np.random.default_rng(a.seed + 7)
                    xyz = rng.uniform(0.0, L, size=(n, 3))
                    radii = np.full(n, rOverH * h)
                    poly = hashbench.MakePolyData(xyz, radii)
                    origin, hh, dims = GridOf(xyz, radii, res, bounds)
                    bv = BoxVoxels(xyz, radii, origin, hh, dims)
                    phi = n * 4.0 / 3.0 * np.pi * (rOverH * h) ** 3 / L ** 3
                    times, dens, preds, items = {}, {}, {}, []
                    for method in GPU_METHODS:
                        pred = self.Predict("crossover%d" % res, method, bv)
                        if pred is not None and pred > a.crossover_max_run_s:
                            times[method], preds[method] = None, pred
                            continue
                        items.append((method, MakeVoxelizer(poly, res, "GPU", method, bounds=bounds),
                                      self.Runs(pred), pred is None or pred < 3.0))
                    timed = TimeInterleaved(items)
                    for method, v, _, _ in items:
                        med = timed[method][0]
                        self.Record("crossover%d" % res, method, bv, med["wall"] / 1e3)
                        times[method] = med
                        dens[method] = Density(v)
                    # Auto runs the method it picks: only where both of its candidates ran.
                    auto = "-"
                    if times.get("Gather") and times.get("ScatterSorted"):
                        auto = RunVoxelizer(MakeVoxelizer(poly, res, "GPU", "Auto", bounds=bounds))["method"]
                    diff = None
                    if "Gather" in dens:
                        diffs = [float(np.max(np.abs(dens[m] - dens["Gather"]))) for m in dens if m != "Gather"]
                        diff = max(diffs) if diffs else None
                        self.checks += len(diffs)
                        if diff is not None and diff > a.tolerance:
                            self.problems.append("crossover %d^3 N=%d r=%gh: max |scatter - gather| = %.3g"
                                                 % (res, n, rOverH, diff))
                    measured = {m: t["wall"] for m, t in times.items() if t is not None}
                    fastest = min(measured, key=measured.get) if measured else "-"
                    ratio = None
                    if times.get("Gather") and times.get("Scatter") and times.get("ScatterSorted"):
                        ratio = times["Gather"]["wall"] / min(times[m]["wall"] for m in ("Scatter", "ScatterSorted"))
                    rows.append([format(n, ","), "%g" % rOverH, "%.3f" % phi, "%.2f" % (bv / np.prod(dims))]
                                + [Fmt(times[m]["wall"]) if times[m] is not None
                                   else "(%.0f s)" % preds[m] for m in GPU_METHODS]
                                + [Fmt(ratio, 2), fastest, auto, "%.1e" % diff if diff is not None else "-"])
                    points.append(dict(n=n, rh=rOverH, phi=phi, perVoxel=bv / np.prod(dims), ratio=ratio,
                                       times={m: (t["wall"] if t else None) for m, t in times.items()},
                                       auto=auto, fastest=fastest))
                    self.Log("crossover %d^3 N=%d r=%gh: %s, auto %s" % (
                        res, n, rOverH, ", ".join("%s %.0f" % (m, t) for m, t in measured.items()), auto))
            self.Emit("\n#### %d^3, %s\n" % (res, "N grows, r = %g h" % rh[0] if sweepName == "N"
                                               else "r / h grows, N = %s" % format(ns[0], ",")))
            self.Emit(Table(["N", "r / h", "phi", "per voxel"] + GPU_METHODS
                            + ["Gather / best scatter", "fastest", "Auto picks", "max diff"], rows))
            curves.append((sweepName, res, points))
        self.crossoverCurves = curves
        if a.plots:
            self.PlotCrossover(curves)

    def PlotCrossover(self, curves):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, 3, figsize=(16, 5))
        colors = {"Gather": "C0", "Scatter": "C1", "ScatterSorted": "C2", "Gather+ScatterLarge": "C3"}
        nCurves = [c for c in curves if c[0] == "N"]
        rCurves = [c for c in curves if c[0] != "N"]
        # 1: times against N, one line style per grid.
        ax = axes[0]
        for ci, (_, res, points) in enumerate(nCurves):
            style = ["-", "--", ":"][ci % 3]
            for m in GPU_METHODS:
                pts = [(p["n"], p["times"].get(m)) for p in points if p["times"].get(m)]
                if pts:
                    ax.plot([q[0] for q in pts], [q[1] for q in pts], marker="o", linestyle=style,
                            color=colors[m], label="%s, %d^3" % (m, res))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("N (r = 1.5 h, fixed grid)")
        ax.set_ylabel("Update() wall, ms (median)")
        ax.set_title("time as N grows")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
        # 2: Gather / best scatter against the occupancy, every sweep; Auto's pick as a marker.
        ax = axes[1]
        for ci, (sweepName, res, points) in enumerate(curves):
            pts = [p for p in points if p["ratio"]]
            label = ("N grows, %d^3" % res) if sweepName == "N" else ("r/h grows, %d^3" % res)
            ax.plot([p["perVoxel"] for p in pts], [p["ratio"] for p in pts], marker="os^"[ci % 3],
                    linestyle="-", color="C%d" % (ci + 4), label=label)
            for p in pts:
                ax.plot([p["perVoxel"]], [p["ratio"]], marker="o", markersize=4,
                        color=colors.get(p["auto"], "k"), linestyle="none")
        ax.axhline(1.0, color="k", linewidth=1)
        ax.text(0.02, 0.97, "below the line at 1: Gather faster\nsmall dots: Auto's pick "
                "(green = ScatterSorted, blue = Gather)", transform=ax.transAxes, fontsize=7, va="top")
        ax.set_ylim(bottom=min(0.8, ax.get_ylim()[0]))
        ax.set_xscale("log")
        ax.set_xlabel("sphere boxes per voxel (box voxels / voxels)")
        ax.set_ylabel("Gather / min(Scatter, ScatterSorted)")
        ax.set_title("crossover: Gather time over the best scatter")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
        # 3: times against r / h.
        ax = axes[2]
        for _, res, points in rCurves:
            for m in GPU_METHODS:
                pts = [(p["rh"], p["times"].get(m)) for p in points if p["times"].get(m)]
                if pts:
                    ax.plot([q[0] for q in pts], [q[1] for q in pts], marker="o", color=colors[m],
                            label="%s, %d^3, N = %s" % (m, res, format(points[0]["n"], ",")))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("r / h (fixed N and grid)")
        ax.set_ylabel("Update() wall, ms (median)")
        ax.set_title("time as the radius grows")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
        fig.suptitle("vtkParticleVoxelizer, GPU path on llvmpipe (2 cores), Exact coverage: gather vs scatter")
        fig.tight_layout()
        path = os.path.join(self.args.plots, "voxelizer_crossover.png")
        fig.savefig(path, dpi=100)
        self.Log("wrote " + path)

    # -- peers ---------------------------------------------------------------------------------

    def PeerRow(self, n, res, runs):
        xyz, r, poly = self.GetScene("water", n)
        origin, h, dims = GridOf(xyz, r, res)
        # The voxelizer's image (for its points' bounds), from a cheap Sampled(1) run.
        v = MakeVoxelizer(poly, res, "GPU", "ScatterSorted", samples=1)
        v.Update()
        image = v.GetOutput()
        radius = float(np.mean(r))
        pd = MakeDensityFilter(poly, image, radius)
        pdMs, _ = TimeDensityFilter(pd, runs)
        vdb = self.GetOpenVDB().Time(xyz, r, h, origin + h / 2, runs)
        return dict(n=len(xyz), res=res, dims=dims, pd=pdMs, vdb=vdb, radius=radius)

    def PeerTable(self, rows):
        out = []

        def Ratio(a, b):
            return Fmt(a / b, 2) if (a and b) else "-"

        for p in rows:
            vdb = p["vdb"]
            vt = vdb["total"] if vdb else None
            best = p.get("bestGPU")
            out.append([format(p["n"], ","), "%d (%dx%dx%d)" % (p["res"], *p["dims"]),
                        Fmt(p.get("gather")), ("%s %s" % (best[0], Fmt(best[1]))) if best else "-",
                        Fmt(p.get("cpu")), Fmt(p["pd"]), Fmt(vt),
                        ("%s / %s / %s" % (Fmt(vdb["points"]), Fmt(vdb["sdf"]), Fmt(vdb["fog"])))
                        if vdb else "-",
                        Ratio(p.get("gather"), p["pd"]), Ratio(best[1] if best else None, p["pd"]),
                        Ratio(p.get("cpu"), p["pd"]), Ratio(p.get("gather"), vt),
                        Ratio(best[1] if best else None, vt), Ratio(p.get("cpu"), vt)])
        return Table(["N", "res (dims)", "GPU Gather", "fastest GPU", "CPU", "vtkPointDensityFilter",
                      "OpenVDB", "OpenVDB points / sdf / fog", "Gather / PDF", "fastest GPU / PDF",
                      "CPU / PDF", "Gather / OpenVDB", "fastest GPU / OpenVDB", "CPU / OpenVDB"], out)

    def Peers(self):
        a = self.args
        self.Emit("\n### Peers: vtkPointDensityFilter and OpenVDB (water)\n")
        self.Emit("Same points; vtkPointDensityFilter samples the voxelizer's voxel centres "
                  "(SetModelBounds = the output image's bounds, SetSampleDimensions = its dims), "
                  "fixed radius = the mean atomic radius (%.4f nm), volume-normalized: it counts "
                  "centres within that radius of each sample point and divides by the ball's "
                  "volume, a number density, not a covered volume fraction. OpenVDB: "
                  "rasterizeSpheres (per-point radius, half band 3 voxels) into a FloatGrid SDF of "
                  "voxel size h, index (0,0,0) at the first voxel centre, then sdfToFogVolume; "
                  "points = building its PointDataGrid (computeVoxelSize, 8 points per voxel) "
                  "with the radius attribute; TBB on 2 threads. Its fog is a distance ramp (0 at "
                  "the spheres' union surface to 1 three voxels inside), not coverage. Times in "
                  "ms, medians of %d runs after a warm-up; the voxelizer's are the matrix's "
                  "medians (Exact; - = not run there). 256^3: see the target below."
                  % (float(np.mean(self.tiledR)), a.runs))
        rows = []
        for n in a.sizes:
            for res in [x for x in a.resolutions if x <= a.peers_max_res]:
                row = self.PeerRow(n, res, a.runs)
                for m in self.matrix:
                    if m["n"] == row["n"] and m["res"] == res:
                        row.update(gather=m["gather"], bestGPU=m["bestGPU"], cpu=m["cpu"])
                rows.append(row)
                self.Log("peers N=%d %d^3: PDF %.0f ms" % (row["n"], res, row["pd"]))
        vdb = self.GetOpenVDB()
        if vdb.reason:
            self.Emit("\n(OpenVDB: %s)" % vdb.reason)
        self.Emit("\n" + self.PeerTable(rows))

    # -- target --------------------------------------------------------------------------------

    def Issue16(self):
        """Issue 16: Exact on the CPU backend (octant-volume tiles, every core) against OpenVDB's
        rasterizeSpheres (half band 1 voxel) + sdfToFogVolume on the same spheres and grid,
        timed in turns (ours Exact, ours Sampled(4) CPU, OpenVDB), medians of --runs; errors
        against our Exact (RMSE, max, mass ratio)."""
        a = self.args
        E = self.Emit
        data = os.path.join(HERE, "..", "..", "Data")
        reader = particleao.vtkParticlePDBReader()
        reader.SetFileName(os.path.join(data, "rho.pdb"))
        reader.Update()
        rho = reader.GetOutput()
        rxyz = numpy_support.vtk_to_numpy(rho.GetPoints().GetData()).astype(np.float64)
        rrad = numpy_support.vtk_to_numpy(rho.GetPointData().GetArray("radius")).astype(np.float64)
        span = rxyz.max(axis=0) - rxyz.min(axis=0) + 1.0  # tiles 1 A apart
        txyz, trad = hashbench.Tile(rxyz, rrad, span, (3, 3, 3))
        axyz, arad, _ = hashbench.ReadGRO(os.path.join(data, "adk_oplsaa.gro"))
        cases = [("protein in water (adk_oplsaa.gro, %s atoms)" % format(len(axyz), ","), axyz, arad, 128),
                 ("membrane + water (rho.pdb, %s atoms)" % format(len(rxyz), ","), rxyz, rrad, 256),
                 ("rho.pdb tiled 3x3x3 (%s atoms)" % format(len(txyz), ","), txyz, trad, 256)]
        if a.quick:
            cases = [(c[0], c[1], c[2], 64) for c in cases[:2]]
        rows = []
        for label, xyz, r, res in cases:
            poly = hashbench.MakePolyData(xyz, r)
            exact = MakeVoxelizer(poly, res, "CPU", "Auto")
            RunVoxelizer(exact)  # warm-up, and the grid
            out = exact.GetOutput()
            dims = out.GetDimensions()
            h = out.GetSpacing()[0]
            centre0 = np.array(out.GetOrigin())  # voxel (0,0,0)'s centre
            reason = FieldValue(out, "method_reason")
            ref = Density(exact)
            sampled = MakeVoxelizer(poly, res, "CPU", "Auto", samples=4)
            path = os.path.join(self.tmp, "issue16.xyzr")
            fog = os.path.join(self.tmp, "issue16.fog")
            WriteXYZR(path, xyz, r)
            cmd = [self.GetOpenVDB().exe, path, repr(h), repr(centre0[0]), repr(centre0[1]),
                   repr(centre0[2]), "2", "1", fog, str(dims[0]), str(dims[1]), str(dims[2])]
            times = {"exact": [], "sampled": [], "openvdb": []}
            for run in range(a.runs):
                times["exact"].append(RunVoxelizer(exact)["wall"])
                times["sampled"].append(RunVoxelizer(sampled)["wall"])
                p = subprocess.run(cmd, capture_output=True, text=True)
                if p.returncode != 0:
                    raise RuntimeError("OpenVDBRasterize failed: " + p.stdout + p.stderr)
                last = [ln for ln in p.stdout.splitlines() if ln.startswith("run ")][-1]
                times["openvdb"].append(float(re.search(r"total ([0-9.]+) ms", last).group(1)))
            med = {k: statistics.median(v) for k, v in times.items()}
            errs = {}
            for name, values in (("sampled", Density(sampled)),
                                 ("openvdb", np.fromfile(fog, dtype="<f4"))):
                d = values.astype(np.float64) - ref
                errs[name] = (float(np.sqrt(np.mean(d * d))), float(np.abs(d).max()),
                              float(values.sum() / ref.sum()))
            rows.append([label, "%dx%dx%d" % dims, Fmt(med["exact"]), Fmt(med["sampled"]),
                         Fmt(med["openvdb"]), "%.2f" % (med["exact"] / med["openvdb"]),
                         "%.2f" % (med["sampled"] / med["openvdb"]),
                         "%.3f / %.2f / %.3f" % errs["sampled"], "%.3f / %.2f / %.3f" % errs["openvdb"]])
            self.Log("%s: %s" % (label, rows[-1]))
        E("\n### Issue 16: Exact on the CPU against OpenVDB\n")
        E("CPU backend, Method Auto (method_reason: \"%s\"); Sampled(4): CPU, Method Auto; "
          "OpenVDB %s: rasterizeSpheres(half band 1 voxel) + sdfToFogVolume, TBB, timed inside its "
          "process (points + sdf + fog; no file reading); ours = wall time of Update() (hash grid, "
          "voxelize, pyramid). Times in ms, medians of %d runs taken in turns; errors against our "
          "Exact: RMSE / max / mass ratio." % (reason, "10", a.runs))
        E("")
        E(Table(["data", "dims", "Exact CPU", "Sampled(4) CPU", "OpenVDB fog", "Exact / OpenVDB",
                 "Sampled(4) / OpenVDB", "Sampled(4) error", "OpenVDB fog error"], rows))

    def Target(self):
        a = self.args
        n = min(a.target_n, len(self.tiled))
        xyz, r, poly = self.GetScene("water", n)
        res = a.target_res
        origin, h, dims = GridOf(xyz, r, res)
        self.Emit("\n### Target: Exact Gather, %s water atoms, %d^3, GPU path, against "
                  "vtkPointDensityFilter\n" % (format(n, ","), res))
        results = {}
        first = None
        for method in a.target_methods:
            v = MakeVoxelizer(poly, res, "GPU", method)
            med, samples = TimeVoxelizer(v, a.target_runs, warmup=False)
            results[method] = (med, samples)
            self.Log("target %s: %s" % (method, ", ".join("%.0f ms" % s["wall"] for s in samples)))
            d = Density(v)
            self.checks += 1
            if first is None:
                first = (method, d)
            else:
                diff = float(np.max(np.abs(d - first[1])))
                self.Log("target: max |%s - %s| = %.2g" % (method, first[0], diff))
                if diff > a.tolerance:
                    self.problems.append("target: max |density(%s) - density(%s)| = %.3g"
                                         % (method, first[0], diff))
            del v, d
        v = MakeVoxelizer(poly, res, "GPU", "ScatterSorted", samples=1)
        v.Update()
        image = v.GetOutput()
        radius = float(np.mean(r))
        pd = MakeDensityFilter(poly, image, radius)
        pdMs, pdTimes = TimeDensityFilter(pd, a.runs)
        self.Log("target PDF: %s" % ", ".join("%.0f ms" % t for t in pdTimes))
        vdbRes = self.GetOpenVDB().Time(xyz, r, h, origin + h / 2, a.runs)
        rows = []
        for method, (med, samples) in results.items():
            rows.append(["voxelizer GPU %s (Exact)" % method, str(len(samples)),
                         ", ".join(Fmt(s["wall"], 0) for s in samples), Fmt(med["wall"]),
                         " / ".join(Fmt(med[s]) for s in STAGES[:-1]), Fmt(med["wall"] / pdMs, 2)])
        rows.append(["vtkPointDensityFilter (fixed radius %.4f, volume normalized)" % radius,
                     str(len(pdTimes)), ", ".join(Fmt(t, 0) for t in pdTimes), Fmt(pdMs), "", "1.00"])
        if vdbRes:
            rows.append(["OpenVDB rasterizeSpheres + sdfToFogVolume", str(a.runs), "", Fmt(vdbRes["total"]),
                         "points %s / sdf %s / fog %s" % (Fmt(vdbRes["points"]), Fmt(vdbRes["sdf"]),
                                                         Fmt(vdbRes["fog"])),
                         Fmt(vdbRes["total"] / pdMs, 2)])
        self.Emit("Grid %dx%dx%d, h = %.4f nm. Times = `Update()` wall in ms (shaders compiled in "
                  "the warm-up beforehand; no per-configuration warm-up for the voxelizer, whose "
                  "runs take minutes). Stages = hash / scan / sort / voxelize / pyramid / readback "
                  "(field data, medians).\n" % (dims[0], dims[1], dims[2], h))
        self.Emit(Table(["what", "runs", "each run", "median", "stages", "/ vtkPointDensityFilter"], rows))

    # -- error ---------------------------------------------------------------------------------

    def Error(self):
        a = self.args
        try:
            import overlap
        except ImportError:
            self.Emit("\n(time against error: the PyPI package `overlap` is not importable here; run "
                      "with the venv's python, .venv/bin/python)")
            return
        res = a.error_res
        h = 1.0
        L = res * h
        rng = np.random.default_rng(a.seed + 11)
        centres, radii = [], []
        tries = 0
        while len(centres) < a.error_spheres and tries < 200000:
            tries += 1
            rr = rng.uniform(0.5, 3.0) * h
            c = rng.uniform(rr, L - rr, size=3)
            if centres:
                dist = np.linalg.norm(np.array(centres) - c, axis=1)
                if np.any(dist < np.array(radii) + rr):
                    continue
            centres.append(c)
            radii.append(rr)
        xyz, radii = np.array(centres), np.array(radii)
        bounds = [0.0, L, 0.0, L, 0.0, L]
        poly = hashbench.MakePolyData(xyz, radii)

        # Reference: sum over spheres of |sphere ∩ voxel| / h^3 (overlap), clamped to 1.
        t = time.perf_counter()
        ref = np.zeros((res, res, res))  # [z, y, x]
        corners = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0],
                            [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], dtype=float)
        for c, rr in zip(xyz, radii):
            s = overlap.Sphere(c, rr)
            lo = np.clip(np.floor((c - rr) / h).astype(int), 0, res - 1)
            hi = np.clip(np.floor((c + rr) / h).astype(int), 0, res - 1)
            for k in range(lo[2], hi[2] + 1):
                for j in range(lo[1], hi[1] + 1):
                    for i in range(lo[0], hi[0] + 1):
                        hexa = overlap.Hexahedron((corners + np.array([i, j, k])) * h)
                        ref[k, j, i] += overlap.overlap_volume(s, hexa) / h ** 3
        ref = np.minimum(ref, 1.0).ravel()
        refMs = (time.perf_counter() - t) * 1e3
        touched = ref > 0
        volume = float(np.sum(4.0 / 3.0 * np.pi * radii ** 3))

        # The bigger scene for the times.
        kind, bn, bres = a.error_time_scene
        bxyz, br, bpoly = self.GetScene(kind, bn)
        settings = [("Exact", 0)] + [("Sampled(%d)" % k, k) for k in range(1, 9)]
        rows, curve = [], []
        for name, k in settings:
            errs = {}
            for backend in ("GPU", "CPU"):
                v = MakeVoxelizer(poly, res, backend, "Gather", samples=k, bounds=bounds)
                v.Update()
                d = Density(v).astype(np.float64)
                e = d - ref
                mask = touched | (d > 0)
                errs[backend] = (float(np.max(np.abs(e))), float(np.sqrt(np.mean(e[mask] ** 2))),
                                 float(d.sum() * h ** 3 / volume - 1.0))
            timed = TimeInterleaved([(method, MakeVoxelizer(bpoly, bres, "GPU", method, samples=k),
                                      a.runs, True) for method in a.error_methods])
            times = {method: timed[method][0]["wall"] for method in a.error_methods}
            self.Log("error %s: %s" % (name, ", ".join("%s %.0f ms" % kv for kv in times.items())))
            g = errs["GPU"]
            rows.append([name, "%.2e" % g[0], "%.2e" % g[1], "%+.1e" % g[2],
                         "%.2e / %.2e" % errs["CPU"][:2]]
                        + [Fmt(times[m]) for m in a.error_methods])
            curve.append(dict(name=name, k=k, max=g[0], rms=g[1], times=times))
        self.Emit("\n### Time against error (Exact vs Sampled(k))\n")
        self.Emit("Error scene: %d random non-overlapping spheres, radii uniform in [0.5, 3] h, "
                  "centres at least r from the walls, %d^3 voxels (SetBounds to the %g cube), "
                  "Gather. Reference: the PyPI package `overlap` %s (sum over spheres of "
                  "overlap_volume(sphere, voxel hexahedron) / h^3, clamped to 1; %.1f s in Python). "
                  "*max* = max |d - ref| over all voxels; *RMS* over the %s voxels where ref > 0 or "
                  "d > 0; *mass* = sum(d) h^3 / sum of sphere volumes - 1. Times: %s %s atoms at "
                  "%d^3 (bounds = the spheres' box), GPU, median `Update()` wall of %d runs after a "
                  "warm-up, ms."
                  % (len(xyz), res, L, getattr(overlap, "__version__", "?"), refMs / 1e3,
                     format(int(np.count_nonzero(touched)), ","), kind, format(len(bxyz), ","), bres,
                     a.runs))
        self.Emit("\n" + Table(["coverage", "GPU max", "GPU RMS", "GPU mass", "CPU max / RMS"]
                               + ["time %s" % m for m in a.error_methods], rows))
        self.errorCurve = curve
        exact = curve[0]
        if exact["max"] > 1e-3:
            self.Emit("\n**Exact's error is %.2e (max) against `overlap`: more than float rounding. "
                      "CoverageExact.glsl was being finished when this ran; treat this as a problem "
                      "of that formula, not as the method's accuracy.**" % exact["max"])
        if a.plots:
            self.PlotError(curve, (kind, len(bxyz), bres), res, len(xyz))

    def PlotError(self, curve, scene, res, nspheres):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, 2, figsize=(12, 5), sharex=True)
        sampled = [c for c in curve if c["k"] > 0]
        exact = curve[0]
        for ax, key, title in ((axes[0], "max", "max |d - ref|"), (axes[1], "rms", "RMS(d - ref)")):
            for mi, method in enumerate(self.args.error_methods):
                color = "C%d" % mi
                ax.plot([c["times"][method] for c in sampled], [max(c[key], 1e-9) for c in sampled],
                        marker="o", color=color, label="Sampled(k), %s" % method)
                ax.plot([exact["times"][method]], [max(exact[key], 1e-9)], marker="*",
                        markersize=15, linestyle="none", color=color, label="Exact, %s" % method)
                for c in sampled:
                    ax.annotate("k=%d" % c["k"], (c["times"][method], max(c[key], 1e-9)),
                                textcoords="offset points", xytext=(4, 4), fontsize=7, color=color)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.grid(True, which="both", alpha=0.3)
            ax.set_xlabel("GPU Update() wall, ms (%s, %s atoms, %d^3)" % (
                scene[0], format(scene[1], ","), scene[2]))
            ax.set_ylabel("%s vs overlap (%d spheres, %d^3)" % (title, nspheres, res))
            ax.set_title(title)
            ax.legend(fontsize=8, loc="lower left")
        fig.suptitle("vtkParticleVoxelizer: time against error, Exact vs Sampled(k) (llvmpipe, 2 cores)")
        fig.tight_layout()
        path = os.path.join(self.args.plots, "voxelizer_time_vs_error.png")
        fig.savefig(path, dpi=110)
        self.Log("wrote " + path)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true",
                        help="a few small configurations only (a smoke run, minutes at most)")
    parser.add_argument("--runs", type=int, default=3, help="timed runs per configuration (median)")
    parser.add_argument("--markdown", metavar="FILE", help="also write the report to FILE")
    parser.add_argument("--plots", metavar="DIR", help="write voxelizer_*.png into DIR")
    parser.add_argument("--parts", default="matrix,crossover,peers,error",
                        help="comma-separated: matrix, crossover, peers (needs matrix), error, target, "
                             "issue16")
    parser.add_argument("--max-run-s", type=float, default=10.0,
                        help="skip configurations predicted to take longer per run (seconds)")
    parser.add_argument("--crossover-max-run-s", type=float, default=15.0,
                        help="the same for the crossover's points (default 15 s: its densest points "
                             "are the point of it)")
    parser.add_argument("--tolerance", type=float, default=1e-4,
                        help="largest density difference between methods/backends not reported as a "
                             "problem")
    parser.add_argument("--gro", default=hashbench.DEFAULT_GRO)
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

    if args.smp != "default":
        vtk.vtkSMPTools.SetBackend(args.smp)
    start = time.perf_counter()
    bench = Bench(args)
    E = bench.Emit
    ctx = bench.context
    E("- Date: %s" % datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z"))
    E("- Machine: %s, nproc %d (%s); load average at start %s" % (
        CPUModel(), os.cpu_count(), platform.platform(), LoadAverage()))
    E("- GL: %s via %s (LP_NUM_THREADS=%s); atomic float: %s" % (
        ctx.GetRendererString(), ctx.GetAPIName(), os.environ.get("LP_NUM_THREADS", "unset"),
        "GL_NV_shader_atomic_float" if ctx.HasAtomicFloat() else "compare-and-swap"))
    E("- VTK %s (Debian's ParaView 5.11 build: **compiled with assertions on, no NDEBUG**; "
      "vtkPointDensityFilter runs in that build); vtkSMPTools backend %s (%d threads)" % (
          vtk.vtkVersion.GetVTKVersion(), vtk.vtkSMPTools.GetBackend(),
          vtk.vtkSMPTools.GetEstimatedNumberOfThreads()))
    E("- Water: %s, %s atoms, tiled 2x2x2 = %s atoms, %.1f atoms/nm^3, mean radius %.4f nm "
      "(Bondi); sparse = the same subsets with coordinates x2; random = uniform at the water's "
      "density, radii U[0.1, 0.17] nm (seed %d)" % (
          os.path.basename(args.gro), format(len(bench.xyz0), ","), format(len(bench.tiled), ","),
          bench.density, float(np.mean(bench.tiledR)), args.seed))
    E("- Command: `%s`" % " ".join([os.path.basename(sys.executable)] + sys.argv))
    bench.WarmUpShaders()
    for name, run in (("matrix", bench.Matrix), ("crossover", bench.Crossover), ("peers", bench.Peers),
                      ("error", bench.Error), ("target", bench.Target), ("issue16", bench.Issue16)):
        if name in parts:
            t = time.perf_counter()
            load = LoadAverage()
            run()
            E("\n(%s: %.1f min; load average %s at its start, %s at its end)" % (
                name, (time.perf_counter() - t) / 60, load, LoadAverage()))
    E("\nCorrectness (density comparisons between methods and backends, tolerance %g): %s"
      % (args.tolerance, "none made in these parts" if not bench.checks and not bench.problems else
         ("all %d agree" % bench.checks) if not bench.problems else
         "PROBLEMS:\n" + "\n".join("- " + p for p in bench.problems)))
    E("\nTotal run time %.1f min; load average at the end %s." % ((time.perf_counter() - start) / 60,
                                                                 LoadAverage()))
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write("\n".join(bench.lines) + "\n")
    return 1 if bench.problems else 0


if __name__ == "__main__":
    sys.exit(main())
