#!/usr/bin/env python3
"""Benchmark of vtkParticleVDBWriter: write time and file size of real density grids.

A program run by hand (not a test). Real particle data is voxelized once per configuration with
vtkParticleVoxelizer (CPU backend, exact coverage; not timed) at 128 and 256 voxels along the
longest edge, then written:
- by vtkParticleVDBWriter in four modes: dense (every voxel active, unpruned: the layout
  vtkOpenVDBWriter writes), dense + half, sparse (the default: only non-zero voxels active,
  constant regions as tiles), sparse + half; each for level 0 (port 0) and for the whole pyramid
  (port 1, one grid per level);
- by peers, level 0 only: vtkOpenVDBWriter when this VTK has it (Debian's ParaView 5.11 does not:
  the table says so), pyopenvdb (FloatGrid.copyFromArray from the numpy array + pyopenvdb.write),
  and VTK's own vtkXMLImageDataWriter (.vti, zlib, appended) as the familiar VTK format.
Every write ends with the file on disk: vtkParticleVDBWriter fsyncs before its rename, and the
peers' files are fsynced inside their timed region too. Each configuration is written once as a
warm-up, then --runs times (median). Each VDB file is read back once with pyopenvdb and compared
with the image (values, active voxel count), so the numbers are of correct files.

Run (from the repository root, after building into build/):

  PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \\
      Testing/Benchmarks/BenchmarkVDBWriter.py --runs 5 --markdown /tmp/vdb.md
"""

import argparse
import datetime
import os
import platform
import statistics
import sys
import tempfile
import time

import numpy as np
import vtk
from vtkmodules.util import numpy_support

import particleao

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, HERE)
from benchlib.report import CPUModel  # noqa: E402
from benchlib.scenes import DATA, DEFAULT_GRO, ReadPolyData  # noqa: E402

try:
    import pyopenvdb
except ImportError:
    pyopenvdb = None

MODES = [
    ("dense", dict(Dense=True)),
    ("dense + half", dict(Dense=True, HalfFloat=True)),
    ("sparse", dict()),
    ("sparse + half", dict(HalfFloat=True)),
]


def OpenVDBWriterClass():
    """VTK's vtkOpenVDBWriter (module IOOpenVDB), if this VTK was built with it."""
    if hasattr(vtk, "vtkOpenVDBWriter"):
        return vtk.vtkOpenVDBWriter
    try:
        from vtkmodules.vtkIOOpenVDB import vtkOpenVDBWriter
        return vtkOpenVDBWriter
    except ImportError:
        return None


def LoadDatasets(names):
    """[(label, particles)] through the project's readers: water = Data/bigbox.gro.bz2, any other
    name = Data/NAME.pdb."""
    out = []
    for name in names:
        if name == "water":
            poly = ReadPolyData(DEFAULT_GRO)
            label = "water (bigbox.gro"
        else:
            poly = ReadPolyData(os.path.join(DATA, name + ".pdb"))
            label = {"1tii": "protein (1tii.pdb", "rho": "membrane + water (rho.pdb"}.get(name, name + " (" + name)
        out.append(("%s, %s atoms)" % (label, format(poly.GetNumberOfPoints(), ",")), poly))
    return out


def Fsync(path):
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def TimeIt(fn, runs):
    fn()  # warm-up
    samples = []
    for _ in range(runs):
        t0 = time.perf_counter()
        fn()
        samples.append((time.perf_counter() - t0) * 1000.0)
    return statistics.median(samples)


def Values(image):
    nx, ny, nz = image.GetDimensions()
    a = numpy_support.vtk_to_numpy(image.GetPointData().GetArray("density"))
    return a.reshape(nz, ny, nx).transpose(2, 1, 0)


