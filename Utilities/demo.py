"""ParticleAO demo on bundled real data (Data/rho.pdb, a membrane protein system): its hashed
uniform grid and its voxel density pyramid, built on the GPU (headless GL) and with the CPU
reference, with grid statistics and per-stage timings; the .vdb export; and the particles
rendered side by side without AO, cone-traced, ray-cast and with VTK's SSAO, with a table and a
plot of frame time against AO error (Testing/Benchmarks/BenchmarkAO.py), all into out/."""
import argparse
import os
import statistics
import subprocess
import sys

import vtk
import particleao


def read_pdb(path):
    reader = particleao.vtkParticlePDBReader()  # every atom, Bondi radii (vtkPDBReader drops H)
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def hash_grid_demo(atoms, runs):
    ctx = particleao.vtkParticleGLContext.GetGlobal()
    if ctx.Initialize():
        print("GL context: %s, %s, %s" % (ctx.GetAPIName(), ctx.GetRendererString(),
                                           ctx.GetVersionString()))
    else:
        print("No GL 4.3 context (%s): the GPU rows fall back to the CPU"
              % ctx.GetFailureReason().strip())
    print("\n%-4s %9s %9s %9s %9s %9s   (median of %d builds, ms)"
          % ("", "upload", "hash", "scan", "sort", "total", runs))
    for backend in ("GPU", "CPU"):
        grid = particleao.vtkParticleHashGrid()
        grid.SetDataSet(atoms)
        getattr(grid, "SetBackendTo" + backend)()
        grid.Build()  # warm-up: compiles the shaders once
        samples = []
        for _ in range(runs):
            grid.Modified()
            grid.Build()
            samples.append((grid.GetUploadTime(), grid.GetHashTime(), grid.GetScanTime(),
                            grid.GetSortTime(), grid.GetBuildTime()))
        med = [statistics.median(s[i] for s in samples) for i in range(5)]
        print("%-4s %9.2f %9.2f %9.2f %9.2f %9.2f" % ((grid.GetBackendUsed(),) + tuple(med)))
    dims = [0, 0, 0]
    grid.GetDimensions(dims)
    starts = grid.GetCellStarts()
    counts = [starts.GetValue(c + 1) - starts.GetValue(c) for c in range(grid.GetNumberOfCells())]
    occupied = [c for c in counts if c]
    print("\ngrid: %d x %d x %d = %d cells of %.2f A; %d occupied (%.0f %%), "
          "particles per occupied cell: mean %.2f, max %d"
          % (dims[0], dims[1], dims[2], grid.GetNumberOfCells(), grid.GetCellSize(),
             len(occupied), 100.0 * len(occupied) / len(counts),
             statistics.mean(occupied), max(occupied)))


STAGES = ("hash", "scan", "sort", "voxelize", "pyramid", "readback", "total")


def voxelizer_demo(atoms, resolution):
    print("\nvoxel density at resolution %d (exact coverage), per-stage ms:" % resolution)
    print("%-22s" % "" + "".join("%10s" % s for s in STAGES) + "   mean density")
    runs = [("GPU", "Gather"), ("GPU", "Scatter"), ("GPU", "ScatterSorted"), ("GPU", "Auto"),
            ("CPU", "Gather")]
    for backend, method in runs:
        vox = particleao.vtkParticleVoxelizer()
        vox.SetInputData(atoms)
        vox.SetResolution(resolution)
        getattr(vox, "SetBackendTo" + backend)()
        getattr(vox, "SetMethodTo" + method)()
        vox.Update()
        if backend == "GPU":  # the first run compiled the shaders: time the second
            vox.Modified()
            vox.Update()
        image = vox.GetOutput()
        fd = image.GetFieldData()
        used = fd.GetAbstractArray("method_used").GetValue(0)
        label = "%s %s" % (fd.GetAbstractArray("backend_used").GetValue(0),
                           used if method != "Auto" else "Auto->" + used)
        times = "".join("%10.1f" % fd.GetArray("time_%s_ms" % s).GetValue(0) for s in STAGES)
        rng = image.GetPointData().GetScalars()
        mean = sum(rng.GetValue(i) for i in range(rng.GetNumberOfValues())) / rng.GetNumberOfValues()
        print("%-22s%s   %.4f" % (label, times, mean))
        if backend == "GPU" and method == "Gather":
            gather = vox
    image = gather.GetOutput()
    fd = image.GetFieldData()
    dims = image.GetDimensions()
    levels = gather.GetOutputDataObject(1)
    print("grid %d x %d x %d, voxel %.3f A; pyramid of %d levels down to %s; GPU memory (Gather) %.1f MiB"
          % (dims + (image.GetSpacing()[0], levels.GetNumberOfBlocks(),
                     levels.GetBlock(levels.GetNumberOfBlocks() - 1).GetDimensions(),
                     fd.GetArray("gpu_bytes").GetValue(0) / 2 ** 20)))


