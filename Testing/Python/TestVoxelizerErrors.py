"""vtkParticleVoxelizer's errors: each names the problem and the fix, the filter does not crash,
and it recovers when the input or setting is fixed.
- a level-0 grid beyond the GL context's largest storage buffer (llvmpipe: 128 MiB): the error
  names GL_MAX_SHADER_STORAGE_BLOCK_SIZE and a resolution that fits, and that resolution works;
- invalid particles (NaN coordinate, negative radius): the hash grid's message arrives as the
  voxelizer's own error;
- an outlier far away: the hash grid's cap warning arrives as the voxelizer's warning, and the
  density is still exact (the same as the CPU reference)."""
import os
import re
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import particleao
from particleao_testing import observe, voxelizer  # noqa: E402  (Testing/Python)

DATA = os.environ.get("PARTICLEAO_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))


def particles(n, seed=1):
    rng = np.random.default_rng(seed)
    pts = vtk.vtkPoints()
    pts.SetDataTypeToDouble()
    radius = vtk.vtkDoubleArray()
    radius.SetName("radius")
    for p in rng.uniform(0, 10, (n, 3)):
        pts.InsertNextPoint(*p)
        radius.InsertNextValue(0.3)
    poly = vtk.vtkPolyData()
    poly.SetPoints(pts)
    poly.GetPointData().AddArray(radius)
    return poly


def main():
    failures = 0
    poly = particles(500)

    # Memory limit of the GL context.
    vox = particleao.vtkParticleVoxelizer()
    log = observe(vox)
    vox.SetInputData(poly)
    vox.SetBackendToGPU()
    vox.SetResolution(400)  # 400^3 floats = 244 MiB in one buffer
    vox.Update()
    limit = particleao.vtkParticleGLContext.GetGlobal().GetMaxStorageBlockSize()
    message = " ".join(log["errors"])
    print("resolution 400:", message[:300])
    fits = re.search(r"resolution of at most (\d+)", message)
    failures += not (log["errors"] and "GL_MAX_SHADER_STORAGE_BLOCK_SIZE" in message and fits)
    if fits and limit > 0:
        vox.SetResolution(int(fits.group(1)))
        log["errors"].clear()
        vox.Update()
        dims = vox.GetOutput().GetDimensions()
        print("suggested resolution %s works: dims %s" % (fits.group(1), dims))
        failures += bool(log["errors"]) or max(dims) != int(fits.group(1))

    # Invalid particles.
    bad = particles(100)
    bad.GetPoints().SetPoint(7, float("nan"), 0, 0)
    vox = particleao.vtkParticleVoxelizer()
    log = observe(vox)
    vox.SetInputData(bad)
    vox.Update()
    message = " ".join(log["errors"])
    print("NaN:", message[:200])
    failures += not ("point 7" in message and "Remove them" in message)
    bad.GetPoints().SetPoint(7, 1, 1, 1)
    bad.GetPointData().GetArray("radius").SetValue(3, -1.0)
    bad.Modified()
    log["errors"].clear()
    vox.Update()
    message = " ".join(log["errors"])
    print("negative radius:", message[:200])
    failures += "negative" not in message
    bad.GetPointData().GetArray("radius").SetValue(3, 0.3)
    bad.Modified()
    log["errors"].clear()
    vox.Update()
    failures += bool(log["errors"]) or vox.GetOutput().GetPointData().GetArray("density") is None

    # Outlier: one warning through the voxelizer, exact density.
    far = particles(2000)
    far.GetPoints().SetPoint(0, 1e6, 1e6, 1e6)
    results = {}
    for backend in ("GPU", "CPU"):
        vox = voxelizer(far, Resolution=32, Bounds=(0, 10, 0, 10, 0, 10), Backend=backend)
        log = observe(vox)
        vox.Update()
        results[backend] = vtk_to_numpy(vox.GetOutput().GetPointData().GetArray("density")).copy()
        print(backend, "outlier warnings:", [w[:80] for w in log["warnings"]])
        failures += len(log["warnings"]) != 1 or "MaxNumberOfCells" not in log["warnings"][0]
    diff = float(np.abs(results["GPU"] - results["CPU"]).max())
    print("outlier: GPU vs CPU max diff", diff)
    failures += diff > 1e-5

    # An empty frame (drum.lammpstrj's first step: a pour) in a pipeline: one empty voxel, no
    # message from the voxelizer or the pipeline (it advertised 72^3 and made one voxel: "update
    # extent outside whole extent"); the next non-empty step gives its grid.
    messages = vtk.vtkStringOutputWindow()
    previous = vtk.vtkOutputWindow.GetInstance()
    vtk.vtkOutputWindow.SetInstance(messages)
    reader = particleao.vtkParticleLAMMPSDumpReader()
    reader.SetFileName(os.path.join(DATA, "drum.lammpstrj"))
    vox = particleao.vtkParticleVoxelizer()
    vox.SetInputConnection(reader.GetOutputPort())
    vox.SetResolution(72)
    vox.UpdateInformation()
    steps = vox.GetOutputInformation(0).Get(vtk.vtkStreamingDemandDrivenPipeline.TIME_STEPS())
    vox.UpdateTimeStep(steps[0])
    empty = vox.GetOutput()
    density = vtk_to_numpy(empty.GetPointData().GetArray("density"))
    print("empty frame: input", reader.GetOutput().GetNumberOfPoints(), "particles, dims",
          empty.GetDimensions(), "density sum", float(density.sum()))
    failures += reader.GetOutput().GetNumberOfPoints() != 0 or empty.GetNumberOfPoints() != 1
    failures += float(density.sum()) != 0.0
    vox.UpdateTimeStep(steps[-1])
    full = vox.GetOutput()
    print("last frame: dims", full.GetDimensions())
    failures += max(full.GetDimensions()) != 72
    vtk.vtkOutputWindow.SetInstance(previous)
    text = messages.GetOutput()
    print("pipeline messages:", text.strip()[:300] or "none")
    failures += "ERR" in text or "rror" in text or "arning" in text

    print("failures:", failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
