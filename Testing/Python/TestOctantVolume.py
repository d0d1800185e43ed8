"""The octant volume W(x, y, z) = |ball(0, r) ∩ {X < x, Y < y, Z < z}| behind the CPU backend's
Exact coverage (Filters/Private/ParticleAOOctantVolume.cxx), against the PyPI package `overlap` (Strobl
et al.) with the box = the octant clipped to the ball's bounding box: random points (r from 0.01
to 1000), and the degenerate ones: planes through the centre, tangent planes, points outside the
ball's box, on the sphere. Then the voxelizer's CPU Exact on spheres of r/h = 300 and 1000 (where
differences of large W could cancel), a 5^3 window on their surface, against `overlap` per voxel
(r/h = 300) and a 40-digit evaluation of the closed form (r/h = 1000, where `overlap`'s own
error is ~5e-6)."""
import math
import sys

import mpmath
import numpy as np
import overlap
from vtk.util.numpy_support import vtk_to_numpy

import particleao
from particleao_testing import voxelize_window  # (Testing/Python)

W = particleao.vtkParticleVoxelizer.OctantVolume
TOLERANCE = 1e-5  # relative to r^3 for W; absolute (voxel units) for coverage


def overlap_w(p, r):
    lo = np.full(3, -r)
    hi = np.minimum(np.asarray(p, float), r)
    if np.any(hi <= lo):
        return 0.0
    corners = np.array([[lo[0], lo[1], lo[2]], [hi[0], lo[1], lo[2]], [hi[0], hi[1], lo[2]],
                        [lo[0], hi[1], lo[2]], [lo[0], lo[1], hi[2]], [hi[0], lo[1], hi[2]],
                        [hi[0], hi[1], hi[2]], [lo[0], hi[1], hi[2]]])
    return overlap.overlap_volume(overlap.Sphere([0.0, 0.0, 0.0], r), overlap.Hexahedron(corners))


def reference_w(p, r, rng):
    """`overlap` at p, or, where p is degenerate (a corner or an edge of the octant on the
    sphere, a plane through the centre...: overlap 0.2.0 returns negative or zero volumes there),
    the median of overlap at three points 1e-7 r away. W is Lipschitz with constant < 2 pi r^2,
    so the perturbation moves it by < 2e-6 r^3."""
    p = np.asarray(p, float)
    degenerate = np.any(np.isclose(np.abs(p), 0.0, atol=1e-12 * r)) or any(
        math.isclose(float(p[list(s)] @ p[list(s)]), r * r, rel_tol=1e-9)
        for s in ((0,), (1,), (2,), (0, 1), (0, 2), (1, 2), (0, 1, 2)))
    if not degenerate:
        return overlap_w(p, r)
    values = []
    for _ in range(3):
        d = rng.normal(size=3)
        values.append(overlap_w(p + 1e-7 * r * d / np.linalg.norm(d), r))
    return float(np.median(values))


def precise_coverage(center, r, lo):
    """|ball ∩ [lo, lo + 1]| from the derivation's closed form at 40 digits (mpmath): the check of
    the double evaluation's cancellation where `overlap` itself loses digits (at r = 1000 it is
    off by ~5e-6)."""
    mp = mpmath.mp
    mp.dps = 40
    R = mpmath.mpf(r)

    def P(z):
        return R * R * z - z ** 3 / 3

    def J(a, z, w):
        return (a * ((R * R - a * a) / 2 - 2 * R * R) * mpmath.atan2(z, w) - a * z * w / 2
                + 2 * R ** 3 * mpmath.atan2(a * z, R * w)) / 3

    def H(a, b):
        zm = mpmath.sqrt(max(R * R - a * a - b * b, 0))
        h = a * b * zm / 2 - (a * (R * R - a * a) * mpmath.atan2(zm, b)
                              + b * (R * R - b * b) * mpmath.atan2(zm, a)) / 4
        h += mpmath.pi / 4 * P(zm) if a == 0 and b == 0 else 0
        return h + (J(a, zm, b) + J(b, zm, a)) / 2

    def G(a, c):
        w = mpmath.sqrt(max(R * R - a * a - c * c, 0))
        return a * (c * w + (R * R - a * a) * mpmath.atan2(c, w)) / 4 + P(c) * mpmath.atan2(a, w) / 2 - J(a, c, w) / 2

    def V(a, b, c):
        args = [a, b, c]
        for i in range(3):
            if args[i] < 0:
                zero, mirrored = list(args), list(args)
                zero[i], mirrored[i] = mpmath.mpf(0), -args[i]
                return 2 * V(*zero) - V(*mirrored)
        if a * a + b * b + c * c >= R * R:
            return mpmath.mpf(0)
        return H(a, b) + G(a, c) + G(b, c) - mpmath.pi / 4 * P(c) - a * b * c

    total = mpmath.mpf(0)
    for corner in range(8):
        arg, sign = [], 1
        for q in range(3):
            upper = (corner >> q) & 1
            low = mpmath.mpf(lo[q]) - mpmath.mpf(center[q])
            high = low + 1
            arg.append(-(low if upper else high) if high <= 0 else (high if upper else low))
            sign = -sign if upper else sign
        total += sign * V(*arg)
    return float(total)


