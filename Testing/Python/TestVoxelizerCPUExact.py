"""The CPU backend's Exact path (octant-volume tiles on every core, issue 16):
- rho.pdb at 96^3: the same bits with 1 and 2 threads and with the input shuffled; at 48^3, mass
  within 1e-4 (relative) of the one-thread scatter of the shaders' per-voxel float formula; Auto picks
  it and says why (method_reason, cpu_kernel, cpu_threads);
- 400 of its atoms (a compact piece) at 24^3: every voxel within 1e-5 of min(1, the sum of the
  PyPI package `overlap`'s exact sphere-hexahedron volumes) (needs the venv);
- 100,000 coincident spheres (r 0.5) at 128^3: under 2 s, merged into one (merged_duplicates),
  each voxel min(1, 100000 x the single sphere's coverage);
- 400 spheres within 1e-3 of one point: the voxels filled by the first spheres take no more
  (saturated_skips > 0), the density as the scatter's to 5e-5 (the scatter sums 400 floats:
  its rounding reaches N eps = 2.4e-5, plus its float formula's)."""
import os
import sys
import time

import numpy as np
import overlap
import vtk
from vtk.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import particleao
from particleao_testing import check, observe, FAILURES

DATA = os.environ.get("PARTICLEAO_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))


def poly_of(xyz, radius=None):
    pts = vtk.vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(xyz, dtype=np.float64), deep=True))
    poly = vtk.vtkPolyData()
    poly.SetPoints(pts)
    if radius is not None:
        r = numpy_to_vtk(np.ascontiguousarray(radius, dtype=np.float64), deep=True)
        r.SetName("radius")
        poly.GetPointData().AddArray(r)
    return poly


def run(poly, res, method="Auto", radius=None, bounds=None):
    vox = particleao.vtkParticleVoxelizer()
    log = observe(vox)
    vox.SetInputData(poly)
    if radius is not None:
        vox.SetRadius(radius)
    vox.SetResolution(res)
    if bounds:
        vox.SetBounds(*bounds)
    vox.SetBackendToCPU()
    vox.SetCoverageToExact()
    getattr(vox, "SetMethodTo" + method)()
    t0 = time.perf_counter()
    vox.Update()
    seconds = time.perf_counter() - t0
    out = vox.GetOutput()
    fd = out.GetFieldData()
    fields = {fd.GetAbstractArray(i).GetName(): fd.GetAbstractArray(i).GetValue(0)
              for i in range(fd.GetNumberOfArrays())}
    check(not log["errors"], "%s %d: no errors %s" % (method, res, log["errors"][:1]))
    return vtk_to_numpy(out.GetPointData().GetArray("density")).copy(), fields, seconds


