"""Part peers: vtkPointDensityFilter and OpenVDB (rasterizeSpheres + sdfToFogVolume, half band 3) on
the matrix's water configurations, beside the voxelizer's times from the matrix."""

import numpy as np

from benchlib.grid import GridOf
from benchlib.peers import MakeDensityFilter, TimeDensityFilter
from benchlib.report import Fmt, Table
from benchlib.voxelizer import MakeVoxelizer


def PeerRow(bench, n, res, runs):
    xyz, r, poly = bench.GetScene("water", n)
    origin, h, dims = GridOf(xyz, r, res)
    # The voxelizer's image (for its points' bounds), from a cheap Sampled(1) run.
    v = MakeVoxelizer(poly, res, "GPU", "ScatterSorted", samples=1)
    v.Update()
    image = v.GetOutput()
    radius = float(np.mean(r))
    pd = MakeDensityFilter(poly, image, radius)
    pdMs, _ = TimeDensityFilter(pd, runs)
    vdb = bench.GetOpenVDB().Time(xyz, r, h, origin + h / 2, runs)
    return dict(n=len(xyz), res=res, dims=dims, pd=pdMs, vdb=vdb, radius=radius)


def PeerTable(rows):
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


def Run(bench):
    a = bench.args
    bench.Emit("\n### Peers: vtkPointDensityFilter and OpenVDB (water)\n")
    bench.Emit("Same points; vtkPointDensityFilter samples the voxelizer's voxel centres "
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
               % (float(np.mean(bench.tiledR)), a.runs))
    rows = []
    for n in a.sizes:
        for res in [x for x in a.resolutions if x <= a.peers_max_res]:
            row = PeerRow(bench, n, res, a.runs)
            for m in bench.matrix:
                if m["n"] == row["n"] and m["res"] == res:
                    row.update(gather=m["gather"], bestGPU=m["bestGPU"], cpu=m["cpu"])
            rows.append(row)
            bench.Log("peers N=%d %d^3: PDF %.0f ms" % (row["n"], res, row["pd"]))
    vdb = bench.GetOpenVDB()
    if vdb.reason:
        bench.Emit("\n(OpenVDB: %s)" % vdb.reason)
    bench.Emit("\n" + PeerTable(rows))
