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
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(HERE, "..", "Python"))
from TestAOMapper import View, closed_shell, spheres, worst_inside_shell  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--radii", default="5,6,7,8,10,12")
    args = parser.parse_args()
    print("| shell radius | spheres | AO radius | A inside, defaults | A inside, cones alone |")
    print("|---:|---:|---:|---:|---:|")
    for radius in (float(r) for r in args.radii.split(",")):
        centres, radii = closed_shell(radius)
        n = len(radii) - 1
        row = []
        for near_rays in (None, 0):
            v = View(spheres(centres, radii), size=(120, 120))
            v.mapper.SetAORadius(radius + 2.0)
            if near_rays is not None:
                v.mapper.SetNearFieldRays(near_rays)
            row.append(worst_inside_shell(v, "ConeTraced", checked=False))
        print(f"| {radius:g} | {n} | {radius + 2.0:g} | {row[0]:.4f} | {row[1]:.4f} |")


if __name__ == "__main__":
    main()
