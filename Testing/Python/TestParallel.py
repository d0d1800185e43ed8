"""ParaView over MPI: the plugin under `mpiexec -n N pvbatch --symmetric`, against one process.

    mpiexec --allow-run-as-root --oversubscribe -n 3 pvbatch --symmetric TestParallel.py CASE [DIR]

Cases (every rank runs the script; ParaView's pipeline hands each rank its piece):
- voxels: the plugin's PDB reader (pieces in file order) -> "Particle Voxelizer" on real data
  (1tii.pdb, rho.pdb); every rank's piece of every pyramid level equals the same voxels of the
  serial vtkParticleVoxelizer (run on rank 0 on the whole file, broadcast) bit for bit for Gather (GPU
  and CPU backends) and to 2 ulp for ScatterSorted; the shares cover the whole grid; the
  distributed image's whole extent is the serial grid's. Also particles that are all on rank 0.
- vdb: the pyramid saved with Save Data as one .vdb from the distributed image; read back with
  pyopenvdb on rank 0, every grid equals the serial writer's file of the serial voxelizer.
- pvti: the distributed image saved with ParaView's parallel XML image writer, read back on
  rank 0, equals the serial density (ParaView's writers take the distributed image).
- errors: a NaN radius on the last rank only: every rank reports an error and returns (none
  waits forever), the next update with valid data works.
- render DIR: screenshots of the "Particle AO" representation (Cone Traced, Ray Cast; AO only)
  and of the voxelizer's density as a Volume, composited by IceT; with one rank they are written
  to DIR as the reference, with more they are compared with DIR's (ctest runs the serial case
  first, as a fixture). With one rank the two AO screenshots are first checked against the plain
  serial vtkParticleAOMapper (a VTK render window of its own, the same file, camera and settings):
  the screenshot's grey is the mapper's A (GetAOImage) within 8-bit rounding (serial_ao_check).
- pyramid: a file whose first half is a lattice of disjoint spheres and second half a dense
  cluster far from it (the pieces in file order: the first rank a packing, the last a molecule-like
  blob): "Particle AO" with ConePyramid Automatic reads on every rank the kind the serial
  vtkParticleAOMapper reads for the whole file, by the whole scene's union fraction.
- xdisplay_test: the pyramid case with FailXDisplayTest.c preloaded, which fails the X connection
  of ParaView's rendering-capability test on one rank (as the sandbox's X failures do). Every rank
  checks that the library is loaded and armed; with pvbatch's --disable-xdisplay-test the run
  passes, without it the run hangs (that rank delivers data to rank 0 while the others
  composite) and ctest's TIMEOUT fails it.
A failed check or any VTK error/warning (ctest's FAIL_REGULAR_EXPRESSION) fails the test.
"""
import math
import os
import sys
import tempfile

import numpy as np
from paraview.simple import (CreateView, Delete, GetColorTransferFunction, GetOpacityTransferFunction,
                             LoadPlugin, OutputPort, Render,
                             SaveData, SaveScreenshot, Show, UpdatePipeline)

LoadPlugin(os.environ["PARTICLEAO_PLUGIN"], remote=False, ns=globals())
import particleao  # noqa: E402  before the first GetClientSideObject()
import vtk  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from particleao_testing import check, mpi_finish, mpi_ranks, read_vdb  # noqa: E402

CONTROLLER, RANK, RANKS = mpi_ranks()
DATA = os.environ["PARTICLEAO_DATA"]
TMP = os.environ.get("PARTICLEAO_TEST_TMP", tempfile.gettempdir())  # where the vdb and pvti cases write


def values(image):
    """Point scalars of an image piece as a (z, y, x) array, with its extent."""
    e = image.GetExtent()
    shape = (e[5] - e[4] + 1, e[3] - e[2] + 1, e[1] - e[0] + 1)
    a = image.GetPointData().GetScalars()
    if a is None or min(shape) <= 0:
        return e, np.zeros((0, 0, 0), np.float32)
    return e, vtk_to_numpy(a).reshape(shape)


def serial(path, resolution, method, backend):
    """The serial vtkParticleVoxelizer on the whole file (the reference), its pyramid blocks."""
    reader = particleao.vtkParticlePDBReader()
    reader.SetFileName(path)
    vox = particleao.vtkParticleVoxelizer()
    vox.SetInputConnection(reader.GetOutputPort())
    vox.SetResolution(resolution)
    getattr(vox, "SetMethodTo" + method)()
    getattr(vox, "SetBackendTo" + backend)()
    vox.Update()
    mb = vox.GetOutputDataObject(1)
    return [values(mb.GetBlock(i))[1] for i in range(mb.GetNumberOfBlocks())], vox


