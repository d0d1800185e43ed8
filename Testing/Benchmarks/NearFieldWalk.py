"""How many spheres the ConeTraced near field's walk visits per surface point, against those it
needs (centres within L + r of the point, not below its tangent plane by more than r): a CPU
replica of the walk's loops in Rendering/glsl/ParticleAOConeTracedEstimatorNearField.glsl (the hash
grid's cells of 2 r_max, the box of the half ball, each row cut to the ball, and, second column,
to the centres that may reach above the plane), on random surface points of random particles
(points inside another particle skipped). Prints a table of medians and means.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \\
        Testing/Benchmarks/NearFieldWalk.py [--data Data/1tii.pdb] [--lengths 2,2.5,3] [--points 1000]
"""
import argparse
import os
import sys
from collections import defaultdict

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from benchlib.scenes import ReadPolyData  # noqa: E402  (through the project's readers)


def row_count(grid, y, z, x0, x1):
    return sum(len(grid.get((x, y, z), ())) for x in range(x0, x1 + 1)) if x0 <= x1 else 0


def walk(grid, dims, cell, rmax, reach, p, n):
    """(visited with the ball's rows, visited with the rows also cut by the plane, the rows of the
    latter that hold any cells: the walk's per-row cost)."""
    rim = reach * np.sqrt(np.maximum(0.0, 1.0 - n * n))
    up = n > 0
    lo = p - np.where(up, rim, reach) - rmax * np.maximum(n, 0)
    hi = p + np.where(up, reach, rim) + rmax * np.maximum(-n, 0)
    c0 = np.maximum(np.floor(lo / cell).astype(int), 0)
    c1 = np.minimum(np.floor(hi / cell).astype(int), dims - 1)
    ball = plane = rows = 0
    for z in range(c0[2], c1[2] + 1):
        dz = max(z * cell - p[2], p[2] - (z + 1) * cell, 0.0)
        for y in range(c0[1], c1[1] + 1):
            dy = max(y * cell - p[1], p[1] - (y + 1) * cell, 0.0)
            d2 = dy * dy + dz * dz
            if d2 > reach * reach:
                continue
            e = np.sqrt(reach * reach - d2)
            xlo, xhi = p[0] - e, p[0] + e
            ball += row_count(grid, y, z, max(c0[0], int(np.floor(xlo / cell))),
                              min(c1[0], int(np.floor(xhi / cell))))
            g = (rmax + n[1] * (((y + 1) if n[1] > 0 else y) * cell - p[1]) +
                 n[2] * (((z + 1) if n[2] > 0 else z) * cell - p[2]))
            if abs(n[0]) > 1e-3:
                bound = p[0] - g / n[0]
                xlo, xhi = (max(xlo, bound), xhi) if n[0] > 0 else (xlo, min(xhi, bound))
            elif g < 0:
                continue
            x0, x1 = max(c0[0], int(np.floor(xlo / cell))), min(c1[0], int(np.floor(xhi / cell)))
            plane += row_count(grid, y, z, x0, x1)
            rows += x0 <= x1
    return ball, plane, rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", default=os.path.join(os.path.dirname(__file__), "..", "..", "Data", "1tii.pdb"))
    ap.add_argument("--lengths", default="2,2.5,3", help="near-field lengths in largest radii")
    ap.add_argument("--points", type=int, default=1000)
    ap.add_argument("--cell", type=float, default=2.0,
                    help="the grid's cell edge in largest radii (the hash grid's: 2; smaller: what a grid "
                         "for the near field alone would visit)")
    a = ap.parse_args()
    poly = ReadPolyData(a.data)
    centres = vtk_to_numpy(poly.GetPoints().GetData()).astype(float)
    radii = vtk_to_numpy(poly.GetPointData().GetArray("radius")).astype(float)
    rmax = float(radii.max())
    cell = a.cell * rmax
    q = centres - (centres.min(0) - rmax)
    dims = np.floor(q.max(0) / cell).astype(int) + 1
    grid = defaultdict(list)
    for i, c in enumerate(map(tuple, np.floor(q / cell).astype(int))):
        grid[c].append(i)
    print(f"# {os.path.basename(a.data)}: {len(q)} particles, r_max {rmax:.3g}, cells of {cell:.3g} ({a.cell:g} r_max), "
          f"{a.points} random surface points")
    print("| L (largest radii) | visited (ball rows) | visited (rows cut by the plane) | rows | needed | visited / needed |")
    print("|---:|---:|---:|---:|---:|---:|")
    for length in (float(v) for v in a.lengths.split(",")):
        near = length * rmax
        rng = np.random.default_rng(1)
        ball, plane, rows, need = [], [], [], []
        while len(need) < a.points:
            i = rng.integers(len(q))
            n = rng.normal(size=3)
            n /= np.linalg.norm(n)
            p = q[i] + radii[i] * n
            if np.any(np.linalg.norm(q - p, axis=1) < radii - 1e-6):
                continue
            b, c, w = walk(grid, dims, cell, rmax, near + rmax, p, n)
            oc = p - q
            ok = (np.linalg.norm(oc, axis=1) <= near + radii) & (oc @ n <= radii)
            ok[i] = False
            ball.append(b)
            plane.append(c)
            rows.append(w)
            need.append(int(ok.sum()))
        print(f"| {length:g} | {np.median(ball):.0f} | {np.median(plane):.0f} | {np.median(rows):.0f} | {np.median(need):.0f} | "
              f"{np.mean(plane) / np.mean(need):.2f} |")


if __name__ == "__main__":
    main()
