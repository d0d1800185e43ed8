"""ConeTraced inside closed shells one sphere thick, against the truth A = 0: a sphere of radius 1
at the centre of a shell of overlapping spheres of radius 0.8 (a Fibonacci lattice, the spacing
of TestAOMapper.py's closed case: 600 spheres at radius 6), AO radius = the shell's radius + 2.
For each shell radius, the largest A over 3 points on the central sphere (towards the camera and
36 degrees off it, up and sideways) and 4 cameras inside the shell (VTK's default direction and
3 turned ones with roll), for the mapper's defaults and for the cones alone (NearFieldRays 0).

    PYTHONPATH=build/lib/python3/dist-packages Utilities/with-xvfb.sh /usr/bin/python3 \\
        Testing/Benchmarks/BenchmarkClosedShell.py [--radii 5,6,7,8,10,12]
"""
import argparse
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(HERE, "..", "Python"))
from TestAOMapper import View, spheres  # noqa: E402


def shell_scene(radius):
    """The central sphere and the shell of `radius` at the closed case's spacing."""
    n = int(round(600 * (radius / 6.0) ** 2))
    i = np.arange(n) + 0.5
    phi = np.arccos(1 - 2 * i / n)
    theta = math.pi * (1 + 5**0.5) * i
    shell = radius * np.column_stack([np.cos(theta) * np.sin(phi), np.sin(theta) * np.sin(phi), np.cos(phi)])
    return np.vstack([[0, 0, 0], shell]), np.concatenate([[1.0], np.full(n, 0.8)]), n


def cameras():
    rng = np.random.default_rng(5)
    views = [(np.array([0.0, 0.0, 1.0]), np.array([0.0, 1.0, 0.0]))]
    for _ in range(3):
        d = rng.normal(size=3)
        d /= np.linalg.norm(d)
        up = rng.normal(size=3)
        up -= d * d.dot(up)
        views.append((d, up / np.linalg.norm(up)))
    return views


def worst_inside(v):
    worst = 0.0
    for d, up in cameras():
        v.camera.SetPosition(*(3.5 * d))
        v.camera.SetFocalPoint(0, 0, 0)
        v.camera.SetViewUp(*up)
        v.camera.SetViewAngle(60)
        v.camera.SetClippingRange(0.1, 40)
        A = v.render_ao("ConeTraced")
        for p in (d, d + 0.6 * up, d - 0.6 * np.cross(d, up)):
            worst = max(worst, v.around(A, list(p / np.linalg.norm(p)), 1))
    return worst


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--radii", default="5,6,7,8,10,12")
    args = parser.parse_args()
    print("| shell radius | spheres | AO radius | A inside, defaults | A inside, cones alone |")
    print("|---:|---:|---:|---:|---:|")
    for radius in (float(r) for r in args.radii.split(",")):
        centres, radii, n = shell_scene(radius)
        row = []
        for near_rays in (None, 0):
            v = View(spheres(centres, radii), size=(120, 120))
            v.mapper.SetAORadius(radius + 2.0)
            if near_rays is not None:
                v.mapper.SetNearFieldRays(near_rays)
            row.append(worst_inside(v))
        print(f"| {radius:g} | {n} | {radius + 2.0:g} | {row[0]:.4f} | {row[1]:.4f} |")


if __name__ == "__main__":
    main()
