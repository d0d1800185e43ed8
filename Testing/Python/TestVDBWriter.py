"""vtkParticleVDBWriter, checked by reading its files back with pyopenvdb (Debian's python3-openvdb):
- the voxelizer's pyramid of real data (Data/rho.pdb): one fog-volume FloatGrid per level, named
  "density", "density_L1", ...; per level, the value at every image point's world position (through
  the file's transform) equals the image's value, the active voxel count equals the number of
  voxels above the background, nothing outside the image is active, and the metadata is there;
- the background tolerance, half-float storage (relative error <= 2^-11, smaller file), dense mode
  (every voxel active), constant regions stored as tiles, a single image, a non-float array, and a
  general geometry (extent not at 0, anisotropic spacing, rotated direction matrix);
- failures: no file name, missing folder, /proc, a folder as the file name, wrong input types,
  empty image, missing or multi-component array, a write that fails part-way (file size limit,
  EFBIG) and a really full disk (a small tmpfs, ENOSPC; skipped where mounting is not permitted):
  each gives an error naming the cause, Write() returns 0, the error code is set, no temporary
  file is left and an existing file is unchanged; the writer works again afterwards.
Returns 125 (skipped) when particleao was built without OpenVDB or pyopenvdb is missing."""
import glob
import os
import resource
import shutil
import signal
import subprocess
import sys
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import particleao
from particleao_testing import FAILURES, check, observe  # noqa: E402  (Testing/Python)

try:
    import pyopenvdb
except ImportError:
    pyopenvdb = None

