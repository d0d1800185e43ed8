"""The GPU gather's skipped work (issue 16, glsl/VoxelizeGather.glsl), seen through its passes of
bounded work (PARTICLEAO_LOOP_BUDGET=30000 here, whatever the GL: a pass ends where a voxel's
candidates exceed the budget, so `gather_passes` counts the work of the dearest voxel):
- 1,000 coincident spheres (r 0.5) at 16^3: a repeated candidate adds the value computed for the
  one before at cost 1, so one pass suffices (each candidate cutting a voxel cost a whole formula
  before: ~190 passes on llvmpipe, ~24 on a GPU), and the density equals the CPU octant kernel's
  within 1e-5;
- 40,000 distinct spheres (r 10, centres within 1e-4 of the origin) over a box they all contain,
  8^3: a voxel stops at the first sphere that fills it, so one pass (before: 40,000 units per
  voxel, 2 passes on a GPU, 11 on llvmpipe), every voxel 1.
Usage: TestVoxelizerGPUSkips.py [egl|osmesa]; 125 = no such GL context (skipped)."""
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import particleao
from particleao_testing import check, FAILURES


def run(xyz, radius, res, bounds, backend):
    pts = vtk.vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(xyz, dtype=np.float64), deep=True))
    poly = vtk.vtkPolyData()
    poly.SetPoints(pts)
    vox = particleao.vtkParticleVoxelizer()
    vox.SetInputData(poly)
    vox.SetRadius(radius)
    vox.SetResolution(res)
    vox.SetBounds(*bounds)
    vox.SetCoverageToExact()
    getattr(vox, "SetBackendTo" + backend)()
    if backend == "GPU":
        vox.SetMethodToGather()
    vox.Update()
    out = vox.GetOutput()
    fd = out.GetFieldData()
    fields = {fd.GetAbstractArray(i).GetName(): fd.GetAbstractArray(i).GetValue(0)
              for i in range(fd.GetNumberOfArrays())}
    return vtk_to_numpy(out.GetPointData().GetArray("density")).astype(np.float64), fields


def main():
    api = sys.argv[1] if len(sys.argv) > 1 else "egl"
    context = particleao.vtkParticleGLContext.GetGlobal()
    getattr(context, "SetAPITo" + {"egl": "EGL", "osmesa": "OSMesa"}[api])()
    if not context.Initialize():
        print("no %s context: skipped" % api)
        return 125
    os.environ["PARTICLEAO_LOOP_BUDGET"] = "30000"

    bounds = (-0.6, 0.6, -0.6, 0.6, -0.6, 0.6)
    gpu, fg = run(np.zeros((1000, 3)), 0.5, 16, bounds, "GPU")
    cpu, _ = run(np.zeros((1000, 3)), 0.5, 16, bounds, "CPU")
    err = float(np.abs(gpu - cpu).max())
    print("1,000 coincident spheres, 16^3: %s, %s pass(es), max |GPU - CPU| %.3g"
          % (fg.get("method_used"), fg.get("gather_passes"), err))
    check(fg.get("backend_used") == "GPU" and fg.get("method_used") == "Gather", "the GPU gather ran")
    check(fg.get("gather_passes") == 1, "repeated candidates at cost 1: one pass")
    check(err <= 1e-5, "GPU = CPU within 1e-5")

    rng = np.random.default_rng(16)
    many = rng.uniform(-1e-4, 1e-4, (40000, 3))
    box = (-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    full, ff = run(many, 10.0, 8, box, "GPU")
    print("40,000 spheres containing the box, 8^3: %s pass(es), density in [%g, %g]"
          % (ff.get("gather_passes"), full.min(), full.max()))
    check(ff.get("gather_passes") == 1, "a full voxel takes no more candidates: one pass")
    check(bool(np.all(full == 1.0)), "every voxel 1")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