def shared_serial(path, resolution, method, backend):
    """serial() run once, on rank 0, and broadcast: (levels, whole extent) on every rank (each
    rank running its own serial voxelizer would multiply the reference's work by the ranks, on a
    machine with fewer cores than ranks)."""
    header = vtk.vtkIntArray()
    header.SetNumberOfValues(64)
    header.Fill(0)
    levels = []
    if RANK == 0:
        levels, direct = serial(path, resolution, method, backend)
        values_ = [len(levels)] + list(direct.GetOutput().GetExtent())
        for a in levels:
            values_ += list(a.shape)
        for i, v in enumerate(values_):
            header.SetValue(i, v)
    CONTROLLER.Broadcast(header, 0)
    count = header.GetValue(0)
    whole = [header.GetValue(1 + i) for i in range(6)]
    out = []
    for level in range(count):
        shape = tuple(header.GetValue(7 + 3 * level + i) for i in range(3))
        data = vtk.vtkFloatArray()
        data.SetNumberOfValues(int(np.prod(shape)))
        if RANK == 0:
            vtk_to_numpy(data)[:] = levels[level].ravel()
        CONTROLLER.Broadcast(data, 0)
        out.append(vtk_to_numpy(data).reshape(shape).copy())
    return out, whole


def compare_levels(pieces, reference, exact, what):
    """Each rank's piece of each level against the same voxels of the serial levels."""
    worst, bitwise = 0.0, True
    for level, piece in enumerate(pieces):
        e, got = values(piece)
        if got.size == 0:
            continue
        want = reference[level][e[4]:e[5] + 1, e[2]:e[3] + 1, e[0]:e[1] + 1]
        if want.shape != got.shape:
            check(False, "%s: level %d piece %s has shape %s, serial %s" % (what, level, e, got.shape, want.shape))
            return
        bitwise = bitwise and np.array_equal(got.view(np.uint32), want.view(np.uint32))
        worst = max(worst, float(np.abs(got - want).max()))
    if exact:
        check(bitwise, "%s: every level's piece has the serial bits (max |diff| %.3g)" % (what, worst))
    else:
        check(worst <= 2.4e-7, "%s: every level's piece within 2 ulp of serial (max |diff| %.3g)" % (what, worst))


def coverage_of_shares(extent, whole):
    """Rank 0: do the ranks' level-0 extents cover the whole extent (and each a part of it)?"""
    gathered = vtk.vtkIntArray()
    mine = vtk.vtkIntArray()
    for v in extent:
        mine.InsertNextValue(v)
    CONTROLLER.AllGather(mine, gathered)
    extents = [[gathered.GetValue(6 * r + i) for i in range(6)] for r in range(RANKS)]
    covered = np.zeros((whole[5] + 1, whole[3] + 1, whole[1] + 1), bool)
    for e in extents:
        if e[1] >= e[0]:
            covered[e[4]:e[5] + 1, e[2]:e[3] + 1, e[0]:e[1] + 1] = True
    parts = all(e != list(whole) for e in extents)
    return bool(covered.all()), parts, extents


