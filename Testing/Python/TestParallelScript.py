"""The Particle Voxelizer as a user's script runs it, on 1 process and under MPI (issue 14).

    pvbatch TestParallelScript.py DIR                            # one process: the reference files
    mpiexec -n 3 pvbatch --symmetric TestParallelScript.py DIR   # compares its files with them

Every rank runs what a user writes: paraview.simple, OpenDataFile (it picks the ParticleAO reader
by extension), ParticleVoxelizer(Input=reader) with the proxy's defaults plus Resolution, SaveData
of the pyramid to .vdb and of the density to .pvti. Nothing else is set (no radius array, no
bounds, no class used directly). Readers: PDB (1tii.pdb), GRO (the first 6,000 atoms of
bigbox.gro.bz2), LAMMPS dump (the last frame of drum.lammpstrj; its first frame is empty), both
written to DIR/inputs-N. Variants: the defaults (Method and Backend Auto), Method Gather (Backend Auto), and
Method Gather with Backend "CPU (reference)".

With more than one rank, rank 0 reads back both the files of this run and of the one-process run:
.vdb with pyopenvdb (every grid, its voxel_size and transform), .pvti with vtkXMLPImageDataReader
(extent, origin, spacing). Gather: equal bit for bit; a scatter: within 1e-5. Each rank prints
its piece's extent, spacing, origin and mass (sum of density times h^3).
"""
import bz2
import os
import sys

import numpy as np
from paraview.simple import OpenDataFile, OutputPort, SaveData, Delete, LoadPlugin

LoadPlugin(os.environ["PARTICLEAO_PLUGIN"], remote=False, ns=globals())
import vtk  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from particleao_testing import check, mpi_finish, mpi_ranks, read_vdb  # noqa: E402

CONTROLLER, RANK, RANKS = mpi_ranks()
DATA = os.environ["PARTICLEAO_DATA"]
DIR = sys.argv[1]
INPUTS = os.path.join(DIR, "inputs-%d" % RANKS)  # per run: ctest may run the 2- and 3-rank entries at once


def small_gro():
    """The first 6,000 atoms of bigbox.gro (real water, nm), as a GRO file in DIR."""
    path = os.path.join(INPUTS, "bigbox-6000.gro")
    if RANK == 0:
        with bz2.open(os.path.join(DATA, "bigbox.gro.bz2"), "rt") as src:
            lines = [next(src) for _ in range(2 + 6000)]
            box = None
            for line in src:
                box = line
        with open(path + ".tmp", "w") as dst:
            dst.write(lines[0])
            dst.write("%5d\n" % 6000)
            dst.writelines(lines[2:])
            dst.write(box)
        os.replace(path + ".tmp", path)
    CONTROLLER.Barrier()
    return path


def last_frame():
    """The last frame of drum.lammpstrj (4,000 grains; its first frame is empty), as a dump file
    in DIR: a script that opens a series gets its first frame."""
    path = os.path.join(INPUTS, "drum-last.lammpstrj")
    if RANK == 0:
        with open(os.path.join(DATA, "drum.lammpstrj")) as src:
            text = src.read()
        with open(path + ".tmp", "w") as dst:
            dst.write(text[text.rindex("ITEM: TIMESTEP"):])
        os.replace(path + ".tmp", path)
    CONTROLLER.Barrier()
    return path


def run(case, path, variant):
    """The user's script; returns the stem of the files it wrote and the method used."""
    reader = OpenDataFile(path)
    vox = ParticleVoxelizer(Input=reader)  # noqa: F821 (defined by LoadPlugin)
    vox.Resolution = 72
    if variant.startswith("gather"):
        vox.Method = "Gather"
    if variant == "gather-cpu":
        vox.Backend = "CPU (reference)"
    vox.UpdatePipeline()
    stem = os.path.join(DIR, "%s-%s-%d" % (case, variant, RANKS))
    SaveData(stem + ".vdb", proxy=OutputPort(vox, 1))
    # Inline binary: this VTK cannot read back appended raw data (TestParallel.py says why).
    SaveData(stem + ".pvti", proxy=OutputPort(vox, 0), DataMode="Binary")
    image = vox.GetClientSideObject().GetOutputDataObject(0)
    density = image.GetPointData().GetArray("density")
    h = image.GetSpacing()[0]
    mass = float(vtk_to_numpy(density).astype(np.float64).sum()) * h ** 3 if density else 0.0
    method = image.GetFieldData().GetAbstractArray("method_used")
    print("[rank %d/%d] %s %s: reader %s, radius array %s, method %s, extent %s, spacing %.9g, "
          "origin %s, mass %.6f" % (
        RANK, RANKS, case, variant, reader.GetXMLName(), vox.RadiusArray[1],
        method.GetValue(0) if method else "?", image.GetExtent(), h,
        tuple(round(o, 9) for o in image.GetOrigin()), mass), flush=True)
    used = method.GetValue(0) if method else ""
    Delete(vox)
    Delete(reader)
    return stem, used


def read_pvti(path):
    r = vtk.vtkXMLPImageDataReader()
    r.SetFileName(path)
    r.Update()
    o = r.GetOutput()
    e = o.GetExtent()
    a = o.GetPointData().GetArray("density")
    shape = (e[5] - e[4] + 1, e[3] - e[2] + 1, e[1] - e[0] + 1)
    return e, o.GetOrigin(), o.GetSpacing(), (vtk_to_numpy(a).reshape(shape) if a else None)


def differ(got, want, exact):
    """Max |difference| and whether it is within the tolerance (bits for Gather)."""
    if got.shape != want.shape:
        return float("inf"), False
    d = float(np.abs(got.astype(np.float64) - want).max()) if got.size else 0.0
    return d, (np.array_equal(got.view(np.uint32), want.view(np.uint32)) if exact else d <= 1e-5)


