"""ParticleAO's particle readers on the bundled real files and on broken copies of them.
Usage: TestReaders.py <case>   (cases: see CASES below; each is its own ctest entry Reader.<case>)

Good files are checked against facts taken from the files themselves by plain Python (record
counts, header counts, coordinates, radius and charge columns, the number of frames), plus one
vertex cell per point. Broken copies (truncated, a non-numeric coordinate, a wrong column count,
a missing section, ...) are written to a temporary directory; each must give exactly one error,
observed (so nothing is printed), naming "<file>:<line>:" of the broken line, and an empty output.
"""
import bz2
import gzip
import os
import shutil
import sys
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import particleao
from particleao_testing import (FAILURES, check, observe, point_array, point_coords,  # noqa: E402
                                read_particles, run_case)  # (Testing/Python)

DATA = os.environ.get("PARTICLEAO_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))
TMP = tempfile.mkdtemp(prefix="particleao_readers_")
# Bondi radii (Å) as in Data/SOURCES.md, plus the ones of the header's table that occur here.
BONDI = {"H": 1.20, "C": 1.70, "N": 1.55, "O": 1.52, "S": 1.80, "P": 1.80, "NA": 2.27}
STEPS = vtk.vtkStreamingDemandDrivenPipeline.TIME_STEPS()

failures = FAILURES  # check() (particleao_testing) records there


def data(name):
    return os.path.join(DATA, name)


def lines_of(path):
    with open(path) as f:
        return f.read().splitlines()


def write(name, lines):
    path = os.path.join(TMP, name)
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def check_good(label, reader, poly, log, count):
    """The common facts of a good read: no messages, `count` points (double) each with a vertex."""
    check(not log["errors"] and not log["warnings"],
          "%s: no errors or warnings (%s)" % (label, (log["errors"] + log["warnings"])[:1]))
    check(poly.GetNumberOfPoints() == count,
          "%s: %d points, expected %d" % (label, poly.GetNumberOfPoints(), count))
    check(poly.GetNumberOfVerts() == count and poly.GetVerts().GetNumberOfConnectivityIds() == count,
          "%s: one vertex cell per point (%d verts)" % (label, poly.GetNumberOfVerts()))
    if count:
        check(poly.GetPoints().GetDataType() == vtk.VTK_DOUBLE, "%s: double points" % label)
        r = poly.GetPointData().GetArray("radius")
        check(r is not None and r.GetDataType() == vtk.VTK_DOUBLE and r.GetNumberOfComponents() == 1,
              "%s: 'radius' is a one-component double array" % label)
    check(reader.GetErrorCode() == 0, "%s: error code 0" % label)


def check_error(label, cls, path, line, words=(), reader=None, time=None):
    """One error naming path:line (and `words`), empty output, no crash."""
    reader, poly, log = read_particles(cls, path, reader=reader, time=time)
    message = " ".join(log["errors"])
    where = "%s:%d:" % (path, line)
    short = message.split("): ", 1)[-1].strip()
    check(len(log["errors"]) == 1 and where in message and all(w in message for w in words),
          "%s: error at line %d%s: %s" % (label, line, " with %s" % list(words) if words else "", short))
    check(poly.GetNumberOfPoints() == 0 and poly.GetNumberOfCells() == 0,
          "%s: empty output after the error" % label)
    check(reader.GetErrorCode() != 0, "%s: error code set (%d)" % (label, reader.GetErrorCode()))
    return reader


# ---------------------------------------------------------------------------------------- PDB

def pdb_records(path):
    """ATOM/HETATM lines of the first model, parsed by fixed columns."""
    out = []
    for line in lines_of(path):
        rec = line[:6].strip()
        if rec in ("END", "ENDMDL"):
            break
        if rec in ("ATOM", "HETATM"):
            out.append(line)
    return out


def check_pdb(name, expected_count):
    path = data(name)
    recs = pdb_records(path)
    check(len(recs) == expected_count, "%s: %d ATOM/HETATM records (SOURCES.md: %d)"
          % (name, len(recs), expected_count))
    reader, poly, log = read_particles("vtkParticlePDBReader", path)
    check_good(name, reader, poly, log, len(recs))
    xyz = np.array([[float(l[30:38]), float(l[38:46]), float(l[46:54])] for l in recs])
    check(np.array_equal(point_coords(poly), xyz), "%s: coordinates equal columns 31-54" % name)
    elements = [l[76:78].strip().upper() for l in recs]
    want = np.array([BONDI.get(e, 1.70) for e in elements])
    check(np.array_equal(point_array(poly, "radius"), want), "%s: radius = Bondi radius of the element column (%s)"
          % (name, sorted(set(elements))))
    het = sum(l.startswith("HETATM") for l in recs)
    check(int(point_array(poly, "ishetatm").sum()) == het, "%s: %d HETATM flagged" % (name, het))
    check(point_array(poly, "atom_name")[0] == recs[0][12:16].strip(), "%s: atom_name" % name)
    return reader, poly


def case_pdb_il2():
    check_pdb("il2.pdb", 2084)


def case_pdb_rho():
    _, poly = check_pdb("rho.pdb", 51983)
    na = point_array(poly, "element") == 11
    check(na.sum() == 57 and np.all(point_array(poly, "radius")[na] == 2.27), "rho.pdb: 57 Na with r = 2.27 Å")
    cell = poly.GetFieldData().GetArray("cell")
    check(cell is not None and abs(cell.GetValue(0) - 76.675) < 1e-9, "rho.pdb: CRYST1 cell a = 76.675")


def case_pdb_1tii():
    check_pdb("1tii.pdb", 5684)


def case_vtk_pdb_reader():
    """The evidence for writing our own: vtkPDBReader drops hydrogens and makes no vertices."""
    for name in ("il2.pdb", "rho.pdb"):
        recs = pdb_records(data(name))
        hydrogens = sum(l[76:78].strip() == "H" for l in recs)
        vtk_reader = vtk.vtkPDBReader()
        vtk_reader.SetFileName(data(name))
        vtk_reader.Update()
        theirs = vtk_reader.GetOutput()
        check(theirs.GetNumberOfPoints() == len(recs) - hydrogens,
              "%s: vtkPDBReader reads %d = %d records - %d hydrogens"
              % (name, theirs.GetNumberOfPoints(), len(recs), hydrogens))
        check(theirs.GetNumberOfVerts() == 0, "%s: vtkPDBReader makes no vertex cells" % name)
        check(theirs.GetPointData().GetArray("radius").GetNumberOfComponents() == 3,
              "%s: vtkPDBReader's radius has 3 components" % name)
        _, ours, _ = read_particles("vtkParticlePDBReader", data(name))
        heavy = point_array(ours, "element") != 1
        check(np.allclose(point_coords(ours)[heavy], point_coords(theirs), atol=1e-4),
              "%s: our non-hydrogen atoms are vtkPDBReader's atoms, in order" % name)


def case_pdb_models():
    """Only the first MODEL is read; elements from atom names when there is no element column."""
    recs = pdb_records(data("il2.pdb"))
    first, second = recs[:100], recs[100:150]
    path = write("models.pdb", ["MODEL        1"] + first + ["ENDMDL", "MODEL        2"] + second +
                 ["ENDMDL", "END"])
    reader, poly, log = read_particles("vtkParticlePDBReader", path)
    check_good("two models", reader, poly, log, 100)
    # The element column cut off: the atom names (columns 13-16) give the same elements.
    cut = write("noelement.pdb", [l[:66] for l in recs])
    reader, poly, log = read_particles("vtkParticlePDBReader", cut)
    check_good("no element column", reader, poly, log, len(recs))
    guessed = point_array(poly, "element")
    table = {"H": 1, "C": 6, "N": 7, "O": 8, "S": 16}
    truth = np.array([table[l[76:78].strip()] for l in recs])
    check(np.array_equal(guessed, truth), "no element column: atom names give the element column's "
          "elements for all %d atoms (%d differ)" % (len(recs), int((guessed != truth).sum())))
    # Ions in the name rule: a calcium named as its residue, a C-alpha carbon.
    ion = write("ion.pdb", [
        "HETATM    1 CA    CA A   1       1.000   2.000   3.000  1.00  0.00",
        "ATOM      2  CA  GLY A   2       4.000   5.000   6.000  1.00  0.00",
        "HETATM    3 FE   HEM A   3       7.000   8.000   9.000  1.00  0.00",
        "ATOM      4 HG21 THR A   4       1.000   1.000   1.000  1.00  0.00"])
    _, poly, _ = read_particles("vtkParticlePDBReader", ion)
    check(list(point_array(poly, "element")) == [20, 6, 26, 1],
          "atom names: CA/CA calcium, ' CA ' carbon, 'FE  ' iron, 'HG21' hydrogen (%s)"
          % list(point_array(poly, "element")))


# ---------------------------------------------------------------------------------------- PQR

def case_pqr_adk():
    path = data("adk_open.pqr")
    recs = [l.split() for l in lines_of(path) if l.startswith(("ATOM", "HETATM"))]
    reader, poly, log = read_particles("vtkParticlePQRReader", path)
    check_good("adk_open.pqr", reader, poly, log, 3341)
    check(len(recs) == 3341, "adk_open.pqr: 3,341 ATOM records")
    check(np.array_equal(point_array(poly, "radius"), np.array([float(t[-1]) for t in recs])),
          "adk_open.pqr: radius = the last column")
    charge = point_array(poly, "charge")
    check(np.array_equal(charge, np.array([float(t[-2]) for t in recs])),
          "adk_open.pqr: charge = the column before it")
    total = [l for l in lines_of(path) if "Total charge" in l][0]
    check(abs(charge.sum() - float(total.split(":")[1].split()[0])) < 1e-6,
          "adk_open.pqr: charges sum to the header's '%s' (%.4f)" % (total[11:].strip(), charge.sum()))
    xyz = np.array([[float(v) for v in t[-5:-2]] for t in recs])
    check(np.array_equal(point_coords(poly), xyz), "adk_open.pqr: coordinates")
    b = poly.GetBounds()
    check(np.allclose(b, [xyz[:, 0].min(), xyz[:, 0].max(), xyz[:, 1].min(), xyz[:, 1].max(),
                          xyz[:, 2].min(), xyz[:, 2].max()]), "adk_open.pqr: bounds %s" % (b,))


# ---------------------------------------------------------------------------------------- GRO

def bigbox():
    path = os.path.join(TMP, "bigbox.gro")
    if not os.path.exists(path):
        with bz2.open(data("bigbox.gro.bz2"), "rb") as src, open(path, "wb") as dst:
            shutil.copyfileobj(src, dst)
    return path


def case_gro_bigbox():
    path = bigbox()
    lines = lines_of(path)
    n = int(lines[1])
    reader, poly, log = read_particles("vtkParticleGROReader", path)
    check_good("bigbox.gro", reader, poly, log, n)
    check(n == 132303, "bigbox.gro: line 2 says 132,303 atoms")
    atoms = lines[2:2 + n]
    xyz = np.array([[float(l[20:28]), float(l[28:36]), float(l[36:44])] for l in atoms])
    check(np.array_equal(point_coords(poly), xyz), "bigbox.gro: coordinates (nm) equal columns 21-44")
    names = np.array([l[10:15].strip()[0] for l in atoms])
    want = np.where(names == "O", 0.152, 0.120)
    check(np.allclose(point_array(poly, "radius"), want, rtol=0, atol=1e-12),
          "bigbox.gro: radius in nm: OW 0.152, HW 0.120 (%d O, %d H)"
          % ((names == "O").sum(), (names == "H").sum()))
    box = poly.GetFieldData().GetArray("box")
    check(box is not None and [box.GetValue(i) for i in range(3)] == [11.0, 11.0, 11.0],
          "bigbox.gro: box 11 nm")
    check(reader.GetNumberOfFrames() == 1 and not reader.GetOutputInformation(0).Has(STEPS),
          "bigbox.gro: one frame, no time steps")
    # The compressed original is refused with the command that decompresses it.
    check_error("bigbox.gro.bz2", "vtkParticleGROReader", data("bigbox.gro.bz2"), 1, ["bunzip2"])


def case_gro_frames():
    """Two frames with t= titles and velocities (GROMACS %8.3f/%8.4f) become two time steps."""
    atoms = lines_of(bigbox())[2:32]
    frame = lambda t, dx: ["water t= %g step= %d" % (t, int(t * 500)), " %d" % len(atoms)] + [
        "%s%8.3f%8.3f%8.3f%8.4f%8.4f%8.4f" % (l[:20], float(l[20:28]) + dx, float(l[28:36]),
                                              float(l[36:44]), 0.1, -0.2, 0.3) for l in atoms] + \
        ["   1.00000   1.00000   1.00000"]
    path = write("frames.gro", frame(0.0, 0.0) + frame(2.5, 1.0) + [""])
    reader, poly, log = read_particles("vtkParticleGROReader", path, time=2.5)
    check_good("frames.gro", reader, poly, log, 30)
    steps = reader.GetOutputInformation(0).Get(STEPS)
    check(steps == (0.0, 2.5), "frames.gro: time steps = the titles' t= (%s)" % (steps,))
    check(abs(point_coords(poly)[0, 0] - (float(atoms[0][20:28]) + 1.0)) < 1e-9 and reader.GetCurrentFrame() == 1,
          "frames.gro: t = 2.5 reads the second frame")
    v = point_array(poly, "velocity")
    check(v is not None and v.shape == (30, 3) and np.allclose(v[0], [0.1, -0.2, 0.3]),
          "frames.gro: velocities")


# ---------------------------------------------------------------------------------------- XYZ

def il2_as_xyz(records, comment="il2.pdb as XYZ"):
    return ["%d" % len(records), comment] + [
        "%-2s %s %s %s" % (l[76:78].strip(), l[30:38].strip(), l[38:46].strip(), l[46:54].strip())
        for l in records]


def case_xyz():
    recs = pdb_records(data("il2.pdb"))
    path = write("il2.xyz", il2_as_xyz(recs))
    reader, poly, log = read_particles("vtkParticleXYZReader", path)
    check_good("il2.xyz", reader, poly, log, 2084)
    _, pdb, _ = read_particles("vtkParticlePDBReader", data("il2.pdb"))
    check(np.array_equal(point_coords(poly), point_coords(pdb)) and np.array_equal(point_array(poly, "radius"), point_array(pdb, "radius"))
          and np.array_equal(point_array(poly, "element"), point_array(pdb, "element")),
          "il2.xyz: the PDB reader's points, radii and elements")
    # VTK's own XYZ reader (vtkMolecule output) agrees on the count.
    mol = vtk.vtkXYZMolReader2()
    mol.SetFileName(path)
    mol.Update()
    check(mol.GetOutput().GetNumberOfAtoms() == 2084, "il2.xyz: vtkXYZMolReader2 also finds 2,084 atoms")


def case_xyz_frames():
    recs = pdb_records(data("il2.pdb"))
    path = write("frames.xyz", il2_as_xyz(recs[:10], "frame 0") + il2_as_xyz(recs[:20], "frame 1") +
                 il2_as_xyz(recs[:5], "frame 2") + ["", ""])
    reader, poly, log = read_particles("vtkParticleXYZReader", path, time=1)
    check_good("frames.xyz at t=1", reader, poly, log, 20)
    check(reader.GetOutputInformation(0).Get(STEPS) == (0.0, 1.0, 2.0), "frames.xyz: 3 time steps")
    reader.UpdateTimeStep(2)
    check(reader.GetOutput().GetNumberOfPoints() == 5, "frames.xyz: t=2 has 5 atoms")
    reader.UpdateTimeStep(99)
    check(reader.GetOutput().GetNumberOfPoints() == 5, "frames.xyz: t=99 clamps to the last frame")
    # Symbols in any case and atomic numbers.
    path = write("symbols.xyz", ["4", "", "c 0 0 0", "8 1 0 0", "Na 2 0 0", "Xx 3 0 0"])
    _, poly, log = read_particles("vtkParticleXYZReader", path)
    check(list(point_array(poly, "element")) == [6, 8, 11, 0] and list(point_array(poly, "radius")) == [1.70, 1.52, 2.27, 1.70],
          "symbols.xyz: 'c', 8, 'Na', unknown 'Xx' (1.70 Å)")


# ---------------------------------------------------------------------------------------- LAMMPS

def dump_frames(lines):
    """(timestep, n, first atom line index, columns) of each frame, parsed by plain Python."""
    frames = []
    for i, l in enumerate(lines):
        if l.startswith("ITEM: TIMESTEP"):
            frames.append([int(lines[i + 1]), None, None, None])
        elif l.startswith("ITEM: NUMBER OF ATOMS"):
            frames[-1][1] = int(lines[i + 1])
        elif l.startswith("ITEM: ATOMS"):
            frames[-1][2] = i + 1
            frames[-1][3] = l.split()[2:]
    return frames


def case_lammps_dump():
    path = data("drum.lammpstrj")
    lines = lines_of(path)
    frames = dump_frames(lines)
    reader, poly, log = read_particles("vtkParticleLAMMPSDumpReader", path, time=frames[0][0])
    steps = reader.GetOutputInformation(0).Get(STEPS)
    check(steps == tuple(float(f[0]) for f in frames) and len(steps) == 3,
          "drum.lammpstrj: TIME_STEPS = the %d TIMESTEP values %s" % (len(frames), steps))
    check(frames[0][1] == 0, "drum.lammpstrj: the first frame has 0 atoms")
    check_good("drum first (empty) frame", reader, poly, log, 0)
    check(poly.GetInformation().Get(vtk.vtkDataObject.DATA_TIME_STEP()) == 0.0, "empty frame has its time")
    for timestep, n, start, columns in frames[1:]:
        reader.UpdateTimeStep(timestep)
        poly = reader.GetOutput()
        check_good("drum frame %d" % timestep, reader, poly, reader.log, n)
        table = np.array([[float(v) for v in l.split()] for l in lines[start:start + n]])
        col = {c: i for i, c in enumerate(columns)}
        check(np.array_equal(point_array(poly, "radius"), table[:, col["radius"]]),
              "drum frame %d: radius = the radius column (%.3f-%.3f)" % (timestep, table[:, col["radius"]].min(),
                                                                       table[:, col["radius"]].max()))
        check(np.array_equal(point_coords(poly), table[:, [col["x"], col["y"], col["z"]]]),
              "drum frame %d: points = x y z columns" % timestep)
        check(np.array_equal(point_array(poly, "id"), table[:, col["id"]].astype(int)) and
              np.array_equal(point_array(poly, "mass"), table[:, col["mass"]]), "drum frame %d: id, mass" % timestep)
        b = poly.GetBounds()
        check(0 <= b[0] and b[1] <= 30 and 0 <= b[2] and b[3] <= 30 and b[4] >= 0 and b[5] <= 50,
              "drum frame %d: inside the box 30 x 30 x 50" % timestep)
        check(poly.GetFieldData().GetArray("timestep").GetValue(0) == timestep, "timestep field data")


def case_lammps_dump_columns():
    """Columns by header: reordered, diameter instead of radius, no radius, scaled coordinates."""
    lines = lines_of(data("drum.lammpstrj"))
    timestep, n, start, columns = dump_frames(lines)[-1]
    table = np.array([[float(v) for v in l.split()] for l in lines[start:start + n]])
    col = {c: i for i, c in enumerate(columns)}
    head = ["ITEM: TIMESTEP", str(timestep), "ITEM: NUMBER OF ATOMS", str(n),
            "ITEM: BOX BOUNDS pp pp ff", "0 30", "0 30", "0 50"]
    xyz = table[:, [col["x"], col["y"], col["z"]]]
    r = table[:, col["radius"]]
    variants = {
        "diameter": ("ITEM: ATOMS z diameter y id x", lambda i: "%r %r %r %d %r" % (
            xyz[i, 2], 2 * r[i], xyz[i, 1], i + 1, xyz[i, 0]), 2 * r / 2),
        "no radius": ("ITEM: ATOMS id type x y z", lambda i: "%d 1 %r %r %r" % (
            i + 1, xyz[i, 0], xyz[i, 1], xyz[i, 2]), np.full(n, 0.5)),
        "scaled": ("ITEM: ATOMS id radius xs ys zs", lambda i: "%d %r %r %r %r" % (
            i + 1, r[i], xyz[i, 0] / 30, xyz[i, 1] / 30, xyz[i, 2] / 50), r),
    }
    for label, (header, row, radius) in variants.items():
        path = write(label.replace(" ", "_") + ".lammpstrj", head + [header] + [row(i) for i in range(n)])
        reader, poly, log = read_particles("vtkParticleLAMMPSDumpReader", path)
        check_good("dump " + label, reader, poly, log, n)
        check(np.allclose(point_coords(poly), xyz, rtol=0, atol=1e-12), "dump %s: points" % label)
        check(np.allclose(point_array(poly, "radius"), radius, rtol=0, atol=1e-15), "dump %s: radius" % label)
    reader.SetDefaultRadius(0.25)
    path = write("no_radius.lammpstrj", head + ["ITEM: ATOMS x y z"] + ["%r %r %r" % tuple(p) for p in xyz])
    reader, poly, log = read_particles("vtkParticleLAMMPSDumpReader", path, reader=reader)
    check(np.all(point_array(poly, "radius") == 0.25), "dump without radius: SetDefaultRadius(0.25)")
    # Triclinic box with scaled coordinates: x = xlo + xs lx + ys xy + zs xz, ...
    tri = ["ITEM: TIMESTEP", "0", "ITEM: NUMBER OF ATOMS", "1", "ITEM: BOX BOUNDS xy xz yz pp pp pp",
           "0 12 2", "0 10 0", "0 10 0", "ITEM: ATOMS xs ys zs", "0.5 0.5 0.5"]
    _, poly, log = read_particles("vtkParticleLAMMPSDumpReader", write("tri.lammpstrj", tri))
    check(not log["errors"] and np.allclose(point_coords(poly)[0], [6.0, 5.0, 5.0]),
          "triclinic scaled: (0.5, 0.5, 0.5) -> (6, 5, 5) in a box 10 wide with xy = 2 (%s)" % (point_coords(poly)[:1],))


def case_lammps_data():
    path = data("data.powerlaw")
    lines = lines_of(path)
    n = int([l for l in lines[:10] if l.strip().endswith("atoms")][0].split()[0])
    start = lines.index("Atoms # sphere") + 2
    table = np.array([[float(v) for v in l.split()] for l in lines[start:start + n]])
    reader, poly, log = read_particles("vtkParticleLAMMPSDataReader", path)
    check_good("data.powerlaw", reader, poly, log, n)
    check(n == 10000, "data.powerlaw: header says 10,000 atoms")
    radius = point_array(poly, "radius")
    check(np.array_equal(radius, table[:, 2] / 2), "data.powerlaw: radius = diameter / 2 (%.1f-%.1f)"
          % (radius.min(), radius.max()))
    check(abs(2 * radius.min() - 1.0) < 1e-3 and abs(2 * radius.max() - 163.8) < 0.05,
          "data.powerlaw: diameters 1.0 to 163.8 (SOURCES.md)")
    check(np.array_equal(point_coords(poly), table[:, 4:7]) and np.all(point_coords(poly)[:, 2] == 0),
          "data.powerlaw: points = x y z, flat (z = 0)")
    check(np.array_equal(point_array(poly, "id"), table[:, 0].astype(int)) and
          np.array_equal(point_array(poly, "image"), table[:, 7:10].astype(int)), "data.powerlaw: id, image flags")
    box = poly.GetFieldData().GetArray("box")
    check(box is not None and abs(box.GetValue(1) - 331.8139610404791) < 1e-12, "data.powerlaw: box")


def case_crlf():
    """Windows line endings read the same (frame offsets count the \r too)."""
    for cls, name, time in (("vtkParticlePDBReader", "il2.pdb", None),
                            ("vtkParticleLAMMPSDumpReader", "drum.lammpstrj", 5000.0),
                            ("vtkParticleLAMMPSDataReader", "data.powerlaw", None)):
        path = os.path.join(TMP, "crlf_" + name)
        with open(data(name), "rb") as src, open(path, "wb") as dst:
            dst.write(src.read().replace(b"\n", b"\r\n"))
        _, lf, _ = read_particles(cls, data(name), time=time)
        reader, crlf, log = read_particles(cls, path, time=time)
        check_good("CRLF " + name, reader, crlf, log, lf.GetNumberOfPoints())
        check(np.array_equal(point_coords(crlf), point_coords(lf)) and np.array_equal(point_array(crlf, "radius"), point_array(lf, "radius")),
              "CRLF %s: same points and radii as the original" % name)


# ---------------------------------------------------------------------------------------- broken

def replace_line(lines, index, new):
    out = list(lines)
    out[index] = new
    return out


def case_broken_pdb():
    lines = lines_of(data("il2.pdb"))
    cls = "vtkParticlePDBReader"
    # Line 4 is ATOM 3 (CA): its y coordinate is not a number.
    bad = replace_line(lines, 3, lines[3][:38] + "  abcde " + lines[3][46:])
    r = check_error("pdb coordinate", cls, write("coord.pdb", bad), 4, ["columns 39-46"])
    # Truncated in the middle of line 1000.
    check_error("pdb truncated", cls, write("truncated.pdb", lines[:999] + [lines[999][:40]]), 1000,
                ["at least 54"], reader=r)
    # No ATOM records at all (a REMARK-only file).
    check_error("pdb no atoms", cls, write("noatoms.pdb", ["REMARK nothing", "END"]), 2, ["no ATOM"], reader=r)
    # The same reader recovers on the good file.
    _, poly, log = read_particles(cls, data("il2.pdb"), reader=r)
    check(poly.GetNumberOfPoints() == 2084 and not log["errors"], "pdb: the reader recovers on a good file")


def case_broken_pqr():
    lines = lines_of(data("adk_open.pqr"))
    cls = "vtkParticlePQRReader"
    first = next(i for i, l in enumerate(lines) if l.startswith("ATOM"))
    t = lines[first + 5].split()
    check_error("pqr coordinate", cls, write("coord.pqr", replace_line(
        lines, first + 5, " ".join(t[:6] + ["1.2.3"] + t[7:]))), first + 6, ["'1.2.3'", "y coordinate"])
    check_error("pqr column count", cls, write("columns.pqr", replace_line(
        lines, first + 7, " ".join(lines[first + 7].split()[:-1]))), first + 8, ["found 8 fields", "9 or 10"])
    check_error("pqr truncated", cls, write("truncated.pqr", lines[:first + 100] + [lines[first + 100][:50]]),
                first + 101, ["fields"])
    check_error("pqr negative radius", cls, write("negative.pqr", replace_line(
        lines, first, " ".join(lines[first].split()[:-1] + ["-1.0"]))), first + 1, ["negative radius"])


def case_broken_gro():
    lines = lines_of(bigbox())
    n = int(lines[1])
    cls = "vtkParticleGROReader"
    # Atom 5 (line 7): y is not a number.
    r = check_error("gro coordinate", cls, write("coord.gro", replace_line(
        lines, 6, lines[6][:28] + "  abc.de" + lines[6][36:])), 7, ["columns 29-36", "nm"])
    # Truncated: the last 1000 atom lines and the box are gone.
    check_error("gro truncated", cls, write("truncated.gro", lines[:-1001]), len(lines) - 1001,
                ["ends", "atom line %d of the %d" % (n - 1000 + 1, n)], reader=r)
    # A short atom line (wrong column count for fixed columns).
    check_error("gro short line", cls, write("short.gro", replace_line(lines, 10, lines[10][:30])), 11,
                ["30 characters", "expected 44"], reader=r)
    # A count too small: the "box line" is an atom line.
    check_error("gro count too small", cls, write("count.gro", replace_line(lines, 1, str(n - 1))), n + 2,
                ["box line"], reader=r)
    check_error("gro count not a number", cls, write("nocount.gro", replace_line(lines, 1, "many")), 2,
                ["number of atoms"], reader=r)
    # No box line (missing section).
    check_error("gro no box", cls, write("nobox.gro", lines[:-1]), len(lines) - 1, ["box line"], reader=r)


def case_broken_xyz():
    recs = pdb_records(data("il2.pdb"))
    good = il2_as_xyz(recs[:50])
    cls = "vtkParticleXYZReader"
    r = check_error("xyz coordinate", cls, write("coord.xyz", replace_line(good, 12, "C 1.0 x2 3.0")), 13,
                    ["'x2'", "y coordinate"])
    check_error("xyz column count", cls, write("columns.xyz", replace_line(good, 20, "C 1.0 2.0")), 21,
                ["found 3 fields", "element x y z"], reader=r)
    check_error("xyz truncated", cls, write("truncated.xyz", good[:40]), 40, ["ends", "atom line 39 of the 50"],
                reader=r)
    two = il2_as_xyz(recs[:5]) + il2_as_xyz(recs[:5])
    check_error("xyz count too small", cls, write("count.xyz", replace_line(two, 0, "4")), 7,
                ["number of atoms of frame 2", "too small"], reader=r)
    check_error("xyz empty", cls, write("empty.xyz", []), 1, ["empty"], reader=r)


def case_broken_dump():
    lines = lines_of(data("drum.lammpstrj"))
    frames = dump_frames(lines)
    cls = "vtkParticleLAMMPSDumpReader"
    # Truncated: the last 100 atom lines are missing (found by the first scan).
    ts, n, start, _ = frames[-1]
    r = check_error("dump truncated", cls, write("truncated.lammpstrj", lines[:-100]), len(lines) - 100,
                    ["ends", "atom line %d of the %d" % (n - 99, n)])
    # A frame with fewer atom lines than its count: the next ITEM: TIMESTEP is among them.
    ts1, n1, start1, _ = frames[1]
    cut = lines[:start1 + n1 - 10] + lines[start1 + n1:]
    check_error("dump short frame", cls, write("short.lammpstrj", cut), start1 + n1 - 9,
                ["ITEM: TIMESTEP", "truncated"], reader=r)
    # A non-numeric coordinate in frame 2 (line start1 + 6): an error when that frame is read,
    # and the other frames still read.
    bad_line = start1 + 5
    t = lines[bad_line].split()
    path = write("coord.lammpstrj", replace_line(lines, bad_line, " ".join(t[:4] + ["nan?"] + t[5:])))
    reader, poly, log = read_particles(cls, path, time=ts1)
    check(len(log["errors"]) == 1 and "%s:%d:" % (path, bad_line + 1) in log["errors"][0] and "(x)" in log["errors"][0]
          and poly.GetNumberOfPoints() == 0, "dump coordinate: error at line %d naming column x: %s"
          % (bad_line + 1, log["errors"][0].split("): ", 1)[-1].strip() if log["errors"] else None))
    log["errors"].clear()
    reader.UpdateTimeStep(ts)
    check(not log["errors"] and reader.GetOutput().GetNumberOfPoints() == n, "dump: the last frame still reads")
    # Wrong column count.
    check_error("dump column count", cls, write("columns.lammpstrj", replace_line(
        lines, start1, " ".join(lines[start1].split()[:-1]))), start1 + 1, ["found 6 values", "expected 7"],
        reader=r, time=ts1)
    # No coordinate columns.
    nocoord = [l if not l.startswith("ITEM: ATOMS") else "ITEM: ATOMS id type radius mass q r s"
               for l in lines]
    check_error("dump no coordinates", cls, write("nocoord.lammpstrj", nocoord), 9, ["no coordinate columns"],
                reader=r, time=0.0)
    check_error("dump not a dump", cls, write("hello.lammpstrj", ["hello"] + lines), 1, ["ITEM: TIMESTEP"],
                reader=r)


def case_broken_data():
    lines = lines_of(data("data.powerlaw"))
    cls = "vtkParticleLAMMPSDataReader"
    atoms = lines.index("Atoms # sphere")
    r = check_error("data missing Atoms", cls, write("noatoms.data", lines[:atoms]), atoms, ["without an Atoms section"])
    check_error("data atom style", cls, write("full.data", replace_line(lines, atoms, "Atoms # full")), atoms + 1,
                ["atom style 'full'", "Supported atom styles: sphere"], reader=r)
    check_error("data truncated", cls, write("truncated.data", lines[:atoms + 2 + 4999]), atoms + 2 + 4999,
                ["ends", "line 5000 of the 10000"], reader=r)
    t = lines[atoms + 10].split()
    check_error("data coordinate", cls, write("coord.data", replace_line(lines, atoms + 10, " ".join(
        t[:4] + ["x1.5"] + t[5:]))), atoms + 11, ["'x1.5'", "x coordinate"], reader=r)
    check_error("data column count", cls, write("columns.data", replace_line(lines, atoms + 20, " ".join(t[:8]))),
                atoms + 21, ["found 8 values", "7 or 10"], reader=r)
    check_error("data no count", cls, write("nocount.data", [l for l in lines if not l.endswith(" atoms")]),
                atoms, ["no 'N atoms'"], reader=r)


def case_broken_files():
    """What every reader says about a missing file, an empty file, a compressed file."""
    empty = write("empty.txt", [])
    os.truncate(empty, 0)
    gz = os.path.join(TMP, "il2.pdb.gz")
    with open(data("il2.pdb"), "rb") as src, gzip.open(gz, "wb") as dst:
        dst.write(src.read())
    for cls in ("vtkParticlePDBReader", "vtkParticlePQRReader", "vtkParticleGROReader", "vtkParticleXYZReader",
                "vtkParticleLAMMPSDumpReader", "vtkParticleLAMMPSDataReader"):
        reader, poly, log = read_particles(cls, os.path.join(TMP, "missing.file"))
        check(len(log["errors"]) == 1 and "does not exist" in log["errors"][0] and poly.GetNumberOfPoints() == 0
              and reader.GetErrorCode() == vtk.vtkErrorCode.CannotOpenFileError, "%s: missing file" % cls)
        check_error(cls + " empty file", cls, empty, 1, ["expected"], reader=reader)
        check_error(cls + " gzip file", cls, gz, 1, ["gzip", "gunzip"], reader=reader)


def case_fuzz_findings():
    """Findings of Utilities/fuzz.sh and of its review (inputs in Testing/Fuzz/regressions/), each
    fixed: counts and integers from the file must not decide an allocation or overflow a
    conversion, and messages quote the file in excerpts. Run with the
    address space limited to what the process uses now + 1 GiB, and with VTK's output window
    observed: an allocation sized by a bogus count shows as an error from an array."""
    import resource
    import time
    with open("/proc/self/status") as f:
        vm = [int(l.split()[1]) * 1024 for l in f if l.startswith("VmSize:")][0]
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    resource.setrlimit(resource.RLIMIT_AS, (vm + (1 << 30), hard))
    window = observe(vtk.vtkOutputWindow.GetInstance())
    try:
        # LAMMPS data: "10955161798 atoms" reserved 10955161798 points (263 GB) before reading.
        start = time.time()
        path = write("huge_count.data", ["title", "10955161798 atoms", "", "Atoms # sphere", "",
                                         "1 1 1 1 1 1 1"])
        check_error("data huge atom count", "vtkParticleLAMMPSDataReader", path, 6,
                    ["ends", "line 2 of the 10955161798"])
        # LAMMPS dump: 20,000 columns over 20,000 one-value lines reserved 20,000 arrays of
        # 20,000 values (3.2 GB) before the first line failed.
        wide = 20000
        path = write("wide.lammpstrj", ["ITEM: TIMESTEP", "0", "ITEM: NUMBER OF ATOMS", str(wide),
                                        "ITEM: BOX BOUNDS pp pp pp", "0 1", "0 1", "0 1",
                                        "ITEM: ATOMS x y z " + " ".join("c%d" % i for i in range(wide))] +
                     ["1"] * wide)
        reader = check_error("dump wide ITEM: ATOMS", "vtkParticleLAMMPSDumpReader", path, 10,
                             ["found 1 values; expected %d" % (wide + 3), "(x y z c0 c1", "...)"])
        check(len(reader.log["errors"][0]) < 1000, "dump wide ITEM: ATOMS: a short message (%d characters)"
              % len(reader.log["errors"][0]))
        check(time.time() - start < 30, "bogus counts fail fast (%.1f s)" % (time.time() - start))
        # Messages quote the file in excerpts: the 20,000 column names above, a 100,000-character
        # token, were quoted whole (a 140 kB message).
        reader = check_error("xyz long token", "vtkParticleXYZReader", write("long.xyz", ["x" * 100000, ""]), 1,
                             ["'xxxxxxxx", "...' is not an integer"])
        check(len(reader.log["errors"][0]) < 1000, "xyz long token: a short message (%d characters)"
              % len(reader.log["errors"][0]))
        # LAMMPS dump: id went through a double (INT64_MAX came back as INT64_MIN: UB), type
        # through a double to int (3e9: UB).
        head = ["ITEM: TIMESTEP", "0", "ITEM: NUMBER OF ATOMS", "1", "ITEM: BOX BOUNDS pp pp pp",
                "0 1", "0 1", "0 1", "ITEM: ATOMS id type x y z"]
        reader, poly, log = read_particles("vtkParticleLAMMPSDumpReader",
                                 write("id.lammpstrj", head + ["9223372036854775807 1 0 0 0"]))
        check_good("dump id INT64_MAX", reader, poly, log, 1)
        check(int(point_array(poly, "id")[0]) == 9223372036854775807, "dump id INT64_MAX read exactly (%s)"
              % point_array(poly, "id")[:1])
        check_error("dump type out of int range", "vtkParticleLAMMPSDumpReader",
                    write("type.lammpstrj", head + ["1 3000000000 0 0 0"]), 10,
                    ["'3000000000' is not a 32-bit integer", "column 2 (type)"])
        # LAMMPS data: type and image flags wrapped around (static_cast<int>).
        check_error("data type out of int range", "vtkParticleLAMMPSDataReader",
                    write("type.data", ["title", "1 atoms", "", "Atoms # sphere", "",
                                        "1 3000000000 1 1 0 0 0"]), 6, ["32-bit integer", "atom type"])
        check_error("data image flag out of int range", "vtkParticleLAMMPSDataReader",
                    write("image.data", ["title", "1 atoms", "", "Atoms # sphere", "",
                                         "1 1 1 1 0 0 0 0 0 4294967296"]), 6, ["32-bit integer", "image flag"])
        # PQR/PDB: a serial or residue number an int cannot hold is -1 (as a non-number), not wrapped.
        reader, poly, log = read_particles("vtkParticlePQRReader", write("serial.pqr", [
            "ATOM 99999999999 N MET -99999999999 1.0 2.0 3.0 -0.3 1.85", "ATOM 7 N MET -3 1.0 2.0 3.0 -0.3 1.85"]))
        check_good("pqr serial out of int range", reader, poly, log, 2)
        check(list(point_array(poly, "id")) == [-1, 7] and list(point_array(poly, "residue")) == [-1, -3],
              "pqr: serial/residue beyond int are -1, negative residue kept (%s %s)"
              % (list(point_array(poly, "id")), list(point_array(poly, "residue"))))
    finally:
        resource.setrlimit(resource.RLIMIT_AS, (soft, hard))
    check(not window["errors"] and not window["warnings"],
          "no other VTK messages (an array that could not be allocated): %s" % window["errors"][:1])


# ---------------------------------------------------------------------------------------- voxelizer

def case_voxelizer():
    """Each reader's output feeds vtkParticleVoxelizer as it is (radius array, vertex cells)."""
    recs = pdb_records(data("il2.pdb"))
    inputs = [("vtkParticlePDBReader", data("il2.pdb"), None), ("vtkParticlePQRReader", data("adk_open.pqr"), None),
              ("vtkParticleGROReader", bigbox(), None), ("vtkParticleXYZReader", write("v.xyz", il2_as_xyz(recs)), None),
              ("vtkParticleLAMMPSDumpReader", data("drum.lammpstrj"), 5000.0),
              ("vtkParticleLAMMPSDumpReader", data("drum.lammpstrj"), 0.0),
              ("vtkParticleLAMMPSDataReader", data("data.powerlaw"), None)]
    for cls, path, time in inputs:
        reader = getattr(particleao, cls)()
        rlog = observe(reader)
        reader.SetFileName(path)
        vox = particleao.vtkParticleVoxelizer()
        vlog = observe(vox)
        vox.SetInputConnection(reader.GetOutputPort())
        vox.SetResolution(32)
        if time is None:
            vox.Update()
        else:
            vox.UpdateInformation()
            vox.UpdateTimeStep(time)
        n = reader.GetOutput().GetNumberOfPoints()
        density = vox.GetOutput().GetPointData().GetArray("density")
        mass = vtk_to_numpy(density).sum() if density else -1
        check(not rlog["errors"] and not vlog["errors"] and density is not None and (mass > 0) == (n > 0),
              "voxelizer <- %s %s%s: %d particles, density sum %.1f, %s %s" % (
                  cls, os.path.basename(path), "" if time is None else " t=%g" % time, n, mass,
                  vox.GetOutput().GetFieldData().GetAbstractArray("backend_used").GetValue(0)
                  if vox.GetOutput().GetFieldData().GetAbstractArray("backend_used") else "?",
                  (rlog["errors"] + vlog["errors"])[:1]))


if __name__ == "__main__":
    sys.exit(run_case(globals(), failures, lambda: shutil.rmtree(TMP, ignore_errors=True)))