def case_voxels():
    # The software GL's kernels at 64 and 48 voxels (rho.pdb, 52,000 atoms: at 80 they took 3/4
    # of the entry's time), the CPU's at 96 and 80.
    for name, resolutions in (("1tii.pdb", (64, 96)), ("rho.pdb", (48, 80))):
        path = os.path.join(DATA, name)
        reader = ParticleAOPDBReader(FileName=path)  # noqa: F821 (defined by LoadPlugin)
        for method, backend, exact in (("Gather", "GPU", True), ("Gather", "CPU", True),
                                       ("ScatterSorted", "GPU", False)):
            resolution = resolutions[backend == "CPU"]
            vox = ParticleVoxelizer(Input=reader)  # noqa: F821
            vox.Resolution = resolution
            vox.Method = {"Gather": "Gather", "ScatterSorted": "Scatter (sorted)"}[method]
            vox.Backend = {"GPU": "GPU", "CPU": "CPU (reference)"}[backend]
            UpdatePipeline(proxy=vox)
            local = vox.GetClientSideObject()
            mb = local.GetOutputDataObject(1)
            image = local.GetOutputDataObject(0)
            what = "%s %s/%s on %d ranks" % (name, method, backend, RANKS)
            reference, whole = shared_serial(path, resolution, method, backend)
            fd = image.GetFieldData()
            print("[rank %d] %s: extent %s, ghost particles %d, distributed levels %d, method %s" % (
                RANK, what, image.GetExtent(), fd.GetArray("ghost_particles").GetValue(0),
                fd.GetArray("distributed_levels").GetValue(0),
                fd.GetAbstractArray("method_used").GetValue(0)), flush=True)
            compare_levels([mb.GetBlock(i) for i in range(mb.GetNumberOfBlocks())], reference, exact, what)
            key = vtk.vtkStreamingDemandDrivenPipeline.WHOLE_EXTENT()
            advertised = list(local.GetOutputInformation(0).Get(key))
            check(advertised == whole, "%s: the pipeline's WHOLE_EXTENT %s is the serial grid's %s" % (
                what, advertised, whole))
            covered, parts, extents = coverage_of_shares(list(image.GetExtent()), whole)
            check(covered and parts, "%s: the shares %s cover the grid, each a part of it" % (what, extents))
            Delete(vox)
        Delete(reader)

    # All particles on rank 0 (as ParaView's sources that cannot split make them).
    reader = particleao.vtkParticlePDBReader()
    reader.SetFileName(os.path.join(DATA, "1tii.pdb"))
    reader.Update()
    data = reader.GetOutput() if RANK == 0 else vtk.vtkPolyData()
    vox = particleao.vtkPParticleVoxelizer()
    vox.SetInputData(data)
    vox.SetResolution(64)
    vox.SetMethodToGather()
    vox.SetBackendToGPU()  # as the reference (Auto is the CPU on a software GL)
    vox.UpdatePiece(RANK, RANKS, 0)
    reference, _ = shared_serial(os.path.join(DATA, "1tii.pdb"), 64, "Gather", "GPU")
    mb = vox.GetOutputDataObject(1)
    compare_levels([mb.GetBlock(i) for i in range(mb.GetNumberOfBlocks())], reference, True,
                   "1tii.pdb all on rank 0, Gather")


def gather(path, resolution):
    """"Particle Voxelizer" (Gather, Backend GPU) on the plugin's PDB reader of `path`: what the
    vdb and pvti cases save, and serial(path, resolution, "Gather", "GPU") compares."""
    reader = ParticleAOPDBReader(FileName=path)  # noqa: F821 (defined by LoadPlugin)
    vox = ParticleVoxelizer(Input=reader)  # noqa: F821
    vox.Resolution = resolution
    vox.Method = "Gather"
    vox.Backend = "GPU"  # as the reference (Auto is the CPU on a software GL)
    return vox


def case_vdb():
    if not hasattr(particleao, "vtkPParticleVDBWriter"):
        check(True, "this build has no OpenVDB: nothing to write")
        return
    path = os.path.join(DATA, "1tii.pdb")
    parallel_file = os.path.join(TMP, "parallel-%d.vdb" % RANKS)
    serial_file = os.path.join(TMP, "serial-%d.vdb" % RANKS)
    SaveData(parallel_file, proxy=OutputPort(gather(path, 64), 1))
    if RANK == 0:
        _, direct = serial(path, 64, "Gather", "GPU")
        writer = particleao.vtkParticleVDBWriter()
        writer.SetInputConnection(direct.GetOutputPort(1))
        writer.SetFileName(serial_file)
        check(writer.Write() == 1, "serial writer wrote %s" % serial_file)
        try:
            import pyopenvdb  # noqa: F401
        except ImportError:
            check(os.path.getsize(parallel_file) > 0, "wrote %s (pyopenvdb missing: not read back)" % parallel_file)
            return
        got, want = read_vdb(parallel_file), read_vdb(serial_file)
        check(sorted(got) == sorted(want), "grids %s (serial %s)" % (sorted(got), sorted(want)))
        same = all(k in got and got[k][0] == want[k][0] and np.array_equal(got[k][1], want[k][1]) for k in want)
        check(same, "%d grids read back from the distributed write equal the serial file's" % len(want))