def main():
    reader = particleao.vtkParticlePDBReader()
    reader.SetFileName(os.path.join(DATA, "rho.pdb"))
    reader.Update()
    rho = reader.GetOutput()
    xyz = vtk_to_numpy(rho.GetPoints().GetData()).astype(np.float64)
    radius = vtk_to_numpy(rho.GetPointData().GetArray("radius")).astype(np.float64)
    print("rho.pdb: %d atoms" % len(xyz))

    os.environ["PARTICLEAO_NUM_THREADS"] = "2"
    d2, f2, t2 = run(poly_of(xyz, radius), 96)
    print("2 threads: %.2f s, %s" % (t2, {k: f2[k] for k in ("method_used", "method_reason", "cpu_kernel", "cpu_threads")}))
    check(f2["method_used"] == "Gather" and f2.get("cpu_kernel") == "OctantTiles" and f2["cpu_threads"] == 2
          and "octant" in f2["method_reason"], "Auto on the CPU: the octant tiles on every thread, and why")
    os.environ["PARTICLEAO_NUM_THREADS"] = "1"
    d1, f1, t1 = run(poly_of(xyz, radius), 96)
    order = np.random.default_rng(2).permutation(len(xyz))
    ds, _, _ = run(poly_of(xyz[order], radius[order]), 96)
    del os.environ["PARTICLEAO_NUM_THREADS"]
    print("1 thread: %.2f s" % t1)
    check(f1["cpu_threads"] == 1 and np.array_equal(d1.view(np.uint32), d2.view(np.uint32)),
          "the same bits on 1 and 2 threads")
    check(np.array_equal(ds.view(np.uint32), d2.view(np.uint32)), "the same bits with the input shuffled")
    d48, _, _ = run(poly_of(xyz, radius), 48)
    dsc, fsc, tsc = run(poly_of(xyz, radius), 48, method="Scatter")
    err = float(np.abs(d48 - dsc).max())
    mass = abs(float(d48.sum()) - float(dsc.sum())) / float(dsc.sum())
    print("vs the per-voxel scatter (%.2f s): max %.3g, mass %.3g" % (tsc, err, mass))
    check(mass <= 1e-4, "octant tiles = per-voxel formula in mass within 1e-4")

    # A compact piece against `overlap`, voxel by voxel.
    centre = np.median(xyz, axis=0)
    piece = np.argsort(np.linalg.norm(xyz - centre, axis=1))[:400]
    pxyz, prad = xyz[piece], radius[piece]
    lo, hi = (pxyz - prad[:, None]).min(axis=0), (pxyz + prad[:, None]).max(axis=0)
    n = 24
    h = float((hi - lo).max()) / n
    bounds = [v for a in range(3) for v in (float(lo[a]), float(lo[a]) + n * h)]
    dp, _, _ = run(poly_of(pxyz, prad), n, bounds=bounds)
    dp = dp.reshape(n, n, n)  # z, y, x
    total = np.zeros((n, n, n))
    offsets = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], float)
    for c, r in zip(pxyz, prad):
        sphere = overlap.Sphere(c, r)
        i0 = np.maximum(np.floor((c - r - lo) / h).astype(int), 0)
        i1 = np.minimum(np.floor((c + r - lo) / h).astype(int), n - 1)
        for k in range(i0[2], i1[2] + 1):
            for j in range(i0[1], i1[1] + 1):
                for i in range(i0[0], i1[0] + 1):
                    vlo = lo + np.array([i, j, k]) * h
                    near = np.clip(c, vlo, vlo + h) - c
                    far = np.maximum(np.abs(c - vlo), np.abs(c - vlo - h))
                    if near @ near >= r * r:
                        continue
                    if far @ far <= r * r:
                        total[k, j, i] += 1.0
                        continue
                    total[k, j, i] += overlap.overlap_volume(sphere, overlap.Hexahedron(vlo + h * offsets)) / h ** 3
    err = float(np.abs(dp - np.minimum(total, 1.0)).max())
    print("400 atoms at 24^3 against overlap: max |error| %.3g" % err)
    check(err <= 1e-5, "every voxel within 1e-5 of overlap's sum")

    # 100,000 coincident spheres.
    one, _, _ = run(poly_of(np.zeros((1, 3))), 128, radius=0.5)
    many, fm, tm = run(poly_of(np.zeros((100000, 3))), 128, radius=0.5)
    print("100,000 coincident spheres at 128^3: %.2f s, merged %s" % (tm, fm.get("merged_duplicates")))
    check(tm < 2.0, "100,000 coincident spheres at 128^3 in < 2 s (%.2f s)" % tm)
    check(fm.get("merged_duplicates") == 99999, "merged into one sphere")
    fixed = np.round(one.astype(np.float64) * 2.0 ** 30)
    expected = np.minimum(1.0, fixed * 100000 / 2.0 ** 30)
    check(float(np.abs(many - expected).max()) <= 1e-6, "each voxel min(1, 100000 c)")

    # Nearly coincident spheres: saturation.
    rng = np.random.default_rng(4)
    near = rng.uniform(-1e-3, 1e-3, (400, 3))
    bounds = (-0.6, 0.6, -0.6, 0.6, -0.6, 0.6)
    dn, fn, tn = run(poly_of(near), 24, radius=0.5, bounds=bounds)
    dref, _, tref = run(poly_of(near), 24, method="Scatter", radius=0.5, bounds=bounds)
    print("400 spheres near one point, 24^3: %.2f s (scatter %.2f s), saturated skips %s, max diff %.3g"
          % (tn, tref, fn.get("saturated_skips"), float(np.abs(dn - dref).max())))
    check(fn.get("saturated_skips", 0) > 0 and float(np.abs(dn - dref).max()) <= 5e-5,
          "full voxels skipped, the density as the scatter's")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