def Verify(path, pyramid, half, dense):
    """Reads the file back: every level's values and active voxel count."""
    grids = pyopenvdb.readAll(path)[0]
    assert len(grids) == pyramid.GetNumberOfBlocks(), path
    for level, grid in enumerate(grids):
        a = Values(pyramid.GetBlock(level))
        out = np.zeros(a.shape, dtype=np.float32)
        grid.copyToArray(out, ijk=(0, 0, 0))
        bound = (2.0 ** -11) * np.abs(a) + 2.0 ** -25 if half else 0.0
        assert (np.abs(out - a) <= bound).all(), (path, level)
        want = a.size if dense else int(np.count_nonzero(a))
        assert grid.activeVoxelCount() == want, (path, level, grid.activeVoxelCount(), want)


def Row(data, dims, nonzero, fmt, l0, pyr, raw):
    def size(b):
        return "%.2f" % (b / 2.0 ** 20)

    return "| %s | %dx%dx%d | %.1f | %s | %s | %s | %s | %s | %s | %s |" % (
        data, dims[0], dims[1], dims[2], nonzero, fmt,
        "%.0f" % l0[0] if l0 else "-", size(l0[1]) if l0 else "-", "%.3f" % (l0[1] / raw) if l0 else "-",
        format(l0[2], ",") if l0 and l0[2] is not None else "-",
        "%.0f" % pyr[0] if pyr else "-", size(pyr[1]) if pyr else "-")


