"""Density properties of vtkParticleVoxelizer on both backends:
- mass conservation: for non-overlapping spheres, sum(d) h^3 = sum(4/3 pi r^3) within 1e-4;
- Sampled(k) error against Exact shrinks as k grows (k = 1, 2, 4, 8);
- every pyramid level equals the definition (mean of 2x2x2 children, outside children = 0),
  recomputed here with numpy from level 0, and the levels' image geometry is right;
- field data carries the stage times, method and backend;
- re-executes only when input or settings change;
- behind a reader, downstream image filters get the true extent on the first update."""
import math
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import particleao
from particleao_testing import voxelizer  # (Testing/Python)


def lattice_spheres(n_side, spacing, seed=3):
    """Non-overlapping spheres: jittered lattice, radius < half the spacing minus the jitter."""
    rng = np.random.default_rng(seed)
    points = vtk.vtkPoints()
    points.SetDataTypeToDouble()
    radius = vtk.vtkDoubleArray()
    radius.SetName("radius")
    volume = 0.0
    for k in range(n_side):
        for j in range(n_side):
            for i in range(n_side):
                c = (np.array([i, j, k]) + 0.5) * spacing + rng.uniform(-0.1, 0.1, 3) * spacing
                r = rng.uniform(0.1, 0.38) * spacing
                points.InsertNextPoint(*c)
                radius.InsertNextValue(r)
                volume += 4.0 / 3.0 * math.pi * r ** 3
    poly = vtk.vtkPolyData()
    poly.SetPoints(points)
    poly.GetPointData().AddArray(radius)
    return poly, volume


def run(poly, **settings):
    vox = voxelizer(poly, **settings)
    vox.Update()
    return vox


def density(image):
    return vtk_to_numpy(image.GetPointData().GetArray("density")).astype(float)


def downsample(fine, dims):
    f = fine.reshape(dims[2], dims[1], dims[0])
    pad = [(0, d % 2) for d in (dims[2], dims[1], dims[0])]
    f = np.pad(f, pad)
    c = f.reshape(f.shape[0] // 2, 2, f.shape[1] // 2, 2, f.shape[2] // 2, 2).mean(axis=(1, 3, 5))
    return c.ravel(), [c.shape[2], c.shape[1], c.shape[0]]


def main():
    failures = 0
    poly, volume = lattice_spheres(9, 2.0)
    for backend in ("GPU", "CPU"):
        methods = ("Gather", "Scatter", "ScatterSorted") if backend == "GPU" else ("Gather",)
        for method in methods:
            vox = run(poly, Resolution=48, Backend=backend, Method=method)
            image = vox.GetOutput()
            h = image.GetSpacing()[0]
            mass = density(image).sum() * h ** 3
            rel = abs(mass - volume) / volume
            ok = rel <= 1e-4
            failures += not ok
            print("%s %s: mass %.6f vs %.6f, relative error %.2e %s"
                  % (backend, method, mass, volume, rel, "" if ok else "FAIL"))

            # Pyramid: each level from the previous one by the definition.
            levels = vox.GetOutputDataObject(1)
            fine = density(levels.GetBlock(0))
            dims = list(levels.GetBlock(0).GetDimensions())
            for level in range(1, levels.GetNumberOfBlocks()):
                want, want_dims = downsample(fine, dims)
                block = levels.GetBlock(level)
                got = density(block)
                err = float(np.max(np.abs(got - want)))
                geometry_ok = (list(block.GetDimensions()) == want_dims and
                               abs(block.GetSpacing()[0] - h * 2 ** level) < 1e-12 * h * 2 ** level)
                if err > 1e-6 or not geometry_ok:
                    failures += 1
                    print("FAIL level %d: max error %.3g, dims %s vs %s"
                          % (level, err, block.GetDimensions(), want_dims))
                fine, dims = got, want_dims
            last = levels.GetBlock(levels.GetNumberOfBlocks() - 1).GetDimensions()
            failures += last != (1, 1, 1)
            fd = image.GetFieldData()
            for name in ("time_hash_ms", "time_scan_ms", "time_sort_ms", "time_voxelize_ms",
                         "time_pyramid_ms", "time_readback_ms", "time_total_ms", "gpu_bytes"):
                failures += fd.GetArray(name) is None
            failures += fd.GetAbstractArray("backend_used").GetValue(0) != backend
            failures += fd.GetAbstractArray("method_used").GetValue(0) != method

    # Sampled(k) converges to Exact.
    exact = density(run(poly, Resolution=32, Backend="GPU", Method="Gather").GetOutput())
    errors = []
    for k in (1, 2, 4, 8):
        got = density(run(poly, Resolution=32, Backend="GPU", Method="Gather", Coverage="Sampled",
                          SamplesPerAxis=k).GetOutput())
        errors.append(float(np.sqrt(np.mean((got - exact) ** 2))))
    print("Sampled RMSE vs Exact for k = 1, 2, 4, 8:", ["%.4f" % e for e in errors])
    failures += not all(b < a for a, b in zip(errors, errors[1:]))

    # No re-execution without a change; re-execution after one.
    vox = run(poly, Resolution=16)
    t = vox.GetOutput().GetMTime()
    vox.Update()
    failures += vox.GetOutput().GetMTime() != t
    vox.SetResolution(17)
    vox.Update()
    failures += vox.GetOutput().GetDimensions()[0] != 17

    # In a pipeline behind a reader, downstream image filters see the true whole extent on the
    # first update (the grid depends on the data's bounds).
    import os
    reader = vtk.vtkPDBReader()
    reader.SetFileName(os.path.join(os.environ.get("PARTICLEAO_DATA", "Data"), "il2.pdb"))
    vox = particleao.vtkParticleVoxelizer()
    vox.SetInputConnection(reader.GetOutputPort())
    vox.SetResolution(40)
    smooth = vtk.vtkImageGaussianSmooth()
    smooth.SetInputConnection(vox.GetOutputPort())
    smooth.Update()
    dims = smooth.GetOutput().GetDimensions()
    print("reader -> voxelizer -> vtkImageGaussianSmooth:", dims)
    failures += dims != vox.GetOutput().GetDimensions() or max(dims) != 40

    print("failures:", failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
