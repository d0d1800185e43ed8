"""The GPU gather's skipped work (issue 16, glsl/ParticleAOVoxelizeGather.glsl), seen through its passes of
bounded work (PARTICLEAO_LOOP_BUDGET=30000 here, whatever the GL: a pass ends where a voxel's
candidates exceed the budget, so `gather_passes` counts the work of the dearest voxel):
- 1,000 coincident spheres (r 0.5) at 16^3: a repeated candidate adds the value computed for the
  one before at cost 1 (and now they are merged on the host first, see the last case), so one
  pass suffices (each candidate cutting a voxel cost a whole formula
  before: ~190 passes on llvmpipe, ~24 on a GPU), and the density equals the CPU octant kernel's
  within 1e-5;
- 40,000 distinct spheres (r 10, centres within 1e-4 of the origin) over a box they all contain,
  8^3: a voxel stops at the first sphere that fills it, so one pass (before: 40,000 units per
  voxel, 2 passes on a GPU, 11 on llvmpipe), every voxel 1;
- 100,000 coincident spheres (r 0.5) at 128^3, Methods Gather, Auto and Scatter: identical
  spheres are merged on the host into one with multiplicity 100,000 before the GPU sees them
  (vtkParticleHashGrid::SetMergeDuplicates), so each costs about what one sphere costs (the
  llvmpipe's pass over 128^3 voxels: ~0.8 s on an idle 2-core machine, well under the issue's
  2 s; checked as at most 1.5 x one sphere's time + 0.5 s, measured side by side, as CI's load
  varies) where without the merging a voxel outside the ball still visits all 100,000
  candidates (minutes), field data
  merged_duplicates 99,999, and each voxel is min(1, 100,000 c) for the coverage c of one such
  sphere by the same method (what the 100,000 copies add to one by one: bit for bit in the
  gather's fixed point, to float rounding in the scatter), c within 1e-5 of the CPU's. (The
  GPU's c differs from the CPU's by float rounding, ~5e-10, which 100,000 copies amplify to
  ~5e-5 where 100,000 c < 1: that difference is the coverage's, not the merging's.)
Usage: TestVoxelizerGPUSkips.py [egl|osmesa]; 125 = no such GL context (skipped)."""
import os
import sys
import time

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import particleao
from particleao_testing import check, FAILURES


def run(xyz, radius, res, bounds, backend, method="Gather", timed=None):
    pts = vtk.vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(xyz, dtype=np.float64), deep=True))
    poly = vtk.vtkPolyData()
    poly.SetPoints(pts)
    vox = particleao.vtkParticleVoxelizer()
    vox.SetInputData(poly)
    vox.SetRadius(radius)
    vox.SetResolution(res)
    if bounds:
        vox.SetBounds(*bounds)
    vox.SetCoverageToExact()
    getattr(vox, "SetBackendTo" + backend)()
    if backend == "GPU":
        getattr(vox, "SetMethodTo" + method)()
    t0 = time.perf_counter()
    vox.Update()
    if timed is not None:
        timed.append(time.perf_counter() - t0)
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

    coincident = np.zeros((100000, 3))
    reference, _ = run(coincident[:1], 0.5, 128, None, "CPU")
    for method in ("Gather", "Auto", "Scatter"):
        seconds = []
        one, fo = run(coincident[:1], 0.5, 128, None, "GPU", method, seconds)
        dense, fd = run(coincident, 0.5, 128, None, "GPU", method, seconds)
        if fo.get("method_used") == "Gather":
            expected = np.minimum(1.0, np.round(one * 2.0 ** 30) * 100000 / 2.0 ** 30)
        else:
            expected = np.minimum(1.0, one * 100000)
        err = float(np.abs(dense - expected).max())
        err1 = float(np.abs(one - reference).max())
        print("100,000 coincident spheres, 128^3, GPU %s (%s): %.2f s (one sphere %.2f s), merged "
              "%s, %s pass(es), max |d - min(1, 100000 c)| %.3g, one sphere: max |GPU - CPU| %.3g"
              % (method, fd.get("method_used"), seconds[1], seconds[0], fd.get("merged_duplicates"),
                 fd.get("gather_passes"), err, err1))
        check(fd.get("backend_used") == "GPU", "%s: the GPU ran" % method)
        check(fd.get("method_used") == fo.get("method_used"), "%s: the same method" % method)
        check(fd.get("merged_duplicates") == 99999, "%s: merged into one sphere" % method)
        check(fo.get("merged_duplicates") == 0, "%s: one sphere, nothing merged" % method)
        check(seconds[1] <= 1.5 * seconds[0] + 0.5, "%s: about one sphere's time (%.2f s, one "
              "sphere %.2f s)" % (method, seconds[1], seconds[0]))
        check(err <= 1e-6, "%s: each voxel min(1, 100000 c)" % method)
        check(err1 <= 1e-5, "%s: one sphere, GPU = CPU within 1e-5" % method)
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
