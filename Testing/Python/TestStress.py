"""Stress cases for the hash grid and the voxelizer (ctest label `stress`): each ends in the right
answer, checked against the CPU reference or an exact value, or in a clear error.
Usage: TestStress.py <case>   (cases: see CASES below; each is its own ctest entry)"""
import math
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import particleao
from particleao_testing import spheres

TOL = 1e-5


def voxelize(poly, backend="GPU", method="Gather", resolution=32, bounds=None, samples=0):
    vox = particleao.vtkParticleVoxelizer()
    vox.SetInputData(poly)
    vox.SetResolution(resolution)
    getattr(vox, "SetBackendTo" + backend)()
    getattr(vox, "SetMethodTo" + method)()
    if bounds is not None:
        vox.SetBounds(*bounds)
    if samples:
        vox.SetCoverageToSampled()
        vox.SetSamplesPerAxis(samples)
    vox.Update()
    image = vox.GetOutput()
    d = vtk_to_numpy(image.GetPointData().GetArray("density")).astype(float)
    return d, image


def all_methods_agree(poly, label, **kw):
    """Every GPU method equals the CPU reference within TOL; returns (failures, cpu density, image)."""
    ref, image = voxelize(poly, "CPU", "Gather", **kw)
    failures = 0
    for method in ("Gather", "Scatter", "ScatterSorted", "Auto"):
        d, _ = voxelize(poly, "GPU", method, **kw)
        err = float(np.max(np.abs(d - ref))) if d.shape == ref.shape else float("inf")
        if err > TOL:
            failures += 1
            print("FAIL %s: GPU %s vs CPU max diff %g" % (label, method, err))
    return failures, ref, image


def mass_ok(d, image, volume, label, tol=1e-4):
    h = image.GetSpacing()[0]
    mass = d.sum() * h ** 3
    rel = abs(mass - volume) / volume
    print("%s: mass %.9g vs %.9g (relative %.2e)" % (label, mass, volume, rel))
    return 0 if rel <= tol else 1


def case_offset():
    """Coordinates offset by 1e7 with a small extent: the same density as at the origin."""
    rng = np.random.default_rng(1)
    c = rng.uniform(0, 10, (300, 3))
    failures = 0
    base = {}
    for offset in (0.0, 1.0e7):
        poly = spheres(c + offset, 0.4)
        f, ref, _ = all_methods_agree(poly, "offset %g" % offset, resolution=24)
        failures += f
        base[offset] = ref
    err = float(np.max(np.abs(base[0.0] - base[1.0e7])))
    print("offset 1e7 vs 0: max diff %g" % err)
    return failures + (err > TOL)


def case_flat():
    """Flat data (z = 0, as data.powerlaw): the grid is as thick as the spheres; exact mass."""
    rng = np.random.default_rng(2)
    c = np.zeros((400, 3))
    c[:, :2] = np.stack(np.meshgrid(np.arange(20), np.arange(20)), -1).reshape(-1, 2) * 2.0
    c[:, :2] += rng.uniform(-0.2, 0.2, (400, 2))
    f, ref, image = all_methods_agree(spheres(c, 0.7), "flat", resolution=64)
    return f + mass_ok(ref, image, 400 * 4 / 3 * math.pi * 0.7 ** 3, "flat")


def case_line():
    """Particles on a line: a grid one sphere thick."""
    c = np.zeros((200, 3))
    c[:, 0] = np.arange(200) * 1.5
    f, ref, image = all_methods_agree(spheres(c, 0.6), "line", resolution=128)
    return f + mass_ok(ref, image, 200 * 4 / 3 * math.pi * 0.6 ** 3, "line")


def case_radii_span():
    """Radii from 1e-6 to 1e3 in one set (well apart): every method agrees, mass is exact."""
    radii = np.array([1e-6, 1e-4, 1e-2, 1.0, 1e1, 1e2, 1e3])
    x = np.cumsum(2.2 * radii) - 1.1 * radii
    c = np.stack([x, np.zeros_like(x), np.zeros_like(x)], -1)
    poly = spheres(c, radii)
    f, ref, image = all_methods_agree(poly, "radii 1e-6..1e3", resolution=96)
    return f + mass_ok(ref, image, float(np.sum(4 / 3 * math.pi * radii ** 3)), "radii span")


def case_resolution_1():
    """Resolution 1: one voxel holding min(1, total volume / h^3)."""
    c = np.array([[0.0, 0.0, 0.0], [3.0, 0.5, 0.2]])
    poly = spheres(c, 1.0)
    failures = 0
    for backend in ("GPU", "CPU"):
        d, image = voxelize(poly, backend, "Gather", resolution=1)
        dims = image.GetDimensions()
        h = image.GetSpacing()[0]
        want = min(1.0, 2 * 4 / 3 * math.pi / h ** 3)
        print("resolution 1 %s: dims %s value %.7f want %.7f" % (backend, dims, d[0], want))
        failures += dims != (1, 1, 1) or abs(d[0] - want) > TOL
    return failures


def case_bounds_smaller():
    """User bounds smaller than the data: the sub-block of the full grid on the same lattice."""
    rng = np.random.default_rng(4)
    poly = spheres(rng.uniform(0.5, 15.5, (500, 3)), 0.45)
    full, _ = voxelize(poly, "CPU", "Gather", resolution=16, bounds=(0, 16, 0, 16, 0, 16))
    full = full.reshape(16, 16, 16)[4:12, 4:12, 4:12].ravel()
    failures = 0
    for backend, method in (("CPU", "Gather"), ("GPU", "Gather"), ("GPU", "Scatter"), ("GPU", "ScatterSorted")):
        d, _ = voxelize(poly, backend, method, resolution=8, bounds=(4, 12, 4, 12, 4, 12))
        err = float(np.max(np.abs(d - full)))
        print("bounds smaller %s %s: max diff to the full grid's block %g" % (backend, method, err))
        failures += err > TOL
    return failures


