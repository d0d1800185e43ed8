"""Part crossover: Gather against Scatter and ScatterSorted on fixed grids (SetBounds, h = 0.1), random
spheres of one radius as N grows, then one N as r / h grows; what Method Auto picks at each point;
the plot voxelizer_crossover.png."""

import os

import numpy as np

from benchlib import scenes
from benchlib.grid import BoxVoxels, GridOf
from benchlib.plots import Dress, Figure, Save
from benchlib.report import Fmt, Table
from benchlib.timing import TimeInterleaved
from benchlib.voxelizer import GPU_METHODS, Density, MakeVoxelizer, RunVoxelizer


def Run(bench):
    a = bench.args
    h = 0.1
    bench.Emit("\n### Gather / scatter crossover (fixed grids, SetBounds, h = %g, Exact)\n" % h)
    bench.Emit("Random uniform centres (seed %d) in a cube of res x h, one radius; the grid is "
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
                poly = scenes.MakePolyData(xyz, radii)
                origin, hh, dims = GridOf(xyz, radii, res, bounds)
                bv = BoxVoxels(xyz, radii, origin, hh, dims)
                phi = n * 4.0 / 3.0 * np.pi * (rOverH * h) ** 3 / L ** 3
                times, dens, preds, items = {}, {}, {}, []
                for method in GPU_METHODS:
                    pred = bench.Predict("crossover%d" % res, method, bv)
                    if pred is not None and pred > a.crossover_max_run_s:
                        times[method], preds[method] = None, pred
                        continue
                    items.append((method, MakeVoxelizer(poly, res, "GPU", method, bounds=bounds),
                                  bench.Runs(pred), pred is None or pred < 3.0))
                timed = TimeInterleaved(items, RunVoxelizer)
                for method, v, _, _ in items:
                    med = timed[method][0]
                    bench.Record("crossover%d" % res, method, bv, med["wall"] / 1e3)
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
                    bench.checks += len(diffs)
                    if diff is not None and diff > a.tolerance:
                        bench.problems.append("crossover %d^3 N=%d r=%gh: max |scatter - gather| = %.3g"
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
                bench.Log("crossover %d^3 N=%d r=%gh: %s, auto %s" % (
                    res, n, rOverH, ", ".join("%s %.0f" % (m, t) for m, t in measured.items()), auto))
        bench.Emit("\n#### %d^3, %s\n" % (res, "N grows, r = %g h" % rh[0] if sweepName == "N"
                                           else "r / h grows, N = %s" % format(ns[0], ",")))
        bench.Emit(Table(["N", "r / h", "phi", "per voxel"] + GPU_METHODS
                         + ["Gather / best scatter", "fastest", "Auto picks", "max diff"], rows))
        curves.append((sweepName, res, points))
    if a.plots:
        PlotCrossover(bench, curves)


def PlotCrossover(bench, curves):
    _, fig, axes = Figure(3, (16, 5))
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
    Dress(ax, "N (r = 1.5 h, fixed grid)", "Update() wall, ms (median)", "time as N grows")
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
    Dress(ax, "sphere boxes per voxel (box voxels / voxels)", "Gather / min(Scatter, ScatterSorted)",
          "crossover: Gather time over the best scatter", ylog=False)
    # 3: times against r / h.
    ax = axes[2]
    for _, res, points in rCurves:
        for m in GPU_METHODS:
            pts = [(p["rh"], p["times"].get(m)) for p in points if p["times"].get(m)]
            if pts:
                ax.plot([q[0] for q in pts], [q[1] for q in pts], marker="o", color=colors[m],
                        label="%s, %d^3, N = %s" % (m, res, format(points[0]["n"], ",")))
    Dress(ax, "r / h (fixed N and grid)", "Update() wall, ms (median)", "time as the radius grows")
    path = os.path.join(bench.args.plots, "voxelizer_crossover.png")
    Save(fig, path, "vtkParticleVoxelizer, GPU path on llvmpipe (2 cores), Exact coverage: gather vs "
         "scatter")
    bench.Log("wrote " + path)
