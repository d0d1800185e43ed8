"""vtkPParticleVoxelizer over MPI ranks: time per stage on 1, 2, ... ranks, ghost particles, bytes.

    /usr/bin/python3 Testing/Benchmarks/BenchmarkParallel.py [--ranks 1,2] [--resolution 64]
        [--runs 2] [--method Gather] [--markdown out.md]

The driver starts `mpiexec -n N pvbatch --symmetric` on this script (--worker) for each N. The
workers voxelize Data/bigbox.gro.bz2 (132,303 water atoms, real MD data; decompressed once) in
two decompositions of the particles over the ranks:
- "file order": the reader's pieces (particle i to rank i * N / count), what a text file gives;
- "z slabs": each rank starts with the particles whose centre lies in its z slab of the grid, what
  a domain-decomposed simulation hands over.
Each stage's time is the largest over the ranks (the ranks wait for the slowest), median of
--runs; the first run (shader compilation) is not counted. Rank 0 prints the table; the driver
joins the runs. The stages are the voxelizer's field data (time_*_ms). On a machine with fewer
cores than ranks x llvmpipe threads the ranks share the cores: read the ratios, not a speed-up.
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, HERE)
from benchlib.files import DEFAULT_GRO, PlainFile  # noqa: E402
STAGES = ["time_reduce_ms", "time_exchange_ms", "time_hash_ms", "time_scan_ms", "time_sort_ms",
          "time_voxelize_ms", "time_pyramid_ms", "time_readback_ms", "time_gather_ms", "time_total_ms"]


def worker(args):
    import numpy as np
    import particleao
    import vtk
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.vtkParallelCore import vtkMultiProcessController

    c = vtkMultiProcessController.GetGlobalController()
    rank, ranks = c.GetLocalProcessId(), c.GetNumberOfProcesses()
    reader = particleao.vtkParticleGROReader()
    reader.SetFileName(args.gro)
    results = {}
    for layout in ("file order", "z slabs"):
        if layout == "file order":
            reader.UpdatePiece(rank, ranks, 0)
            local = reader.GetOutput()
        else:
            reader.UpdatePiece(0, 1, 0)
            whole = reader.GetOutput()
            z = vtk_to_numpy(whole.GetPoints().GetData())[:, 2]
            edges = np.quantile(z, np.linspace(0, 1, ranks + 1))
            keep = (z >= edges[rank]) & ((z < edges[rank + 1]) | (rank == ranks - 1))
            xyz = vtk_to_numpy(whole.GetPoints().GetData())[keep]
            r = vtk_to_numpy(whole.GetPointData().GetArray("radius"))[keep]
            extract = vtk.vtkPolyData()
            points = vtk.vtkPoints()
            points.SetData(numpy_to_vtk(np.ascontiguousarray(xyz, dtype=np.float64), deep=True))
            extract.SetPoints(points)
            radius = numpy_to_vtk(np.ascontiguousarray(r, dtype=np.float64), deep=True)
            radius.SetName("radius")
            extract.GetPointData().AddArray(radius)
            local = extract
        data = vtk.vtkPolyData()
        data.ShallowCopy(local)
        vox = particleao.vtkPParticleVoxelizer()
        vox.SetInputData(data)
        vox.SetResolution(args.resolution)
        getattr(vox, "SetMethodTo" + args.method)()
        rows = []
        for run in range(args.runs + 1):
            vox.Modified()
            vox.UpdatePiece(rank, ranks, 0)
            fd = vox.GetOutput().GetFieldData()
            mine = [fd.GetArray(s).GetValue(0) if fd.GetArray(s) else 0.0 for s in STAGES]
            out = vtk.vtkDoubleArray()
            send = vtk.vtkDoubleArray()
            for v in mine:
                send.InsertNextValue(v)
            c.AllReduce(send, out, 0)  # MAX_OP: the slowest rank sets each stage
            if run > 0:
                rows.append([out.GetValue(i) for i in range(len(STAGES))])
        ghosts = fd.GetArray("ghost_particles").GetValue(0) if fd.GetArray("ghost_particles") else 0.0
        e = vox.GetOutput().GetExtent()
        voxels = (e[1] - e[0] + 1) * (e[3] - e[2] + 1) * (e[5] - e[4] + 1)
        per = vtk.vtkDoubleArray()
        mine = vtk.vtkDoubleArray()
        for v in (ghosts, data.GetNumberOfPoints(), voxels):
            mine.InsertNextValue(v)
        c.AllGather(mine, per)
        results[layout] = {
            "median": [statistics.median(r[i] for r in rows) for i in range(len(STAGES))],
            "ghosts": [per.GetValue(3 * r) for r in range(ranks)],
            "particles": [per.GetValue(3 * r + 1) for r in range(ranks)],
            "voxels": [per.GetValue(3 * r + 2) for r in range(ranks)],
            "levels": fd.GetArray("distributed_levels").GetValue(0) if fd.GetArray("distributed_levels") else 0,
            "method": fd.GetAbstractArray("method_used").GetValue(0),
            "backend": fd.GetAbstractArray("backend_used").GetValue(0),
        }
    if rank == 0:
        with open(args.json, "w") as f:
            json.dump({"ranks": ranks, "results": results}, f)


def table(runs):
    head = ["ranks", "particles", "stage ms:"] + [s[5:-3] for s in STAGES] + ["ghosts / rank", "voxels / rank"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for layout in ("file order", "z slabs"):
        for r in runs:
            res = r["results"][layout]
            n = r["ranks"]
            med = res["median"]
            lines.append("| %d | %s | | %s | %s | %s |" % (
                n, layout, " | ".join("%.0f" % v for v in med),
                "%.0f" % statistics.mean(res["ghosts"]), "%.0f" % statistics.mean(res["voxels"])))
    return "\n".join(lines)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--ranks", default="1,2")
    p.add_argument("--resolution", type=int, default=64)
    p.add_argument("--runs", type=int, default=2)
    p.add_argument("--method", default="Gather", choices=["Gather", "ScatterSorted"])
    p.add_argument("--markdown", help="also write the table to this file")
    p.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    p.add_argument("--gro", help=argparse.SUPPRESS)
    p.add_argument("--json", help=argparse.SUPPRESS)
    args = p.parse_args()
    if args.worker:
        worker(args)
        return
    tmp = tempfile.mkdtemp()
    gro = PlainFile(DEFAULT_GRO)
    runs = []
    for n in [int(v) for v in args.ranks.split(",")]:
        out = os.path.join(tmp, "ranks-%d.json" % n)
        cmd = ["mpiexec", "--allow-run-as-root", "--oversubscribe", "-n", str(n), "pvbatch", "--symmetric",
               os.path.abspath(__file__), "--worker", "--gro", gro, "--json", out,
               "--resolution", str(args.resolution), "--runs", str(args.runs), "--method", args.method]
        print("$", " ".join(cmd), flush=True)
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        with open(out) as f:
            runs.append(json.load(f))
        res = runs[-1]["results"]["file order"]
        print("  %d rank(s): %s/%s, %d distributed level(s)" % (n, res["method"], res["backend"], res["levels"]))
    text = ("bigbox.gro (132,303 atoms), resolution %d, %s; stage = max over ranks, median of %d runs\n\n%s\n"
            % (args.resolution, args.method, args.runs, table(runs)))
    print(text)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(text)
    shutil.rmtree(tmp)


if __name__ == "__main__":
    main()  # (no sys.exit: in pvbatch it skips MPI_Finalize)