def case_pvti():
    path = os.path.join(DATA, "rho.pdb")
    out = os.path.join(TMP, "rho-%d.pvti" % RANKS)
    vox = gather(path, 48)  # 48 voxels: the software GL's gather on 52,000 atoms is slow
    # Inline binary: Debian's VTK cannot read back the default appended data (its XML parser
    # stops at the raw bytes: "not well-formed (invalid token)"; shared/STACK.md).
    SaveData(out, proxy=OutputPort(vox, 0), DataMode="Binary")
    CONTROLLER.Barrier()
    if RANK == 0:
        r = vtk.vtkXMLPImageDataReader()
        r.SetFileName(out)
        r.Update()
        got = values(r.GetOutput())[1]
        want = serial(path, 48, "Gather", "GPU")[0][0]
        check(got.shape == want.shape and np.array_equal(got, want),
              "the .pvti of %d pieces read back equals the serial density %s" % (RANKS, want.shape))


def case_errors():
    errors = []

    def on_error(obj, event, data=None):
        errors.append(str(data))

    on_error.CallDataType = vtk.VTK_STRING
    reader = particleao.vtkParticlePDBReader()
    reader.SetFileName(os.path.join(DATA, "il2.pdb"))
    reader.UpdatePiece(RANK, RANKS, 0)
    data = vtk.vtkPolyData()
    data.DeepCopy(reader.GetOutput())
    vox = particleao.vtkPParticleVoxelizer()
    vox.SetInputData(data)
    vox.SetResolution(32)
    vox.AddObserver("ErrorEvent", on_error)
    executive = vox.GetExecutive()
    executive.AddObserver("ErrorEvent", on_error)
    if RANK == RANKS - 1:
        data.GetPointData().GetArray("radius").SetValue(3, math.nan)
    vox.UpdatePiece(RANK, RANKS, 0)
    mine = [e for e in errors if "radius" in e or "another rank" in e]
    check(len(mine) >= 1, "an error on every rank: %s" % (mine[:1],))
    if RANK == RANKS - 1:
        check(any("rank %d" % RANK in e and "radius" in e for e in errors), "the bad rank's error names it and the radius")
    # Fixed: the next update works on every rank.
    errors.clear()
    if RANK == RANKS - 1:
        data.GetPointData().GetArray("radius").SetValue(3, 1.5)
        data.Modified()
    vox.Modified()
    vox.UpdatePiece(RANK, RANKS, 0)
    check(not errors and vox.GetOutput().GetNumberOfPoints() > 0, "after the fix every rank has its piece")


def screenshot(view, path):
    SaveScreenshot(path, view, ImageResolution=[300, 300], TransparentBackground=0)


def png(path):
    r = vtk.vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    w, h, _ = r.GetOutput().GetDimensions()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3].astype(float)


class SerialAO:
    """The plain serial vtkParticleAOMapper on 1tii.pdb in a VTK render window of its own, with
    the mapper's defaults, AO only, the camera of the view. It renders what the view renders, in
    the same order (Cone Traced once, then Ray Cast 4 x 16 rays), so that the ray caster's frames,
    which seed its random numbers, and so its rays are the same as the view's."""

    def __init__(self, view):
        reader = particleao.vtkParticlePDBReader()
        reader.SetFileName(os.path.join(DATA, "1tii.pdb"))
        self.mapper = particleao.vtkParticleAOMapper()
        self.mapper.SetInputConnection(reader.GetOutputPort())
        self.mapper.SetAOOnly(True)
        serial = particleao.OffscreenView(self.mapper, (300, 300), background=(0, 0, 0))
        cam = serial.renderer.GetActiveCamera()
        cam.SetPosition(view.CameraPosition)
        cam.SetFocalPoint(view.CameraFocalPoint)
        cam.SetViewUp(view.CameraViewUp)
        cam.SetViewAngle(view.CameraViewAngle)
        cam.SetParallelProjection(view.CameraParallelProjection)
        cam.SetParallelScale(view.CameraParallelScale)
        serial.renderer.ResetCameraClippingRange()
        self.window = serial.window

    def render(self, mode):
        """A per pixel (rows from the bottom) after rendering `mode` as the view did."""
        if mode == "ao-ray":
            self.mapper.SetAOModeToRayCast()
            self.mapper.SetRaysPerFrame(16)
            self.mapper.SetTotalRays(64)
        else:
            self.mapper.SetAOModeToConeTraced()
        for _ in range(4 if mode == "ao-ray" else 1):
            self.window.Render()
        check(mode != "ao-ray" or self.mapper.IsConverged(), "the serial Ray Cast has its 64 rays")
        a = vtk.vtkFloatArray()
        size = [0, 0]
        if not self.mapper.GetAOImage(a, size):
            return None
        return vtk_to_numpy(a).reshape(size[1], size[0]).copy()