def case_boundaries():
    """Centres exactly on hash-cell and voxel boundaries (integer coordinates, h = 1)."""
    g = np.arange(0, 9, dtype=float)
    c = np.stack(np.meshgrid(g, g, g), -1).reshape(-1, 3)
    poly = spheres(c, 0.5)
    f, ref, image = all_methods_agree(poly, "boundaries", resolution=10, bounds=(-1, 9, -1, 9, -1, 9))
    return f + mass_ok(ref, image, len(c) * 4 / 3 * math.pi * 0.125, "boundaries")


def case_coincident():
    """1e5 coincident particles: the hash grid (GPU = CPU, all in one cell), and 1e4 of them
    voxelized (clamped to 1 inside, GPU = CPU)."""
    c = np.tile([[5.0, 5.0, 5.0]], (100000, 1))
    poly = spheres(c, 1.0)
    failures = 0
    starts = {}
    for backend in ("GPU", "CPU"):
        grid = particleao.vtkParticleHashGrid()
        grid.SetDataSet(poly)
        getattr(grid, "SetBackendTo" + backend)()
        failures += not grid.Build()
        starts[backend] = vtk_to_numpy(grid.GetCellStarts()).copy()
        counts = np.diff(starts[backend])
        failures += counts.max() != 100000
    failures += not np.array_equal(starts["GPU"], starts["CPU"])
    f, ref, _ = all_methods_agree(spheres(c[:10000], 1.0), "coincident 1e4", resolution=6)
    print("coincident: max density %.6f (clamped)" % ref.max())
    return failures + f + (abs(ref.max() - 1.0) > 0)


def case_zero_radius():
    """Radius 0 is a point: it is binned, and covers nothing."""
    rng = np.random.default_rng(6)
    g = np.arange(10, dtype=float)
    c = np.stack(np.meshgrid(g, g, g), -1).reshape(-1, 3) + rng.uniform(-0.1, 0.1, (1000, 3))
    r = np.where(np.arange(1000) % 2 == 0, 0.0, 0.3)  # lattice spacing 1: no overlaps
    f, ref, image = all_methods_agree(spheres(c, r), "zero radius", resolution=32)
    return f + mass_ok(ref, image, 500 * 4 / 3 * math.pi * 0.3 ** 3, "zero radius")


def case_repeated():
    """Repeated Update() with changing inputs: never a stale result, no growth in GPU memory."""
    rng = np.random.default_rng(7)
    vox = particleao.vtkParticleVoxelizer()
    vox.SetResolution(24)
    vox.SetBackendToGPU()
    failures = 0
    sizes = []
    for it in range(30):
        n = 200 if it % 2 == 0 else 400
        poly = spheres(rng.uniform(0, 10, (n, 3)), 0.5)
        vox.SetInputData(poly)
        vox.Update()
        d = vtk_to_numpy(vox.GetOutput().GetPointData().GetArray("density")).astype(float)
        ref, _ = voxelize(poly, "CPU", "Gather", resolution=24)
        err = float(np.max(np.abs(d - ref))) if d.shape == ref.shape else float("inf")
        failures += err > TOL
        sizes.append((n, vox.GetOutput().GetFieldData().GetArray("gpu_bytes").GetValue(0)))
    grow = {n: {b for m, b in sizes if m == n} for n in (200, 400)}
    print("gpu_bytes per input size over 30 updates:", grow)
    return failures + any(len(v) > 2 for v in grow.values())


def case_polydisperse():
    """data.powerlaw (radii 0.5..82, flat): GPU Gather with and without the small/large split,
    and Scatter, against the CPU scatter. Without the split every voxel reads every particle:
    on llvmpipe that runs in many bounded passes (lanes in lockstep pay for the dearest lane),
    which must not lose any contribution."""
    import os
    reader = particleao.vtkParticleLAMMPSDataReader()
    reader.SetFileName(os.path.join(os.environ.get("PARTICLEAO_DATA", "Data"), "data.powerlaw"))
    reader.Update()
    poly = reader.GetOutput()
    ref, _ = voxelize(poly, "CPU", "Scatter", resolution=12)
    failures = 0
    for split in (True, False):
        vox = particleao.vtkParticleVoxelizer()
        vox.SetInputData(poly)
        vox.SetResolution(12)
        vox.SetBackendToGPU()
        vox.SetMethodToGather()
        vox.SetSplitLargeParticles(split)
        vox.Update()
        fd = vox.GetOutput().GetFieldData()
        d = vtk_to_numpy(vox.GetOutput().GetPointData().GetArray("density")).astype(float)
        err = float(np.max(np.abs(d - ref)))
        print("%s: passes %d, voxelize %.0f ms, max diff vs CPU %g"
              % (fd.GetAbstractArray("method_used").GetValue(0),
                 fd.GetArray("gather_passes").GetValue(0), fd.GetArray("time_voxelize_ms").GetValue(0), err))
        failures += err > TOL
    return failures


CASES = {name[5:]: fn for name, fn in globals().items() if name.startswith("case_")}

if __name__ == "__main__":
    which = sys.argv[1]
    failures = CASES[which]()
    print("%s: %d failures" % (which, failures))
    sys.exit(1 if failures else 0)