def points(rng):
    specials = [0.0, 1.0, -1.0, 0.5, -0.5, 1.5, -1.5, 1 / math.sqrt(2), -1 / math.sqrt(2)]
    for t in range(1500):
        r = float(10 ** rng.uniform(-2, 3))
        p = rng.uniform(-1.3, 1.3, 3)
        if t % 3 == 0:  # planes through the centre, tangent, outside, through the sphere
            for a in rng.choice(3, size=int(rng.integers(1, 4)), replace=False):
                p[a] = specials[int(rng.integers(len(specials)))]
        yield "random", tuple(p * r), r
    for x in specials:
        for y in specials:
            yield "grid", (x, y, 0.25), 1.0
    yield "on the sphere", (0.6, 0.8, 0.0), 1.0
    yield "corner on the sphere", (1 / math.sqrt(3),) * 3, 1.0


def voxelize_cpu(center, r, window):
    vox = voxelize_window(center, r, window, Backend="CPU")
    kernel = vox.GetOutput().GetFieldData().GetAbstractArray("cpu_kernel").GetValue(0)
    return vtk_to_numpy(vox.GetOutput().GetPointData().GetArray("density")).astype(float), kernel


def main():
    failures = 0
    rng = np.random.default_rng(16)
    worst = 0.0
    for name, p, r in points(rng):
        got, ref = W(*p, r), reference_w(p, r, rng)
        err = abs(got - ref) / r ** 3
        worst = max(worst, err)
        if not err <= TOLERANCE:
            failures += 1
            print("FAIL W %s p=%s r=%.4g: %.12g vs overlap %.12g" % (name, p, r, got, ref))
    print("W: max |W - overlap| / r^3 = %.3g" % worst)

    # Large spheres through the voxelizer: float32 centres as the voxelizer sees them.
    for r in (300.0, 1000.0):
        for trial in range(2):
            d = rng.normal(size=3)
            d /= np.linalg.norm(d)
            center = np.float32(rng.uniform(2.0, 3.0, 3) - r * d).astype(float)
            got, kernel = voxelize_cpu(tuple(center), r, (0, 0, 0, 5))
            sphere = overlap.Sphere(center, r)
            ref = []
            for k in range(5):
                for j in range(5):
                    for i in range(5):
                        lo = np.array([i, j, k], float)
                        nearest = np.clip(center, lo, lo + 1) - center
                        farthest = np.maximum(np.abs(center - lo), np.abs(center - lo - 1))
                        if nearest @ nearest >= r * r:
                            ref.append(0.0)
                        elif farthest @ farthest <= r * r:
                            ref.append(1.0)
                        elif r > 500:
                            ref.append(precise_coverage(center, r, lo))
                        else:
                            c = [lo + o for o in ([0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0],
                                                  [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1])]
                            ref.append(overlap.overlap_volume(sphere, overlap.Hexahedron(np.array(c))))
            err = float(np.max(np.abs(got - np.array(ref))))
            partial = int(np.sum((np.array(ref) > 0) & (np.array(ref) < 1)))
            print("r/h = %g: %d partial voxels, max |coverage - overlap| = %.3g (%s)"
                  % (r, partial, err, kernel))
            if not (err <= TOLERANCE and kernel == "OctantTiles" and partial > 0):
                failures += 1
                print("FAIL r/h = %g" % r)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