def serial_ao_check(serial, path, mode, what):
    """The one-rank view's AO-only screenshot against the serial mapper's A. Measured (Release,
    llvmpipe): the same covered pixels, grey/255 - A within 8-bit rounding (RMSE 0.0011, 99th
    percentile 0.0019) for both modes. Limits: RMSE 0.004, 99th percentile 1.5/255, 0.2 % of the
    pixels covered in one image only; a 5 % error in A (RMSE about 0.035) fails them by far, and
    so does Ray Cast with other rays (other frames: RMSE 0.034, two independent 64-ray estimates)."""
    a = serial.render(mode)
    grey = png(path)
    check(a is not None and a.shape == grey.shape[:2], "%s: the serial mapper's A image, %s" % (
        what, None if a is None else a.shape))
    if a is None or a.shape != grey.shape[:2]:
        return
    covered = np.isfinite(a)
    # Shown in the screenshot: not black, or an A below 1/510 (black in 8 bits).
    shown = (grey.sum(axis=2) > 0) | (covered & (a < 1 / 510.0))
    mismatch = float(np.mean(covered != shown))
    err = grey[covered][:, 0] / 255.0 - a[covered]
    rmse = float(np.sqrt(np.mean(err ** 2)))
    p99 = float(np.percentile(np.abs(err), 99))
    check(covered.sum() > 10000 and mismatch <= 0.002 and rmse <= 0.004 and p99 <= 1.5 / 255,
          "%s, 1 rank vs the serial vtkParticleAOMapper: %d covered pixels, coverage mismatch "
          "%.4f, grey/255 - A: RMSE %.5f, mean %+.5f, 99th percentile |d| %.5f" % (
              what, covered.sum(), mismatch, rmse, float(err.mean()), p99))


def case_render(folder):
    view = CreateView("RenderView")
    view.ViewSize = [300, 300]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    view.UseFXAA = 0
    reader = ParticleAOPDBReader(FileName=os.path.join(DATA, "1tii.pdb"))  # noqa: F821
    display = Show(reader, view)
    display.SetRepresentationType("Particle AO")
    display.AOOnly = 1
    view.ResetCamera()
    view.CameraPosition = [view.CameraFocalPoint[0] + 40, view.CameraFocalPoint[1] + 120, view.CameraFocalPoint[2] + 60]
    view.ResetCamera()
    shots = []
    display.AOMode = "Cone Traced"
    Render(view)
    shots.append(("ao-cone", "AO only, Cone Traced (6 cones)"))
    screenshot(view, os.path.join(folder, "parallel-%d-ao-cone.png" % RANKS))
    if RANKS == 1:
        serial = SerialAO(view)
        serial_ao_check(serial, os.path.join(folder, "parallel-1-ao-cone.png"), "ao-cone", shots[-1][1])
    # 16 rays per render, 4 renders: a rank also shades its particles that others hide (IceT
    # drops them later), deep pixels whose 64 rays at once would exceed llvmpipe's loop budget.
    display.AOMode = "Ray Cast"
    display.RaysPerFrame = 16
    display.TotalRays = 64
    for _ in range(4):
        Render(view)
    shots.append(("ao-ray", "AO only, Ray Cast (64 rays)"))
    screenshot(view, os.path.join(folder, "parallel-%d-ao-ray.png" % RANKS))
    if RANKS == 1:
        serial_ao_check(serial, os.path.join(folder, "parallel-1-ao-ray.png"), "ao-ray", shots[-1][1])
    display.Visibility = 0
    vox = ParticleVoxelizer(Input=reader)  # noqa: F821
    vox.Resolution = 64
    vox.Method = "Gather"
    volume = Show(vox, view)
    volume.SetRepresentationType("Volume")
    volume.ColorArrayName = ["POINTS", "density"]
    # One fixed transfer function and opacity unit distance (the automatic ones come from the data
    # information, which under --symmetric is each rank's piece).
    lut = GetColorTransferFunction("density")
    lut.RescaleTransferFunction(0.0, 1.0)
    GetOpacityTransferFunction("density").RescaleTransferFunction(0.0, 1.0)
    lut.AutomaticRescaleRangeMode = "Never"
    volume.ScalarOpacityUnitDistance = 2.0
    Render(view)
    shots.append(("volume", "the voxelizer's density as a Volume"))
    screenshot(view, os.path.join(folder, "parallel-%d-volume.png" % RANKS))
    Delete(view)
    del view
    if RANKS == 1 or RANK != 0:
        return
    for key, what in shots:
        got = png(os.path.join(folder, "parallel-%d-%s.png" % (RANKS, key)))
        want = png(os.path.join(folder, "parallel-1-%s.png" % key))
        diff = np.abs(got - want)
        lit = float((want > 8).mean())
        check(lit > 0.05, "%s: the serial image shows the data (%.0f %% of channels lit)" % (what, 100 * lit))
        bad = float((diff > 24).mean())
        check(diff.mean() < 1.0 and bad < 0.002,
              "%s on %d ranks vs 1: mean |diff| %.3f / 255, %.3f %% of channels off by > 24" % (
                  what, RANKS, diff.mean(), 100 * bad))


