"""`/usr/bin/python3 -m particleao`: render (each AO mode), voxelize to .vdb and .vti, bench,
--help, and clear errors (exit code 2, a message naming the problem) for unknown formats, bad
options and outputs. Rendering needs the X display the test runs under (Xvfb)."""
import os
import subprocess
import sys
import tempfile

data = os.environ["PARTICLEAO_DATA"]
tmp = tempfile.mkdtemp()


def run(*args):
    p = subprocess.run([sys.executable, "-m", "particleao", *args], capture_output=True, text=True)
    print("$ particleao", " ".join(args), "->", p.returncode)
    print(p.stdout.strip()[-400:])
    print(p.stderr.strip()[-300:])
    return p


failures = 0
p = run("--help")
failures += p.returncode != 0 or "voxelize" not in p.stdout
p = run("voxelize", "--help")
failures += p.returncode != 0 or "--resolution" not in p.stdout

vdb = os.path.join(tmp, "il2.vdb")
p = run("voxelize", os.path.join(data, "il2.pdb"), "-o", vdb, "--resolution", "32")
failures += p.returncode != 0 or not os.path.getsize(vdb) > 0
vti = os.path.join(tmp, "drum.vti")
p = run("voxelize", os.path.join(data, "drum.lammpstrj"), "-o", vti, "--time", "5000",
        "--method", "gather", "--resolution", "24")
failures += p.returncode != 0 or "Gather" not in p.stdout
import vtk  # noqa: E402
r = vtk.vtkXMLImageDataReader()
r.SetFileName(vti)
r.Update()
failures += max(r.GetOutput().GetDimensions()) != 24
failures += r.GetOutput().GetPointData().GetArray("density") is None

# render: each AO mode writes a PNG; AO darkens the particles (mean grey of the pixels that are
# not white: A = 1 and the white background look alike, so this is only a coarse check; the
# numbers are tested in TestAOMapper.py).
means = {}
for ao in ("none", "cone", "ray"):
    png = os.path.join(tmp, "il2-%s.png" % ao)
    p = run("render", os.path.join(data, "il2.pdb"), "-o", png, "--ao", ao, "--size", "160",
            "--rays", "16", "--ao-only" if ao != "none" else "--color-by=bfactor")
    failures += p.returncode != 0 or not os.path.isfile(png)
    if os.path.isfile(png):
        img = vtk.vtkPNGReader()
        img.SetFileName(png)
        img.Update()
        from vtkmodules.util.numpy_support import vtk_to_numpy
        rgb = vtk_to_numpy(img.GetOutput().GetPointData().GetScalars())[:, :3].astype(float)
        covered = rgb[rgb.sum(axis=1) < 3 * 254]
        means[ao] = covered.mean() / 255 if len(covered) else 1.0
        failures += len(covered) < 2000
print("mean grey of covered pixels:", means)
failures += not (means.get("cone", 1) < 0.9 and means.get("ray", 1) < 0.9)
for args, says in ((("render", os.path.join(data, "il2.pdb"), "-o", os.path.join(tmp, "x.jpg")), "must be a .png"),
                   (("render", os.path.join(data, "il2.pdb"), "-o", os.path.join(tmp, "x.png"), "--cones", "40"), "between 1 and 32"),
                   (("render", os.path.join(data, "il2.pdb"), "-o", os.path.join(tmp, "x.png"), "--color-by", "mass"), "no point array 'mass'"),
                   (("render", os.path.join(data, "il2.pdb"), "-o", os.path.join(tmp, "x.png"), "--ao", "ssao"), "invalid choice")):
    p = run(*args)
    failures += p.returncode != 2 or says not in p.stderr or "Traceback" in p.stderr
env = dict(os.environ)
env.pop("DISPLAY", None)
p = subprocess.run([sys.executable, "-m", "particleao", "render", os.path.join(data, "il2.pdb"), "-o",
                    os.path.join(tmp, "x.png")], capture_output=True, text=True, env=env)
print("without DISPLAY:", p.returncode, p.stderr.strip())
failures += p.returncode != 2 or "xvfb-run" not in p.stderr

p = run("bench", os.path.join(data, "il2.pdb"), "--resolution", "16", "--runs", "1")
failures += p.returncode != 0 or "| CPU/Gather |" not in p.stdout or "max error" not in p.stdout
rows = [l for l in p.stdout.splitlines() if l.startswith("| GPU/") or l.startswith("| CPU/")]
failures += not rows or any(float(r.rstrip(" |").split("|")[-1]) > 1e-5 for r in rows)

for args, says in ((("voxelize", os.path.join(data, "SOURCES.md"), "-o", vti), "cannot tell the format"),
                   (("voxelize", os.path.join(data, "il2.pdb"), "-o", os.path.join(tmp, "x.png")), "must end in .vdb"),
                   (("voxelize", os.path.join(tmp, "missing.pdb"), "-o", vti), "no such file"),
                   (("voxelize", os.path.join(data, "il2.pdb"), "-o", vti, "--method", "magic"), "invalid choice"),
                   (("voxelize", os.path.join(data, "il2.pdb"), "-o", vti, "--resolution", "0"), "at least 1")):
    p = run(*args)
    failures += p.returncode != 2 or says not in p.stderr or "Traceback" in p.stderr

# A broken file: the reader's line-numbered error, exit 2.
broken = os.path.join(tmp, "broken.pdb")
with open(os.path.join(data, "il2.pdb")) as f:
    lines = f.readlines()
lines[40] = lines[40][:30] + "abcdefgh" + lines[40][38:]
with open(broken, "w") as f:
    f.writelines(lines)
p = run("voxelize", broken, "-o", vti)
failures += p.returncode != 2 or ":41" not in p.stderr
print("failures:", failures)
sys.exit(1 if failures else 0)