DATA = os.environ.get("PARTICLEAO_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))
failures = FAILURES  # check() (particleao_testing) records there


def write(data, path, **settings):
    """Writes data (a vtkDataObject or an algorithm output port) to path; returns (ok, writer, log)."""
    writer = particleao.vtkParticleVDBWriter()
    log = observe(writer)
    if isinstance(data, vtk.vtkAlgorithmOutput):
        writer.SetInputConnection(data)
    elif data is not None:
        writer.SetInputData(data)
    if path is not None:
        writer.SetFileName(path)
    for key, value in settings.items():
        getattr(writer, "Set" + key)(value)
    ok = writer.Write()
    return ok, writer, log


def image_values(image, name="density"):
    """The image's point values as a float64 array indexed [i, j, k]."""
    nx, ny, nz = image.GetDimensions()
    array = image.GetPointData().GetArray(name) or image.GetPointData().GetScalars()
    return vtk_to_numpy(array).astype(np.float64).reshape(nz, ny, nx).transpose(2, 1, 0)


def compare_grid(label, image, grid, tolerance=0.0, half=False, dense=False, sample=4000, name="density"):
    """Values at world points, all values, active count, outside the box, transform."""
    a = image_values(image, name)
    expected = a if dense else np.where(np.abs(a) > tolerance, a, 0.0)
    ext = image.GetExtent()
    dims = a.shape
    # 1. Every value, through the file's index space.
    out = np.zeros(dims, dtype=np.float32)
    grid.copyToArray(out, ijk=(ext[0], ext[2], ext[4]))
    if half:
        # Half: relative error <= 2^-11 for normal halfs, absolute <= 2^-25 below 2^-14 (subnormal).
        err = np.abs(out - expected)
        big = np.abs(expected) >= 2.0 ** -14
        rel = float((err[big] / np.abs(expected[big])).max()) if big.any() else 0.0
        tiny = float(err[~big].max()) if (~big).any() else 0.0
        check(rel <= 2.0 ** -11 and tiny <= 2.0 ** -25,
              "%s: all %d values within half precision (max rel %.2e, max abs below 2^-14 %.1e)"
              % (label, a.size, rel, tiny))
    else:
        diff = float(np.abs(out - expected).max())
        check(diff <= 1e-6 * max(1.0, float(np.abs(a).max())),
              "%s: all %d values equal (max diff %.2e)" % (label, a.size, diff))
    # 2. Values and indices at world points: image point (i,j,k) -> world -> file index -> value.
    rng = np.random.default_rng(7)
    n = image.GetNumberOfPoints()
    ids = np.arange(n) if n <= sample else rng.choice(n, sample, replace=False)
    nonzero = np.flatnonzero(expected.transpose(2, 1, 0).ravel())
    ids = np.unique(np.concatenate([ids, nonzero[:sample]])) if len(nonzero) else ids
    acc = grid.getConstAccessor()
    xform = grid.transform
    bad_index = bad_value = 0
    max_world = 0.0
    h = max(abs(s) for s in image.GetSpacing())
    for pid in ids:
        i = pid % dims[0]
        j = (pid // dims[0]) % dims[1]
        k = pid // (dims[0] * dims[1])
        p = image.GetPoint(int(pid))
        ijk = tuple(int(c) for c in xform.worldToIndexCellCentered(p))
        want = (int(i + ext[0]), int(j + ext[2]), int(k + ext[4]))
        bad_index += ijk != want
        w = xform.indexToWorld(want)
        max_world = max(max_world, max(abs(w[c] - p[c]) for c in range(3)))
        v = acc.getValue(want)
        e = expected[i, j, k]
        bad_value += abs(v - e) > ((2.0 ** -11) * abs(e) + 2.0 ** -25 if half else 1e-6 * max(1.0, abs(e)))
    check(bad_index == 0 and bad_value == 0 and max_world <= 1e-9 * max(1.0, h * max(dims)),
          "%s: %d world points: index mismatches %d, value mismatches %d, indexToWorld error %.1e"
          % (label, len(ids), bad_index, bad_value, max_world))
    # 3. Active voxels = voxels above the background (all in dense mode).
    want_active = a.size if dense else int(np.count_nonzero(np.abs(a) > tolerance))
    check(grid.activeVoxelCount() == want_active,
          "%s: active voxels %d == %d" % (label, grid.activeVoxelCount(), want_active))
    # 4. Nothing outside the image's index box.
    lo, hi = grid.evalActiveVoxelBoundingBox()
    inside = want_active == 0 or (all(lo[c] >= ext[2 * c] for c in range(3))
                                   and all(hi[c] <= ext[2 * c + 1] for c in range(3)))
    outside = [(ext[0] - 1, ext[2], ext[4]), (ext[1] + 1, ext[3], ext[5]), (ext[0], ext[3] + 1, ext[4])]
    check(inside and all(acc.getValue(c) == 0 and not acc.isValueOn(c) for c in outside),
          "%s: active bbox %s..%s inside the extent, background outside" % (label, lo, hi))
    # 5. Transform: the image's spacing and origin.
    check(np.allclose(xform.voxelSize(), [abs(s) for s in image.GetSpacing()], rtol=1e-12),
          "%s: voxel size %s" % (label, xform.voxelSize()))


def read_all(path):
    grids, meta = pyopenvdb.readAll(path)
    return grids, meta


def voxelize(resolution):
    reader = vtk.vtkPDBReader()
    reader.SetFileName(os.path.join(DATA, "rho.pdb"))
    vox = particleao.vtkParticleVoxelizer()
    vox.SetInputConnection(reader.GetOutputPort())
    vox.SetResolution(resolution)
    vox.SetBackendToCPU()  # the reference; this test is about the file, not the GPU
    vox.Update()
    return vox


def test_pyramid(tmp):
    vox = voxelize(40)
    pyramid = vox.GetOutputDataObject(1)
    nblocks = pyramid.GetNumberOfBlocks()
    path = os.path.join(tmp, "rho.vdb")
    ok, writer, log = write(vox.GetOutputPort(1), path)
    check(ok == 1 and not log["errors"] and os.path.isfile(path), "pyramid written (%d levels)" % nblocks)
    grids, meta = read_all(path)
    names = [g.name for g in grids]
    want = ["density"] + ["density_L%d" % i for i in range(1, nblocks)]
    check(len(grids) == nblocks and names == want, "grid count %d and names %s" % (len(grids), names))
    check(meta.get("creator") == "ParticleAO vtkParticleVDBWriter", "file metadata %s" % meta)
    check(writer.GetNumberOfGrids() == nblocks and writer.GetFileSize() == os.path.getsize(path)
          and writer.GetNumberOfActiveVoxels() == sum(g.activeVoxelCount() for g in grids),
          "writer statistics: %d grids, %d active voxels, %d bytes"
          % (writer.GetNumberOfGrids(), writer.GetNumberOfActiveVoxels(), writer.GetFileSize()))
    res = max(pyramid.GetBlock(0).GetDimensions())
    for level, grid in enumerate(grids):
        image = pyramid.GetBlock(level)
        m = grid.metadata
        check(grid.gridClass == pyopenvdb.GridClass.FOG_VOLUME and grid.background == 0.0
              and m.get("level") == level and m.get("resolution") == res
              and m.get("coverage_method") == "Exact" and m.get("source") == "vtkParticleVoxelizer"
              and abs(m.get("voxel_size") - image.GetSpacing()[0]) < 1e-12
              and m.get("is_saved_as_half_float") is False,
              "%s: fog volume, metadata level %s resolution %s coverage %s source %s"
              % (grid.name, m.get("level"), m.get("resolution"), m.get("coverage_method"), m.get("source")))
        check(grid.transform.typeName == "UniformScaleTranslateMap",
              "%s: uniform scale + translate transform" % grid.name)
        compare_grid(grid.name, image, grid)
    return vox, path


def test_settings(vox, tmp, full_path):
    pyramid = vox.GetOutputDataObject(1)
    image0 = pyramid.GetBlock(0)
    # Background tolerance.
    path = os.path.join(tmp, "tolerance.vdb")
    ok, _, log = write(vox.GetOutputPort(1), path, BackgroundTolerance=0.05)
    grids, _ = read_all(path)
    check(ok == 1 and not log["errors"], "tolerance 0.05 written")
    for level in (0, 1, 2):
        compare_grid("tolerance %s" % grids[level].name, pyramid.GetBlock(level), grids[level], tolerance=0.05)
    # Half floats.
    path = os.path.join(tmp, "half.vdb")
    ok, _, log = write(vox.GetOutputPort(1), path, HalfFloat=True)
    grids, _ = read_all(path)
    check(ok == 1 and all(g.metadata.get("is_saved_as_half_float") for g in grids),
          "half: is_saved_as_half_float on every grid")
    for level in (0, 1):
        compare_grid("half %s" % grids[level].name, pyramid.GetBlock(level), grids[level], half=True)
    check(os.path.getsize(path) < os.path.getsize(full_path),
          "half file smaller: %d < %d bytes" % (os.path.getsize(path), os.path.getsize(full_path)))
    # Dense: every voxel active, as vtkOpenVDBWriter writes.
    path = os.path.join(tmp, "dense.vdb")
    ok, _, log = write(vox.GetOutputPort(1), path, Dense=True)
    grids, _ = read_all(path)
    check(ok == 1 and len(grids) == pyramid.GetNumberOfBlocks(), "dense written")
    compare_grid("dense density", image0, grids[0], dense=True)
    check(os.path.getsize(path) > os.path.getsize(full_path),
          "sparse file smaller than dense: %d < %d bytes" % (os.path.getsize(full_path), os.path.getsize(path)))
    # Port 0: one image, one grid.
    path = os.path.join(tmp, "level0.vdb")
    ok, _, log = write(vox.GetOutputPort(0), path)
    grids, _ = read_all(path)
    check(ok == 1 and [g.name for g in grids] == ["density"] and grids[0].metadata.get("level") == 0,
          "port 0: one grid named density")
    compare_grid("port 0", vox.GetOutput(), grids[0])


def make_image(dims, origin=(0, 0, 0), spacing=(1, 1, 1), extent_min=(0, 0, 0), values=None,
               name="density", dtype=np.float32):
    image = vtk.vtkImageData()
    image.SetExtent(extent_min[0], extent_min[0] + dims[0] - 1, extent_min[1], extent_min[1] + dims[1] - 1,
                    extent_min[2], extent_min[2] + dims[2] - 1)
    image.SetOrigin(*origin)
    image.SetSpacing(*spacing)
    if values is not None:
        flat = np.ascontiguousarray(values.transpose(2, 1, 0).ravel().astype(dtype))
        array = numpy_to_vtk(flat, deep=1)
        array.SetName(name)
        image.GetPointData().SetScalars(array)
    return image


def test_tiles_and_geometry(tmp):
    # Constant regions become tiles: a 16^3 block of 1.0 on 8^3 leaf boundaries, and a few voxels.
    values = np.zeros((40, 40, 40))
    values[8:24, 8:24, 8:24] = 1.0
    scattered = [(1, 2, 3), (30, 35, 39), (39, 0, 20)]
    for c in scattered:
        values[c] = 0.25
    image = make_image((40, 40, 40), origin=(0.5, 0.5, 0.5), values=values)
    path = os.path.join(tmp, "tiles.vdb")
    ok, _, _ = write(image, path)
    grid = read_all(path)[0][0]
    tiles = [t for t in grid.iterOnValues() if t["count"] > 1]
    check(ok == 1 and len(tiles) == 8 and all(t["value"] == 1.0 and t["count"] == 512 for t in tiles)
          and grid.leafCount() == len(scattered),
          "constant block stored as %d tiles of 8^3, %d leaves for %d scattered voxels"
          % (len(tiles), grid.leafCount(), len(scattered)))
    compare_grid("tiles", image, grid)

    # General geometry: extent not at 0, anisotropic spacing, rotated axes, a short array.
    rng = np.random.default_rng(5)
    dims = (9, 7, 11)
    values = np.where(rng.random(dims) < 0.4, 0, rng.integers(-50, 1000, dims))
    image = make_image(dims, origin=(-1.0, 2.0, 3.0), spacing=(0.5, 0.7, 1.1), extent_min=(2, 3, -4),
                       values=values, name="pressure", dtype=np.int16)
    c, s = np.cos(0.5), np.sin(0.5)
    image.SetDirectionMatrix(c, -s, 0, s, c, 0, 0, 0, 1)
    path = os.path.join(tmp, "geometry.vdb")
    ok, _, log = write(image, path, ArrayName="pressure", BackgroundTolerance=10)
    grids, _ = read_all(path)
    check(ok == 1 and not log["errors"] and [g.name for g in grids] == ["pressure"],
          "int16 array 'pressure' written as grid 'pressure'")
    check(grids[0].transform.typeName != "UniformScaleTranslateMap",
          "rotated anisotropic image: affine transform (%s)" % grids[0].transform.typeName)
    compare_grid("geometry", image, grids[0], tolerance=10, name="pressure")
    # Each point's world position through VTK's own index-to-physical transform.
    xform = grids[0].transform
    worst = 0.0
    for ijk in [(2, 3, -4), (10, 9, 6), (5, 4, 0)]:
        p = [0.0, 0.0, 0.0]
        image.TransformIndexToPhysicalPoint(ijk, p)
        worst = max(worst, max(abs(a - b) for a, b in zip(xform.indexToWorld(ijk), p)))
    check(worst < 1e-12, "indexToWorld == vtkImageData.TransformIndexToPhysicalPoint (%.1e)" % worst)


def no_temporaries(folder):
    return not glob.glob(os.path.join(folder, "*.tmp-*"))


def expect_failure(label, data, path, words, code, folder=None, existing=None, **settings):
    before = open(existing, "rb").read() if existing else None
    ok, writer, log = write(data, path, **settings)
    message = " ".join(log["errors"])
    got = vtk.vtkErrorCode.GetStringFromErrorCode(writer.GetErrorCode())
    clean = folder is None or no_temporaries(folder)
    if existing:
        unchanged = open(existing, "rb").read() == before
    else:
        unchanged = path is None or not os.path.isfile(path)
    check(ok == 0 and all(w.lower() in message.lower() for w in words) and got == code and clean
          and unchanged and writer.GetFileSize() == 0,
          "%s: Write() = %d, %s, no temporary left: %s, target %s; message: %s"
          % (label, ok, got, clean, "unchanged" if existing else "absent", message.strip()[-160:]))


class FileSizeLimit:
    """RLIMIT_FSIZE: writes past the limit fail with EFBIG, as writes on a full disk fail (ENOSPC)."""

    def __init__(self, limit):
        self.limit = limit

    def __enter__(self):
        self.old = resource.getrlimit(resource.RLIMIT_FSIZE)
        self.handler = signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (self.limit, self.old[1]))

    def __exit__(self, *exc):
        resource.setrlimit(resource.RLIMIT_FSIZE, self.old)
        signal.signal(signal.SIGXFSZ, self.handler)


def test_failures(vox, tmp, good):
    port1 = vox.GetOutputPort(1)
    expect_failure("no file name", port1, None, ["SetFileName"], "NoFileNameError")
    missing = os.path.join(tmp, "missing", "x.vdb")
    expect_failure("missing folder", port1, missing, ["does not exist", "missing"], "CannotOpenFileError")
    expect_failure("/proc", port1, "/proc/particleao_test.vdb", ["could not create", "folder you can write"],
                   "CannotOpenFileError")
    folder = os.path.join(tmp, "a_folder.vdb")
    os.makedirs(folder)
    expect_failure("folder as file name", port1, folder, ["is a folder"], "CannotOpenFileError", folder=tmp)

    # Wrong inputs: the existing file is left as it was.
    target = os.path.join(tmp, "keep.vdb")
    shutil.copy(good, target)
    sphere = vtk.vtkSphereSource()
    sphere.Update()
    expect_failure("polydata input", sphere.GetOutput(), target, ["vtkPolyData", "vtkImageData", "port"],
                   "FileFormatError", folder=tmp, existing=target)
    mixed = vtk.vtkMultiBlockDataSet()
    mixed.SetBlock(0, vox.GetOutput())
    mixed.SetBlock(1, sphere.GetOutput())
    expect_failure("multiblock with a polydata block", mixed, target, ["block 1", "vtkPolyData"],
                   "FileFormatError", folder=tmp, existing=target)
    expect_failure("multiblock without blocks", vtk.vtkMultiBlockDataSet(), target, ["no blocks"],
                   "FileFormatError", folder=tmp, existing=target)
    expect_failure("empty image", vtk.vtkImageData(), target, ["empty"], "FileFormatError",
                   folder=tmp, existing=target)
    bare = make_image((4, 4, 4))
    expect_failure("image without arrays", bare, target, ["no point-data array", "SetArrayName"],
                   "FileFormatError", folder=tmp, existing=target)
    vectors = make_image((4, 4, 4))
    vec = numpy_to_vtk(np.zeros((64, 3), dtype=np.float32), deep=1)
    vec.SetName("velocity")
    vectors.GetPointData().SetScalars(vec)
    expect_failure("3-component array", vectors, target, ["3 components"], "FileFormatError",
                   folder=tmp, existing=target)

    # A write that fails part-way: the file size limit stops it like a full disk would.
    size = os.path.getsize(good)
    with FileSizeLimit(size // 3):
        expect_failure("write fails part-way (RLIMIT_FSIZE = %d bytes, EFBIG)" % (size // 3), port1, target,
                       ["failed part-way", "free space", "left unchanged"], "OutOfDiskSpaceError",
                       folder=tmp, existing=target)

    # A really full disk: a small tmpfs, where the system lets us mount one.
    small = os.path.join(tmp, "small_disk")
    os.makedirs(small)
    mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=%d" % (size // 2), "tmpfs", small],
                             capture_output=True).returncode == 0
    if mounted:
        try:
            kept = os.path.join(small, "density.vdb")
            ok, _, _ = write(make_image((4, 4, 4), values=np.ones((4, 4, 4))), kept)
            check(ok == 1, "tmpfs of %d bytes: a small file fits" % (size // 2))
            expect_failure("disk full (tmpfs of %d bytes, ENOSPC)" % (size // 2), port1, kept,
                           ["failed part-way", "No space left on device"], "OutOfDiskSpaceError",
                           folder=small, existing=kept)
        finally:
            subprocess.run(["umount", small])
    else:
        print("skip  disk full on a real file system: cannot mount a tmpfs here (not root?)")

    # The writer recovers: same object, valid settings.
    writer = particleao.vtkParticleVDBWriter()
    log = observe(writer)
    writer.SetInputData(vtk.vtkImageData())
    writer.SetFileName(target)
    writer.Write()
    writer.SetInputConnection(port1)
    ok = writer.Write()
    check(ok == 1 and len(log["errors"]) == 1 and len(read_all(target)[0]) == vox.GetOutputDataObject(1).GetNumberOfBlocks()
          and no_temporaries(tmp), "the writer works again after a failure")


def main():
    if not hasattr(particleao, "vtkParticleVDBWriter"):
        print("skipped: particleao was built without OpenVDB (no vtkParticleVDBWriter)")
        return 125
    if pyopenvdb is None:
        print("skipped: pyopenvdb is not importable (Debian package python3-openvdb)")
        return 125
    tmp = tempfile.mkdtemp(prefix="particleao_vdb_")
    try:
        vox, path = test_pyramid(tmp)
        test_settings(vox, tmp, path)
        test_tiles_and_geometry(tmp)
        test_failures(vox, tmp, path)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("failures: %d" % len(failures))
    for f in failures:
        print("  " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