def vdb_export_demo(atoms, source, out_dir, resolution):
    """Writes the density pyramid (one sparse grid per level) to out/rho_density.vdb."""
    if not hasattr(particleao, "vtkParticleVDBWriter"):
        print("\nOpenVDB export skipped: particleao was built without OpenVDB "
              "(install libopenvdb-dev, reconfigure and rebuild)")
        return
    vox = particleao.vtkParticleVoxelizer()
    vox.SetInputData(atoms)
    vox.SetResolution(resolution)
    writer = particleao.vtkParticleVDBWriter()
    writer.SetInputConnection(vox.GetOutputPort(1))  # port 1: every pyramid level
    path = os.path.join(out_dir, "rho_density.vdb")
    writer.SetFileName(path)
    writer.SetSource(source)
    if not writer.Write():
        print("\nOpenVDB export to %s failed (see the error above)" % path)
        return
    print("\nOpenVDB export: %s, %.1f KiB, %d grids, %d active voxels"
          % (path, os.path.getsize(path) / 1024.0, writer.GetNumberOfGrids(),
             writer.GetNumberOfActiveVoxels()))
    try:
        import pyopenvdb
    except ImportError:
        print("  (pyopenvdb not importable: not read back; Debian package python3-openvdb)")
        return
    grids = pyopenvdb.readAll(path)[0]
    print("  read back with pyopenvdb: " + ", ".join(
        "%s (%d active)" % (g.name, g.activeVoxelCount()) for g in grids))


def ao_demo(path, out, size):
    """Side-by-side AO pictures, the time-vs-error table and plot (BenchmarkAO.py)."""
    bench = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Testing",
                         "Benchmarks", "BenchmarkAO.py")
    print("\nAmbient occlusion at %dx%d (ConeTraced and vtkSSAOPass against converged RayCast):"
          % (size, size))
    if not os.environ.get("DISPLAY"):
        print("  skipped: rendering needs an X display (Utilities/demo.sh starts Xvfb)")
        return
    result = subprocess.run([sys.executable, bench, "--data", path, "--size", str(size),
                             "--ref-rays", "256", "--runs", "3", "--cones", "6,9,16",
                             "--apertures", "0", "--plots", out],
                            capture_output=True, text=True)
    lines = [l for l in result.stdout.splitlines() if not l.startswith("plot:")]
    print("\n".join(lines))
    if result.returncode != 0:
        print(result.stderr[-2000:])
        raise SystemExit("the AO demo failed")
    with open(os.path.join(out, "ao-time-vs-error.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    for name in ("ao-side-by-side.png", "ao-time-vs-error.png", "ao-time-vs-error.md"):
        print("  wrote %s" % os.path.join(out, name))


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--data", default="Data", help="folder with the bundled data")
    parser.add_argument("--out", default="out", help="folder for the demo's output files")
    parser.add_argument("--runs", type=int, default=5, help="builds per backend (median)")
    parser.add_argument("--resolution", type=int, default=64, help="voxels along the longest edge")
    parser.add_argument("--size", type=int, default=512, help="image size of the AO pictures")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.data, "rho.pdb")
    atoms = read_pdb(path)
    bounds = atoms.GetBounds()
    print("%s: %d atoms, bounds %.1f..%.1f x %.1f..%.1f x %.1f..%.1f A"
          % ((path, atoms.GetNumberOfPoints()) + bounds))
    hash_grid_demo(atoms, args.runs)
    voxelizer_demo(atoms, args.resolution)
    vdb_export_demo(atoms, path, args.out, args.resolution)
    ao_demo(path, args.out, args.size)


if __name__ == "__main__":
    main()
