"""Part error: Exact and Sampled(k), k = 1..8, on both backends against the PyPI package `overlap`
(exact sphere-hexahedron volumes) on a small scene of non-overlapping spheres: max, RMS and mass
error; the GPU times on a bigger water scene; the plot voxelizer_error_vs_overlap.png."""

import os
import time

import numpy as np

from benchlib import scenes
from benchlib.plots import Dress, Figure, Save
from benchlib.report import Fmt, Table
from benchlib.timing import TimeInterleaved
from benchlib.voxelizer import Density, MakeVoxelizer, RunVoxelizer


def Run(bench):
    a = bench.args
    try:
        import overlap
    except ImportError:
        bench.Emit("\n(time against error: the PyPI package `overlap` is not importable here; run "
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
    poly = scenes.MakePolyData(xyz, radii)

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
    bxyz, br, bpoly = bench.GetScene(kind, bn)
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
        items = [(method, MakeVoxelizer(bpoly, bres, "GPU", method, samples=k), a.runs, True)
                 for method in a.error_methods]
        timed = TimeInterleaved(items, RunVoxelizer)
        times = {method: timed[method][0]["wall"] for method in a.error_methods}
        bench.Log("error %s: %s" % (name, ", ".join("%s %.0f ms" % kv for kv in times.items())))
        g = errs["GPU"]
        rows.append([name, "%.2e" % g[0], "%.2e" % g[1], "%+.1e" % g[2],
                     "%.2e / %.2e" % errs["CPU"][:2]]
                    + [Fmt(times[m]) for m in a.error_methods])
        curve.append(dict(name=name, k=k, max=g[0], rms=g[1], times=times))
    bench.Emit("\n### Time against error (Exact vs Sampled(k))\n")
    bench.Emit("Error scene: %d random non-overlapping spheres, radii uniform in [0.5, 3] h, "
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
    bench.Emit("\n" + Table(["coverage", "GPU max", "GPU RMS", "GPU mass", "CPU max / RMS"]
                            + ["time %s" % m for m in a.error_methods], rows))
    exact = curve[0]
    if exact["max"] > 1e-3:
        bench.Emit("\n**Exact's error is %.2e (max) against `overlap`: more than float rounding. "
                   "ParticleAOCoverageExact.glsl was being finished when this ran; treat this as a problem "
                   "of that formula, not as the method's accuracy.**" % exact["max"])
    if a.plots:
        PlotError(bench, curve, (kind, len(bxyz), bres), res, len(xyz))


def PlotError(bench, curve, scene, res, nspheres):
    _, fig, axes = Figure(2, (12, 5), sharex=True)
    sampled = [c for c in curve if c["k"] > 0]
    exact = curve[0]
    for ax, key, title in ((axes[0], "max", "max |d - ref|"), (axes[1], "rms", "RMS(d - ref)")):
        for mi, method in enumerate(bench.args.error_methods):
            color = "C%d" % mi
            ax.plot([c["times"][method] for c in sampled], [max(c[key], 1e-9) for c in sampled],
                    marker="o", color=color, label="Sampled(k), %s" % method)
            ax.plot([exact["times"][method]], [max(exact[key], 1e-9)], marker="*",
                    markersize=15, linestyle="none", color=color, label="Exact, %s" % method)
            for c in sampled:
                ax.annotate("k=%d" % c["k"], (c["times"][method], max(c[key], 1e-9)),
                            textcoords="offset points", xytext=(4, 4), fontsize=7, color=color)
        Dress(ax, "GPU Update() wall, ms (%s, %s atoms, %d^3)" % (scene[0], format(scene[1], ","), scene[2]),
              "%s vs overlap (%d spheres, %d^3)" % (title, nspheres, res), title, legend=8, loc="lower left")
    path = os.path.join(bench.args.plots, "voxelizer_error_vs_overlap.png")
    Save(fig, path, "vtkParticleVoxelizer: time against error, Exact vs Sampled(k) (llvmpipe, 2 cores)",
         dpi=110)
    bench.Log("wrote " + path)
