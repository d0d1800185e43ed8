"""`python3 -m particleao render|voxelize FILE [TRAJECTORY]` with --frames a:b[:step] and --time:
one output per frame through the -o pattern, the first non-empty step of a LAMMPS pour when no
step is asked for, and errors (exit code 2) that list the file's times for an empty or
out-of-range step. Data: Data/drum.lammpstrj (first frame empty), Data/adk_oplsaa.gro + .xtc,
Data/4x8u.pdbx. Rendering needs the X display the test runs under (Xvfb)."""
import os
import shutil
import subprocess
import sys
import tempfile

import vtk
from vtk.util.numpy_support import vtk_to_numpy

from particleao_testing import FAILURES, check  # (Testing/Python)

DATA = os.environ["PARTICLEAO_DATA"]
TMP = tempfile.mkdtemp(prefix="particleao_cli_frames_")


def run(*args):
    p = subprocess.run([sys.executable, "-m", "particleao", *args], capture_output=True, text=True)
    print("$ particleao", " ".join(args), "->", p.returncode)
    print("  " + p.stdout.strip()[-600:].replace("\n", "\n  "))
    err = "\n".join(l for l in p.stderr.splitlines() if "xdrlib" not in l)
    print("  " + err.strip()[-400:].replace("\n", "\n  "))
    return p


def tmp(name):
    return os.path.join(TMP, name)


def density(path):
    r = vtk.vtkXMLImageDataReader()
    r.SetFileName(path)
    r.Update()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetArray("density"))


try:
    # Data copies: MDAnalysis writes its XTC index beside the trajectory.
    for name in ("adk_oplsaa.gro", "adk_oplsaa.xtc", "drum.lammpstrj"):
        shutil.copy(os.path.join(DATA, name), TMP)
    drum, gro, xtc = tmp("drum.lammpstrj"), tmp("adk_oplsaa.gro"), tmp("adk_oplsaa.xtc")

    # A LAMMPS pour: the first step is empty.
    p = run("render", drum, "-o", tmp("drum.png"), "--size", "64")
    check(p.returncode == 0 and os.path.isfile(tmp("drum.png")), "pour, no --time: rendered")
    check("frame 0 (t = 0) has no particles; using frame 1 (t = 2500)" in p.stderr and "t=2500: 4000 particles" in p.stdout,
          "pour, no --time: says it uses frame 1 (t = 2500), 4000 particles")
    p = run("render", drum, "-o", tmp("drum0.png"), "--size", "64", "--time", "0")
    check(p.returncode == 2 and "has no particles" in p.stderr and "0, 2500, 5000" in p.stderr
          and not os.path.exists(tmp("drum0.png")), "--time 0 (empty step): error listing the times")
    p = run("voxelize", drum, "-o", tmp("d.vti"), "--time", "99999")
    check(p.returncode == 2 and "outside the times" in p.stderr and "0, 2500, 5000" in p.stderr,
          "--time 99999: out of range, error listing the times")
    p = run("render", drum, "-o", tmp("drum_%d.png"), "--size", "64", "--frames", "1:")
    check(p.returncode == 0 and sorted(f for f in os.listdir(TMP) if f.startswith("drum_")) == ["drum_1.png", "drum_2.png"],
          "render --frames 1: -> drum_1.png, drum_2.png")
    check("[1/2]" in p.stdout and "[2/2]" in p.stdout, "one numbered line per frame")

    # Topology + trajectory through MDAnalysis: --frames 2:8:3 = frames 2 and 5.
    p = run("voxelize", gro, xtc, "-o", tmp("adk_%04d.vti"), "--frames", "2:8:3", "--resolution", "16")
    made = sorted(f for f in os.listdir(TMP) if f.startswith("adk_0"))
    check(p.returncode == 0 and made == ["adk_0002.vti", "adk_0005.vti"], "voxelize --frames 2:8:3 -> %s" % made)
    check("t=200: 47681 particles" in p.stdout and "t=500: 47681 particles" in p.stdout, "frames 2 and 5: t = 200, 500")
    if len(made) == 2:
        a, b = density(tmp(made[0])), density(tmp(made[1]))
        check(a.shape != b.shape or abs(a - b).max() > 0, "the two frames' densities differ")
        # Frame 5 of the sequence is frame 5 on its own (--time 500).
        run("voxelize", gro, xtc, "-o", tmp("alone5.vti"), "--time", "500", "--resolution", "16")
        alone = density(tmp("alone5.vti"))
        # On a GPU, Auto picks a scatter here (atomic float adds: the sum's last bits depend on
        # the order the GPU runs them in), so the same frame agrees to the scatters' 1e-5, not
        # bits (on a software GL Auto runs the CPU, whose bits agree).
        worst = float(abs(alone - b).max()) if alone.shape == b.shape else float("inf")
        check(worst <= 1e-5, f"adk_0005.vti = the --time 500 output within 1e-5 (max {worst:.1e})")
    # The trajectory alone (its topology beside it), a time between frames: the frame before.
    p = run("voxelize", xtc, "-o", tmp("adk_t.vti"), "--time", "350", "--resolution", "16")
    check(p.returncode == 0 and "t=300: 47681 particles" in p.stdout, "adk_oplsaa.xtc --time 350: frame at t = 300")
    p = run("voxelize", gro, xtc, "-o", tmp("x_%d.vti"), "--frames", "20:30")
    check(p.returncode == 2 and "selects none of the 10 frame(s)" in p.stderr and "0, 100, 200" in p.stderr,
          "--frames 20:30 of 10 frames: error listing the times")
    p = run("voxelize", gro, xtc, "-o", tmp("nopattern.vti"), "--frames", "0:2")
    check(p.returncode == 2 and "need a pattern in -o" in p.stderr, "several frames, -o without a pattern: error")
    p = run("voxelize", gro, xtc, "-o", tmp("both.vti"), "--frames", "0:2", "--time", "0")
    check(p.returncode == 2 and "not both" in p.stderr, "--frames and --time: error")
    p = run("voxelize", gro, os.path.join(DATA, "adk_open.pqr"), "-o", tmp("bad.vti"))
    check(p.returncode == 2 and "adk_open.pqr" in p.stderr and "adk_oplsaa.gro" in p.stderr,
          "a trajectory that does not fit: error naming both files")

    # mmCIF by extension.
    p = run("render", os.path.join(DATA, "4x8u.pdbx"), "-o", tmp("cif.png"), "--size", "64")
    check(p.returncode == 0 and "60 particles" in p.stdout, "render 4x8u.pdbx: 60 particles")
finally:
    shutil.rmtree(TMP, ignore_errors=True)

print("failures:", len(FAILURES))
sys.exit(1 if FAILURES else 0)
