"""`/usr/bin/python3 -m particleao`: voxelize to .vdb and .vti, bench, --help, and clear errors
(exit code 2, a message naming the problem) for unknown formats, bad options and outputs."""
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

p = run("bench", os.path.join(data, "il2.pdb"), "--resolution", "16", "--runs", "1")
failures += p.returncode != 0 or "| CPU/Gather |" not in p.stdout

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