def case_pyramid():
    # 216 carbon atoms (Bondi radius 1.7 A) on a 4 A lattice (disjoint), then 216 within 5 A of
    # a point 180 A away (overlapping; beyond the occluders' reach of the lattice).
    rng = np.random.default_rng(7)
    lattice = np.stack(np.meshgrid(*[np.arange(6) * 4.0] * 3, indexing="ij"), -1).reshape(-1, 3)
    d = rng.normal(size=(216, 3))
    cluster = np.array([200.0, 10.0, 10.0]) + d / np.linalg.norm(d, axis=1)[:, None] * 5.0 * rng.random((216, 1)) ** (1 / 3)
    path = os.path.join(TMP, "pyramid-mixed-%d.xyz" % RANK)  # one per rank: no rank waits for another's
    with open(path, "w") as f:
        f.write("%d\nlattice then cluster\n" % 432)
        for x, y, z in np.vstack([lattice, cluster]):
            f.write("C %.4f %.4f %.4f\n" % (x, y, z))
    # The serial mapper on the whole file.
    serial_reader = particleao.vtkParticleXYZReader()
    serial_reader.SetFileName(path)
    serial_mapper = particleao.vtkParticleAOMapper()
    serial_mapper.SetInputConnection(serial_reader.GetOutputPort())
    serial_mapper.SetAOModeToConeTraced()
    serial_view = particleao.OffscreenView(serial_mapper, (64, 64), background=(0, 0, 0))
    serial_view.window.Render()
    want_kind, want_fraction = serial_mapper.GetConePyramidUsed(), serial_mapper.GetSceneUnionFraction()
    view = CreateView("RenderView")
    view.ViewSize = [64, 64]
    reader = ParticleAOXYZReader(FileName=path)  # noqa: F821
    display = Show(reader, view)
    display.SetRepresentationType("Particle AO")
    display.AOMode = "Cone Traced"
    view.ResetCamera()
    Render(view)
    rep = display.GetClientSideObject().GetActiveRepresentation()
    mapper = rep.GetActor().GetMapper()
    kind, fraction = mapper.GetConePyramidUsed(), mapper.GetSceneUnionFraction()
    check(want_kind == 0 and 0.4 < want_fraction < 0.9,
          "the serial mapper reads the mean density for the whole file (union fraction %.3f)" % want_fraction)
    check(kind == want_kind and abs(fraction - want_fraction) <= 1e-3,
          "rank %d of %d reads the serial kind %d (it reads %d), by the union fraction %.3f (serial %.3f)" % (
              RANK, RANKS, want_kind, kind, fraction, want_fraction))
    Delete(view)
    del view


def case_xdisplay_test():
    import ctypes
    try:
        armed = ctypes.c_int.in_dll(ctypes.CDLL(None), "particleao_fail_xdisplay_test_rank").value
    except ValueError:
        armed = None
    check(armed is not None and 0 <= armed < RANKS,
          "FailXDisplayTest is preloaded and fails the X display test of a rank of %d (rank %s)" % (RANKS, armed))
    check("OMPI_COMM_WORLD_RANK" in os.environ,
          "Open MPI names the rank (OMPI_COMM_WORLD_RANK), which FailXDisplayTest reads")
    case_pyramid()


case = sys.argv[1]
if case == "render":
    case_render(sys.argv[2])
else:
    {"voxels": case_voxels, "vdb": case_vdb, "pvti": case_pvti, "errors": case_errors,
     "pyramid": case_pyramid, "xdisplay_test": case_xdisplay_test}[case]()
mpi_finish(CONTROLLER)
