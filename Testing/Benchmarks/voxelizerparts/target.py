"""Part target: Exact Gather (and ScatterSorted) on the GPU path of all the tiled water atoms at 256^3
against vtkPointDensityFilter (and OpenVDB) on the same grid."""

import numpy as np

from benchlib.grid import GridOf
from benchlib.peers import MakeDensityFilter, TimeDensityFilter
from benchlib.report import Fmt, Table
from benchlib.timing import TimeRuns
from benchlib.voxelizer import STAGES, Density, MakeVoxelizer, RunVoxelizer


def Run(bench):
    a = bench.args
    n = min(a.target_n, len(bench.tiled))
    xyz, r, poly = bench.GetScene("water", n)
    res = a.target_res
    origin, h, dims = GridOf(xyz, r, res)
    bench.Emit("\n### Target: Exact Gather, %s water atoms, %d^3, GPU path, against "
               "vtkPointDensityFilter\n" % (format(n, ","), res))
    results = {}
    first = None
    for method in a.target_methods:
        v = MakeVoxelizer(poly, res, "GPU", method)
        med, samples = TimeRuns(RunVoxelizer, v, a.target_runs, warmup=False)
        results[method] = (med, samples)
        bench.Log("target %s: %s" % (method, ", ".join("%.0f ms" % s["wall"] for s in samples)))
        d = Density(v)
        bench.checks += 1
        if first is None:
            first = (method, d)
        else:
            diff = float(np.max(np.abs(d - first[1])))
            bench.Log("target: max |%s - %s| = %.2g" % (method, first[0], diff))
            if diff > a.tolerance:
                bench.problems.append("target: max |density(%s) - density(%s)| = %.3g"
                                      % (method, first[0], diff))
        del v, d
    v = MakeVoxelizer(poly, res, "GPU", "ScatterSorted", samples=1)
    v.Update()
    image = v.GetOutput()
    radius = float(np.mean(r))
    pd = MakeDensityFilter(poly, image, radius)
    pdMs, pdTimes = TimeDensityFilter(pd, a.runs)
    bench.Log("target PDF: %s" % ", ".join("%.0f ms" % t for t in pdTimes))
    vdbRes = bench.GetOpenVDB().Time(xyz, r, h, origin + h / 2, a.runs)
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
    bench.Emit("Grid %dx%dx%d, h = %.4f nm. Times = `Update()` wall in ms (shaders compiled in "
               "the warm-up beforehand; no per-configuration warm-up for the voxelizer, whose "
               "runs take minutes). Stages = hash / scan / sort / voxelize / pyramid / readback "
               "(field data, medians).\n" % (dims[0], dims[1], dims[2], h))
    bench.Emit(Table(["what", "runs", "each run", "median", "stages", "/ vtkPointDensityFilter"], rows))
