"""Part matrix: per-stage times (field data time_*_ms) of the GPU backend with Gather, Scatter and
ScatterSorted and of the CPU reference, Exact coverage, on the water, sparse and random scenes at
every size and resolution of the run; configurations predicted over --max-run-s are skipped (and
listed); each density is checked against the CPU's (or the GPU Gather's)."""

import numpy as np

from benchlib.grid import BoxVoxels, GridOf
from benchlib.report import Fmt, Table
from benchlib.timing import TimeInterleaved
from benchlib.voxelizer import GPU_METHODS, STAGES, Density, MakeVoxelizer, RunVoxelizer


def Run(bench):
    a = bench.args
    bench.Emit("\n### Per-stage times (Exact coverage)\n")
    bench.Emit("Times in ms (medians); *wall* = the Python `Update()` call; *max abs diff* = the "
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
            xyz, r, poly = bench.GetScene(kind, n)
            for res in a.resolutions:
                origin, h, dims = GridOf(xyz, r, res)
                bv = BoxVoxels(xyz, r, origin, h, dims)
                ref, refName, results, skips = None, None, [], {}
                items, preds = [], {}
                for (backend, method), label in zip(variants, labels):
                    pred = bench.Predict(kind, label, bv)
                    if pred is not None and pred > a.max_run_s:
                        skips[label] = pred
                        continue
                    preds[label] = pred
                    items.append((label, MakeVoxelizer(poly, res, backend, method), bench.Runs(pred),
                                  pred is None or pred < 3.0))
                timed = TimeInterleaved(items, RunVoxelizer)
                for label, v, runs, _ in items:
                    med, samples = timed[label]
                    pred = preds[label]
                    walls = [x["wall"] for x in samples]
                    med["spread"] = (max(walls) - min(walls)) / med["wall"]
                    bench.Record(kind, label, bv, med["wall"] / 1e3)
                    out = v.GetOutput()
                    if list(out.GetDimensions()) != list(dims):
                        bench.problems.append("%s N=%d %d^3 %s: dims %s, expected %s" % (
                            kind, len(xyz), res, label, out.GetDimensions(), list(dims)))
                    results.append((label, med, runs, Density(v), pred))
                    bench.Log("%s N=%d %d^3 %s: %.0f ms (predicted %s)" % (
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
                    bench.checks += diff is not None
                    if diff is not None and diff > a.tolerance:
                        bench.problems.append("%s N=%d %d^3 %s: max |density - reference%s| = %.3g"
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
                    bench.matrix.append(dict(
                        n=len(xyz), res=res, gather=walls.get("GPU Gather"),
                        bestGPU=(bestGPU[4:], gpu[bestGPU]) if bestGPU else None,
                        cpu=walls.get("CPU")))
        bench.Emit("\n#### %s\n" % kind)
        bench.Emit(Table(["N", "res (dims)", "box voxels", "backend method", "runs"]
                         + STAGES + ["wall", "spread", "method_used", "max abs diff"], rows))
        bench.Emit("\nNot run (predicted s per run): %s" % ("none" if not skipped else
                                                            "; ".join(skipped)))
    bench.Emit("\n#### Summary: `Update()` wall, ms (medians; in parentheses: skipped, "
               "predicted s per run)\n")
    bench.Emit(Table(["scene", "N", "res"] + labels, summary))