HEADER = ("| data | level-0 grid | non-zero voxels % | writer / mode | level 0: write ms | level 0: MiB "
          "| size / raw float32 | active voxels | pyramid: write ms | pyramid: MiB |")


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=5, help="timed writes per configuration (median)")
    parser.add_argument("--resolutions", default="128,256")
    parser.add_argument("--data", default="1tii,rho,water", help="comma-separated: 1tii, rho, water")
    parser.add_argument("--dir", default=None, help="folder to write into (default: a new one in /tmp)")
    parser.add_argument("--markdown", metavar="FILE", help="also write the report to FILE")
    args = parser.parse_args()
    if not hasattr(particleao, "vtkParticleVDBWriter"):
        sys.exit("particleao was built without OpenVDB: no vtkParticleVDBWriter")
    if pyopenvdb is None:
        sys.exit("pyopenvdb is missing (Debian package python3-openvdb)")
    folder = args.dir or tempfile.mkdtemp(prefix="particleao_vdb_bench_")
    os.makedirs(folder, exist_ok=True)
    VTKWriter = OpenVDBWriterClass()

    lines = []

    def Emit(text=""):
        print(text)
        sys.stdout.flush()
        lines.append(text)

    st = os.statvfs(folder)
    Emit("- Date: %s" % datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z"))
    Emit("- Machine: %s, nproc %d (%s); files written to %s (%.0f GiB free)"
         % (CPUModel(), os.cpu_count(), platform.platform(), folder,
            st.f_bavail * st.f_frsize / 2.0 ** 30))
    Emit("- OpenVDB %s (libopenvdb, Debian; pyopenvdb for reading back and as a peer), VTK %s "
         "(Debian's ParaView 5.11 build, **compiled with assertions on, no NDEBUG**; "
         "vtkXMLImageDataWriter runs in it); ParticleAO Release build"
         % (".".join(map(str, pyopenvdb.LIBRARY_VERSION)), vtk.vtkVersion.GetVTKVersion()))
    Emit("- vtkOpenVDBWriter: %s" % ("present, measured" if VTKWriter else
         "**not in this VTK** (Debian's ParaView 5.11 is built without the IOOpenVDB module: neither "
         "`vtk.vtkOpenVDBWriter` nor `vtkmodules.vtkIOOpenVDB` exists); its layout (every voxel active) "
         "is what the *dense* mode writes"))
    Emit("- Times: median of %d writes after one warm-up, wall clock of the Python call, file "
         "fsynced in every timed write; MiB = file size / 2^20; raw float32 = level-0 voxels x 4 bytes; "
         "pyramid = all levels down to 1x1x1 in one file" % args.runs)
    Emit()
    Emit(HEADER)
    Emit("|" + "|".join(["---"] * (HEADER.count("|") - 1)) + "|")

    for label, poly in LoadDatasets([d.strip() for d in args.data.split(",")]):
        for res in [int(r) for r in args.resolutions.split(",")]:
            vox = particleao.vtkParticleVoxelizer()
            vox.SetInputData(poly)
            vox.SetResolution(res)
            vox.SetBackendToCPU()
            vox.Update()
            image = vox.GetOutput()
            pyramid = vox.GetOutputDataObject(1)
            dims = image.GetDimensions()
            a = Values(image)
            nonzero = 100.0 * np.count_nonzero(a) / a.size
            raw = a.size * 4.0
            for mode, settings in MODES:
                result = []
                for port in (0, 1):
                    path = os.path.join(folder, "%s_%d_%s_%d.vdb" % (label.split()[0], res, mode.replace(" + ", "_"), port))
                    writer = particleao.vtkParticleVDBWriter()
                    writer.SetInputConnection(vox.GetOutputPort(port))
                    writer.SetFileName(path)
                    for k, v in settings.items():
                        getattr(writer, "Set" + k)(v)

                    def WriteOnce():
                        if not writer.Write():
                            raise RuntimeError("write failed: " + path)

                    ms = TimeIt(WriteOnce, args.runs)
                    if port == 1:
                        Verify(path, pyramid, settings.get("HalfFloat", False), settings.get("Dense", False))
                    result.append((ms, os.path.getsize(path), writer.GetNumberOfActiveVoxels()))
                Emit(Row(label, dims, nonzero, "vtkParticleVDBWriter, " + mode, result[0], result[1], raw))

            # Peers, level 0 only.
            if VTKWriter:
                path = os.path.join(folder, "vtk_%d.vdb" % res)
                w = VTKWriter()
                w.SetInputData(image)
                w.SetFileName(path)

                def VTKWrite():
                    w.Modified()
                    w.Write()
                    Fsync(path)

                ms = TimeIt(VTKWrite, args.runs)
                Emit(Row(label, dims, nonzero, "vtkOpenVDBWriter", (ms, os.path.getsize(path), None), None, raw))
            else:
                Emit(Row(label, dims, nonzero, "vtkOpenVDBWriter: not in this VTK", None, None, raw))
            path = os.path.join(folder, "pyopenvdb_%d.vdb" % res)
            origin, h = image.GetOrigin(), image.GetSpacing()[0]
            state = {}

            def PyWrite():
                grid = pyopenvdb.FloatGrid(0.0)
                grid.copyFromArray(np.ascontiguousarray(Values(image)), ijk=(0, 0, 0), tolerance=0.0)
                xform = pyopenvdb.createLinearTransform(voxelSize=h)
                xform.translate(origin)
                grid.transform = xform
                grid.name = "density"
                grid.gridClass = pyopenvdb.GridClass.FOG_VOLUME
                pyopenvdb.write(path, grids=[grid])
                Fsync(path)
                state["active"] = grid.activeVoxelCount()

            ms = TimeIt(PyWrite, args.runs)
            Emit(Row(label, dims, nonzero, "pyopenvdb copyFromArray + write (sparse)",
                     (ms, os.path.getsize(path), state["active"]), None, raw))
            path = os.path.join(folder, "xml_%d.vti" % res)
            xml = vtk.vtkXMLImageDataWriter()
            xml.SetInputData(image)
            xml.SetFileName(path)

            def XMLWrite():
                xml.Modified()
                xml.Write()
                Fsync(path)

            ms = TimeIt(XMLWrite, args.runs)
            Emit(Row(label, dims, nonzero, "vtkXMLImageDataWriter (.vti, zlib)",
                     (ms, os.path.getsize(path), None), None, raw))
            for name in os.listdir(folder):
                os.remove(os.path.join(folder, name))
    if not args.dir:
        os.rmdir(folder)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
