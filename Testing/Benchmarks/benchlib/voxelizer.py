"""vtkParticleVoxelizer as the benchmarks drive it: one object per configuration kind, reused (its
GL programs are compiled on its first GPU run), one Update() from scratch, the density."""

import time

import numpy as np

from vtkmodules.util import numpy_support

import particleao

STAGES = ["hash", "scan", "sort", "voxelize", "pyramid", "readback", "total"]
GPU_METHODS = ["Gather", "Scatter", "ScatterSorted"]

_POOL = {}


def MakeVoxelizer(poly, res, backend, method, samples=0, bounds=None):
    """The pool's vtkParticleVoxelizer for (backend, method, coverage), set up for this input:
    samples 0 = Exact coverage, k > 0 = Sampled(k); bounds None = the spheres' box."""
    key = (backend, method, samples)
    if key not in _POOL:
        _POOL[key] = particleao.vtkParticleVoxelizer()
    v = _POOL[key]
    v.SetInputData(poly)
    v.SetResolution(res)
    getattr(v, "SetBackendTo" + backend)()
    getattr(v, "SetMethodTo" + method)()
    if samples:
        v.SetCoverageToSampled()
        v.SetSamplesPerAxis(samples)
    else:
        v.SetCoverageToExact()
    if bounds is not None:
        v.SetBounds(bounds)
    else:
        v.UnsetBounds()
    return v


def FieldValue(image, name):
    """The first value of a field data array of the output, or None."""
    a = image.GetFieldData().GetAbstractArray(name)
    if a is None:
        return None
    return a.GetValue(0)


def RunVoxelizer(v):
    """One Update() from scratch: {stage: ms, 'wall': ms, 'method': ..., 'backend': ...}."""
    v.Modified()
    t = time.perf_counter()
    v.Update()
    wall = (time.perf_counter() - t) * 1e3
    out = v.GetOutput()
    if FieldValue(out, "time_total_ms") is None:
        raise RuntimeError("the voxelizer failed (no field data)")
    row = {s: FieldValue(out, "time_%s_ms" % s) for s in STAGES}
    row.update(wall=wall, method=FieldValue(out, "method_used"), backend=FieldValue(out, "backend_used"))
    return row


def Density(v):
    """A copy of the output's "density" (level 0), x fastest."""
    out = v.GetOutput()
    return numpy_support.vtk_to_numpy(out.GetPointData().GetArray("density")).copy()


def WarmUp(poly, gpuMethods=GPU_METHODS + ["Auto"], cpuMethods=("Gather",)):
    """Compile every GL program once (first use in the context) and touch every CPU kernel, on a
    small scene, for Exact and Sampled(1..8). Returns the seconds it took."""
    t = time.perf_counter()
    for backend, methods in (("GPU", gpuMethods), ("CPU", cpuMethods)):
        for method in methods:
            for samples in [0] + list(range(1, 9)):
                RunVoxelizer(MakeVoxelizer(poly, 32, backend, method, samples))
    return time.perf_counter() - t


def Errors(d, ref, h3=1.0):
    """(RMSE over all voxels, max |d - ref|, mass ratio sum(d) / sum(ref)) of a density against a
    reference on the same grid."""
    e = d.astype(np.float64) - ref
    return (float(np.sqrt(np.mean(e * e))), float(np.abs(e).max()),
            float(d.astype(np.float64).sum() / ref.sum()))
