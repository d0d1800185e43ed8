"""Helpers shared by ParticleAO's Python tests (imported from the tests' own folder)."""
import math

import numpy as np
import vtk
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

FAILURES = []  # what check() found wrong, in order
PREFIX = ""    # printed before each check's outcome (mpi_ranks(): "[rank r/n] ")


def check(ok, what):
    """Print one check's outcome; a failed one is kept in FAILURES (the test's exit status).
    Returns `ok`."""
    print(PREFIX + ("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        FAILURES.append(what)
    return ok


def exit_status():
    """The end of a test without cases: say how many checks failed (or "ok"); the exit status."""
    if FAILURES:
        print(f"{len(FAILURES)} check(s) failed")
        return 1
    print("ok")
    return 0


def mpi_ranks():
    """(controller, rank, ranks) of this process under `mpiexec ... pvbatch --symmetric` (one
    rank without MPI). From then on check() names the rank: "[rank r/n] ok   ..."."""
    global PREFIX
    from vtkmodules.vtkParallelCore import vtkMultiProcessController
    controller = vtkMultiProcessController.GetGlobalController()
    rank, ranks = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()
    PREFIX = "[rank %d/%d] " % (rank, ranks)
    return controller, rank, ranks


def all_ranks(controller, ok):
    """True on every rank when `ok` is true on all (collective)."""
    out, mine = vtk.vtkIntArray(), vtk.vtkIntArray()
    mine.InsertNextValue(1 if ok else 0)
    controller.AllReduce(mine, out, 1)  # 1 = MIN_OP
    return out.GetValue(0) == 1


def mpi_finish(controller):
    """The end of an MPI test (collective): each rank says whether every rank passed; exits with
    1 if one failed. Success returns: pvbatch's sys.exit(0) would skip MPI_Finalize."""
    import sys
    ok = all_ranks(controller, not FAILURES)
    print("[rank %d] %s" % (controller.GetLocalProcessId(), "ok" if ok else "FAILED: %s" % FAILURES),
          flush=True)
    if not ok:
        sys.exit(1)


def run_case(namespace, failures, cleanup=None):
    """The test program's main: run the case sys.argv[1] names among the namespace's case_*
    functions, then `cleanup`; print the failures' count; the exit status (2: no such case)."""
    import os
    import sys
    cases = {name[5:]: f for name, f in namespace.items() if name.startswith("case_")}
    if len(sys.argv) != 2 or sys.argv[1] not in cases:
        print(f"usage: {os.path.basename(sys.argv[0])} <case>; cases:", " ".join(cases))
        return 2
    try:
        cases[sys.argv[1]]()
    finally:
        if cleanup:
            cleanup()
    print("failures:", len(failures))
    return 1 if failures else 0


def voxelizer(poly, **settings):
    """A vtkParticleVoxelizer on `poly`, not updated. Each setting calls its setter: a string
    names a mode (Backend="GPU": SetBackendToGPU()), a tuple is the arguments (Bounds=(0, 1, 0, 1,
    0, 1): SetBounds(0, 1, 0, 1, 0, 1)), any other value the one argument (Resolution=32)."""
    import particleao
    vox = particleao.vtkParticleVoxelizer()
    vox.SetInputData(poly)
    for name, value in settings.items():
        if isinstance(value, str):
            getattr(vox, "Set%sTo%s" % (name, value))()
        elif isinstance(value, tuple):
            getattr(vox, "Set" + name)(*value)
        else:
            getattr(vox, "Set" + name)(value)
    return vox


def voxelize_window(center, r, window, **settings):
    """One sphere (centre in double, radius r) voxelized with Exact coverage on the window
    (x0, y0, z0, n): n^3 unit voxels from (x0, y0, z0); `settings` as voxelizer()'s. Returns the
    voxelizer, updated."""
    x0, y0, z0, n = window
    points = vtk.vtkPoints()
    points.SetDataTypeToDouble()
    points.InsertNextPoint(*center)
    poly = vtk.vtkPolyData()
    poly.SetPoints(points)
    vox = voxelizer(poly, Radius=r, Bounds=(x0, x0 + n, y0, y0 + n, z0, z0 + n), Resolution=n,
                    Coverage="Exact", **settings)
    vox.Update()
    return vox


def read_vdb(path):
    """Every grid of a .vdb file (pyopenvdb): name -> (lowest active voxel, its active bounding
    box's values as float32 [x, y, z], metadata voxel_size/resolution/level, transform's text)."""
    import pyopenvdb
    grids, _ = pyopenvdb.readAll(path)
    out = {}
    for g in grids:
        lo, hi = g.evalActiveVoxelBoundingBox()
        a = np.zeros(tuple(int(hi[i] - lo[i] + 1) for i in range(3)), np.float32)
        if g.activeVoxelCount() > 0:
            g.copyToArray(a, ijk=lo)
        meta = {k: g[k] for k in g.metadata if k in ("voxel_size", "resolution", "level")}
        out[g.name] = (tuple(lo), a, meta, str(g.transform))
    return out


def read_particles(cls, path, time=None, reader=None):
    """Update a particleao reader `cls` (new, or `reader` again with a new file; at time step
    `time`, None: Update()), its messages observed; returns (reader, output, log)."""
    if reader is None:
        import particleao
        reader = getattr(particleao, cls)()
        reader.log = observe(reader)
    reader.log["errors"].clear()
    reader.log["warnings"].clear()
    reader.SetFileName(path)
    if time is None:
        reader.Update()
    else:
        reader.UpdateInformation()
        reader.UpdateTimeStep(time)
    return reader, reader.GetOutput(), reader.log


def point_array(poly, name):
    """A point array as numpy (a vtkStringArray as a list of str); None where there is none."""
    a = poly.GetPointData().GetAbstractArray(name)
    if a is None:
        return None
    if isinstance(a, vtk.vtkStringArray):
        return [a.GetValue(i) for i in range(a.GetNumberOfValues())]
    return vtk_to_numpy(a)


def point_coords(poly):
    """The points as an (N, 3) numpy array ((0, 3) without points)."""
    return vtk_to_numpy(poly.GetPoints().GetData()) if poly.GetPoints() else np.zeros((0, 3))


def ao_image(mapper):
    """A vtkParticleAOMapper's A per pixel as float64 (rows from the bottom; NaN: no particle)."""
    a = vtk.vtkFloatArray()
    size = [0, 0]
    assert mapper.GetAOImage(a, size), "no AO image"
    return vtk_to_numpy(a).reshape(size[1], size[0]).astype(np.float64)


class AOWindow:
    """One off-screen window of `size` (VTK's default multisampling) whose renderer draws `poly`
    with a vtkParticleAOMapper in AO-only mode (its messages collected in `log`)."""

    def __init__(self, poly, size):
        import particleao
        self.mapper = particleao.vtkParticleAOMapper()
        self.mapper.SetInputData(poly)
        self.mapper.SetAOOnly(True)
        self.log = observe(self.mapper)
        view = particleao.OffscreenView(self.mapper, size, multisamples=None)
        self.actor, self.renderer, self.window = view.actor, view.renderer, view.window


def observe(obj):
    """Collect an object's error and warning messages (observed: VTK does not print them).
    Returns {"errors": [...], "warnings": [...]}, filled as the object reports."""
    log = {"errors": [], "warnings": []}

    def on(kind):
        def callback(caller, event, calldata):
            log[kind].append(calldata)
        callback.CallDataType = vtk.VTK_STRING
        return callback

    obj.AddObserver("ErrorEvent", on("errors"))
    obj.AddObserver("WarningEvent", on("warnings"))
    return log


def spheres(centres, radii):
    """vtkPolyData of spheres: points (double), one vertex cell each (what the sphere mappers
    draw), and a "radius" point array (double; one value broadcast to all)."""
    centres = np.ascontiguousarray(np.asarray(centres, dtype=np.float64).reshape(-1, 3))
    points = vtk.vtkPoints()
    points.SetData(numpy_to_vtk(centres, deep=True))
    poly = vtk.vtkPolyData()
    poly.SetPoints(points)
    verts = vtk.vtkCellArray()
    for i in range(len(centres)):
        verts.InsertNextCell(1)
        verts.InsertCellPoint(i)
    poly.SetVerts(verts)
    r = numpy_to_vtk(np.broadcast_to(np.asarray(radii, dtype=np.float64), (len(centres),)).copy(), deep=True)
    r.SetName("radius")
    poly.GetPointData().AddArray(r)
    return poly


def closed_shell(radius=6.0):
    """A sphere of radius 1 at the centre of a closed shell of `radius`, one sphere thick: a
    Fibonacci lattice of overlapping spheres of radius 0.8, 600 of them at radius 6 (the same
    spacing at other radii). Returns (centres, radii)."""
    n = int(round(600 * (radius / 6.0) ** 2))
    i = np.arange(n) + 0.5
    phi = np.arccos(1 - 2 * i / n)
    theta = math.pi * (1 + 5**0.5) * i
    shell = radius * np.column_stack([np.cos(theta) * np.sin(phi), np.sin(theta) * np.sin(phi), np.cos(phi)])
    return np.vstack([[0, 0, 0], shell]), np.concatenate([[1.0], np.full(n, 0.8)])
