"""Exact coverage against the PyPI package `overlap` (Strobl et al.: exact sphere-hexahedron
volumes), through the whole voxelizer on both backends: every voxel of a grid of unit voxels
(fixed bounds, h = 1) must hold |sphere ∩ voxel| within 1e-5. Random spheres with r/h from 0.01
to 100 (log-uniform), and the degenerate placements: centres on voxel centres, faces, edges and
corners, tangent faces from inside and outside, r = 1/2, sqrt(2)/2, sqrt(3)/2, 1.
Large spheres are cut by the bounds (a 6^3 window on their surface), as user bounds allow."""
import math
import sys

import numpy as np
import overlap
from vtk.util.numpy_support import vtk_to_numpy

from particleao_testing import voxelize_window  # (Testing/Python)

TOLERANCE = 1e-5


def reference(center, r, window):
    """|sphere ∩ voxel| for every unit voxel of the window (x0, y0, z0, n), x fastest.

    Voxels the ball only touches (nearest point at distance >= r) hold exactly 0, and voxels
    inside the ball exactly 1: decided geometrically, without `overlap`, because overlap 0.2.0
    returns wrong values for some exact tangencies (e.g. -1.309 for a ball of radius sqrt(2)/2
    centred on a face, for the voxel it touches along an edge)."""
    x0, y0, z0, n = window
    # The voxelizer works on float32 centres and radii: give `overlap` the same inputs. (At the
    # exactly degenerate double inputs, e.g. r = sqrt(2)/2 centred on a face, overlap 0.2.0 also
    # returns negative volumes for voxels the ball crosses along an edge.)
    c = np.array(center, dtype=np.float32).astype(float)
    r = float(np.float32(r))
    sphere = overlap.Sphere(c, r)
    out = np.zeros((n, n, n))
    for k in range(n):
        for j in range(n):
            for i in range(n):
                lo = np.array([x0 + i, y0 + j, z0 + k], dtype=float)
                nearest = np.clip(c, lo, lo + 1) - c
                farthest = np.maximum(np.abs(c - lo), np.abs(c - lo - 1))
                if nearest @ nearest >= r * r * (1 - 1e-12):  # touching, up to rounding
                    continue
                if farthest @ farthest <= r * r:
                    out[k, j, i] = 1.0
                    continue
                corners = np.array([lo + [0, 0, 0], lo + [1, 0, 0], lo + [1, 1, 0], lo + [0, 1, 0],
                                    lo + [0, 0, 1], lo + [1, 0, 1], lo + [1, 1, 1], lo + [0, 1, 1]])
                out[k, j, i] = overlap.overlap_volume(sphere, overlap.Hexahedron(corners))
    return out.ravel()


def voxelize(center, r, window, backend, method):
    vox = voxelize_window(center, r, window, Backend=backend, Method=method)
    return vtk_to_numpy(vox.GetOutput().GetPointData().GetArray("density")).astype(float)


def cases():
    rng = np.random.default_rng(5)
    yield "centre r=0.5", (2.5, 2.5, 2.5), 0.5
    for r in (0.5, math.sqrt(2) / 2, math.sqrt(3) / 2, 1.0):
        yield "corner r=%.4f" % r, (2.0, 2.0, 2.0), r
        yield "edge r=%.4f" % r, (2.0, 2.0, 2.5), r
        yield "face r=%.4f" % r, (2.0, 2.5, 2.5), r
    for r in (0.3, 1.0, 1.7):
        yield "tangent inside r=%.1f" % r, (1.0 + r, 2.5, 2.5), r      # touches x = 1 from x > 1
        yield "tangent outside r=%.1f" % r, (1.0 - r, 2.5, 2.5), r     # touches x = 1 from x < 1
    yield "r=0.01 on a corner", (2.0, 2.0, 2.0), 0.01
    yield "r=0.01 on a face", (2.0, 2.5, 2.5), 0.01
    for t in range(14):
        r = float(10 ** rng.uniform(-2, 2))
        if r <= 2.0:
            yield "random r=%.3g" % r, tuple(rng.uniform(1.0, 4.0, 3)), r
        else:
            # A 6^3 window (0..6) across the sphere's surface: centre set back by r along a
            # random direction from a point inside the window.
            d = rng.normal(size=3)
            d /= np.linalg.norm(d)
            on_surface = rng.uniform(2.0, 4.0, 3)
            yield "random r=%.3g (cut by the bounds)" % r, tuple(on_surface - r * d), r


def main():
    worst = {}
    failures = 0
    for name, center, r in cases():
        window = (0, 0, 0, 6)
        ref = reference(center, r, window)
        for backend in ("GPU", "CPU"):
            for method in (("Gather", "Scatter") if backend == "GPU" else ("Gather",)):
                got = voxelize(center, r, window, backend, method)
                err = float(np.max(np.abs(got - np.minimum(ref, 1.0))))
                inside = all(0.0 <= center[a] - r and center[a] + r <= window[3] for a in range(3))
                if inside:  # independent of overlap: the voxels partition the ball
                    err = max(err, abs(got.sum() - 4.0 / 3.0 * math.pi * r ** 3) / max(1.0, r ** 3))
                key = backend + "/" + method
                worst[key] = max(worst.get(key, 0.0), err)
                if err > TOLERANCE:
                    failures += 1
                    print("FAIL %-40s %s: max |error| %.3g" % (name, key, err))
    for key, err in worst.items():
        print("%-14s max |exact - overlap| over all cases: %.3g (tolerance %g)" % (key, err, TOLERANCE))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