def compare(case, variant, stem, exact):
    serial = os.path.join(DIR, "%s-%s-1" % (case, variant))
    what = "%s %s on %d ranks vs 1 process" % (case, variant, RANKS)
    try:
        import pyopenvdb  # noqa: F401
        got, want = read_vdb(stem + ".vdb"), read_vdb(serial + ".vdb")
        check(sorted(got) == sorted(want),
              "%s: .vdb grids %s (1 process: %s)" % (what, sorted(got), sorted(want)))
        for name in sorted(want):
            if name not in got:
                continue
            g, w = got[name], want[name]
            d, ok = differ(g[1], w[1], exact)
            check(g[0] == w[0] and g[2] == w[2] and g[3] == w[3] and ok,
                  "%s: .vdb grid %s: origin %s (%s), %s (%s), max |diff| %.3g%s" % (
                      what, name, g[0], w[0], g[2], w[2], d, ", bit for bit" if exact else ""))
    except ImportError:
        check(os.path.getsize(stem + ".vdb") > 0, "%s: wrote the .vdb (no pyopenvdb: not read back)" % what)
    ge, go, gs, gv = read_pvti(stem + ".pvti")
    we, wo, ws, wv = read_pvti(serial + ".pvti")
    d, ok = differ(gv, wv, exact) if gv is not None and wv is not None else (float("inf"), False)
    check(ge == we and go == wo and gs == ws and ok,
          "%s: .pvti extent %s (%s), origin %s (%s), spacing %s (%s), max |diff| %.3g" % (
              what, ge, we, go, wo, gs, ws, d))


def empty_first_frame():
    """drum.lammpstrj as opened: its first frame has no grains. Every rank's piece lies in the
    one-voxel grid that one process makes (spacing 1, the voxel's centre at 0.5), none with a
    negative size (a VTK warning, which fails the test). One process: see the README's MPI part."""
    reader = OpenDataFile(os.path.join(DATA, "drum.lammpstrj"))
    vox = ParticleVoxelizer(Input=reader)  # noqa: F821
    vox.Resolution = 72
    SaveData(os.path.join(DIR, "empty-%d.pvti" % RANKS), proxy=OutputPort(vox, 0), DataMode="Binary")
    local = vox.GetClientSideObject()
    image = local.GetOutputDataObject(0)
    whole = list(local.GetOutputInformation(0).Get(vtk.vtkStreamingDemandDrivenPipeline.WHOLE_EXTENT()))
    e = image.GetExtent()
    empty = any(e[2 * a + 1] < e[2 * a] for a in range(3))
    inside = empty or all(e[2 * a] == 0 and e[2 * a + 1] == 0 for a in range(3))
    check(whole == [0, 0, 0, 0, 0, 0] and inside and image.GetSpacing() == (1.0, 1.0, 1.0)
          and image.GetOrigin() == (0.5, 0.5, 0.5),
          "empty first frame: whole extent %s, this rank's %s, spacing %s, origin %s" % (
              whole, e, image.GetSpacing(), image.GetOrigin()))
    Delete(vox)
    Delete(reader)


def last_time_step():
    """drum.lammpstrj updated at its last time (UpdatePipeline(t)): every rank's piece of the
    density has the voxels of the one-process file of that frame (lammps-gather-cpu-1.pvti). The
    grid advertised before the update is the first frame's; the pieces must be of the last's."""
    reader = OpenDataFile(os.path.join(DATA, "drum.lammpstrj"))
    vox = ParticleVoxelizer(Input=reader)  # noqa: F821
    vox.Resolution = 72
    vox.Method = "Gather"
    vox.Backend = "CPU (reference)"
    vox.UpdatePipeline(reader.TimestepValues[-1])
    image = vox.GetClientSideObject().GetOutputDataObject(0)
    we, wo, ws, wv = read_pvti(os.path.join(DIR, "lammps-gather-cpu-1.pvti"))
    e = image.GetExtent()
    shape = (e[5] - e[4] + 1, e[3] - e[2] + 1, e[1] - e[0] + 1)
    a = image.GetPointData().GetArray("density")
    got = vtk_to_numpy(a).reshape(shape) if a and min(shape) > 0 else np.zeros((0, 0, 0), np.float32)
    want = wv[e[4]:e[5] + 1, e[2]:e[3] + 1, e[0]:e[1] + 1] if min(shape) > 0 else got
    d, ok = differ(got, want, True)
    check(ok and image.GetSpacing() == ws and image.GetOrigin() == wo and (min(shape) <= 0 or got.size > 1),
          "last time step: this rank's piece %s of %s, spacing %s (%s), max |diff| %.3g, bit for bit" % (
              e, we, image.GetSpacing(), ws, d))
    Delete(vox)
    Delete(reader)


os.makedirs(INPUTS, exist_ok=True)
cases = (("pdb", os.path.join(DATA, "1tii.pdb")), ("gro", small_gro()),
         ("lammps", last_frame()))
for case, path in cases:
    for variant in ("defaults", "gather", "gather-cpu"):
        stem, method = run(case, path, variant)
        CONTROLLER.Barrier()
        if RANKS > 1 and RANK == 0:
            try:  # a failure, not an exception: the other ranks wait in the next collective call
                compare(case, variant, stem, method == "Gather")
            except Exception as exc:
                check(False, "%s %s: reading the files back: %s: %s" % (
                    case, variant, type(exc).__name__, exc))
if RANKS > 1:
    empty_first_frame()
    last_time_step()
mpi_finish(CONTROLLER)
