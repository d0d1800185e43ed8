"""vtkParticleMMCIFReader (PDBx/mmCIF through gemmi) and models as time steps (mmCIF and PDB).
Usage: TestMMCIF.py <case>   (cases: see CASES below; each is its own ctest entry MMCIF.<case>)

The bundled Data/4x8u.pdbx is checked against its own text, split into columns by plain Python
(the _atom_site loop's names and rows), and against gemmi's Python module (python3-gemmi) read
on its own. Models: two-model copies of 4x8u.pdbx and il2.pdb are written to a temporary
directory. Broken files each give one error naming the file, an empty output and an error code.
"""
import gzip
import os
import shutil
import sys
import tempfile

import numpy as np
import vtk

import particleao
from particleao_testing import (FAILURES, check, observe, point_array, point_coords,  # noqa: E402
                                read_particles, run_case)  # (Testing/Python)

DATA = os.environ.get("PARTICLEAO_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))
TMP = tempfile.mkdtemp(prefix="particleao_mmcif_")
BONDI = {"H": 1.20, "C": 1.70, "N": 1.55, "O": 1.52, "S": 1.80, "P": 1.80}
STEPS = vtk.vtkStreamingDemandDrivenPipeline.TIME_STEPS()
failures = FAILURES  # check() (particleao_testing) records there


def write(name, text):
    path = os.path.join(TMP, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def atom_site(path):
    """The _atom_site loop of a simple mmCIF file (no quoted values): (lines before the rows,
    column names, rows as lists of strings, lines after the rows)."""
    lines = open(path).read().splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith("_atom_site."))
    names = []
    i = start
    while lines[i].startswith("_atom_site."):
        names.append(lines[i].strip()[len("_atom_site."):])
        i += 1
    rows = []
    while i < len(lines) and lines[i].split() and lines[i].split()[0] in ("ATOM", "HETATM"):
        rows.append(lines[i].split())
        i += 1
    return lines[:i - len(rows)], names, rows, lines[i:]


def check_good(label, reader, poly, log, count):
    check(not log["errors"] and not log["warnings"],
          "%s: no errors or warnings (%s)" % (label, (log["errors"] + log["warnings"])[:1]))
    check(poly.GetNumberOfPoints() == count, "%s: %d points, expected %d" % (label, poly.GetNumberOfPoints(), count))
    check(poly.GetNumberOfVerts() == count, "%s: one vertex cell per point" % label)
    check(reader.GetErrorCode() == 0, "%s: error code 0" % label)


def check_4x8u(label, path):
    _, names, rows, _ = atom_site(os.path.join(DATA, "4x8u.pdbx"))
    col = {n: k for k, n in enumerate(names)}
    reader, poly, log = read_particles("vtkParticleMMCIFReader", path)
    check_good(label, reader, poly, log, len(rows))
    check(len(rows) == 60, "%s: the file has 60 atom sites (SOURCES.md)" % label)
    text = np.array([[float(r[col["Cartn_" + a]]) for a in "xyz"] for r in rows])
    check(np.array_equal(point_coords(poly), text), "%s: coordinates equal Cartn_x/y/z of the text, in order" % label)
    first, last = point_coords(poly)[0], point_coords(poly)[-1]
    check(tuple(first) == (6.537, 37.168, 14.751) and point_array(poly, "id")[0] == 315,
          "%s: atom 315 at (6.537, 37.168, 14.751): %s" % (label, tuple(first)))
    check(point_array(poly, "id")[-1] == int(rows[-1][col["id"]]) and tuple(last) == tuple(text[-1]),
          "%s: the last atom %s at %s" % (label, rows[-1][col["id"]], tuple(last)))
    symbols = [r[col["type_symbol"]] for r in rows]
    want = np.array([BONDI.get(s.upper(), 1.70) for s in symbols])
    check(np.array_equal(point_array(poly, "radius"), want),
          "%s: radius = Bondi radius of type_symbol (%s)" % (label, sorted(set(symbols))))
    check(list(point_array(poly, "atom_name")) == [r[col["auth_atom_id"]] for r in rows], "%s: atom_name" % label)
    check(list(point_array(poly, "residue_name")) == [r[col["auth_comp_id"]] for r in rows], "%s: residue_name" % label)
    check(list(point_array(poly, "residue")) == [int(r[col["auth_seq_id"]]) for r in rows], "%s: residue = auth_seq_id" % label)
    icodes = [" " if r[col["pdbx_PDB_ins_code"]] in "?." else r[col["pdbx_PDB_ins_code"]] for r in rows]
    got = [chr(c) for c in point_array(poly, "insertion_code")]
    check(got == icodes and "".join(sorted(set(icodes))) == " ABCD",
          "%s: insertion codes %s" % (label, "".join(sorted(set(got)))))
    check(set(point_array(poly, "chain_name")) == {"H"} and set(point_array(poly, "chain")) == {ord("H")},
          "%s: chain H (auth_asym_id)" % label)
    # gemmi keeps occupancy and B as float: equal to the text within float rounding.
    for name, column in (("bfactor", "B_iso_or_equiv"), ("occupancy", "occupancy")):
        check(np.allclose(point_array(poly, name), [float(r[col[column]]) for r in rows], rtol=1e-6, atol=0),
              "%s: %s = %s (float rounding)" % (label, name, column))
    return reader, poly


def case_4x8u():
    reader, poly = check_4x8u("4x8u.pdbx", os.path.join(DATA, "4x8u.pdbx"))
    check(reader.GetNumberOfFrames() == 1 and not reader.GetOutputInformation(0).Has(STEPS),
          "4x8u.pdbx: one model, no time steps")
    # gemmi's Python module, read on its own: the same atoms in the same order.
    import gemmi
    st = gemmi.read_structure(os.path.join(DATA, "4x8u.pdbx"), format=gemmi.CoorFormat.Mmcif)
    atoms = [a for ch in st[0] for res in ch for a in res]
    theirs = np.array([[a.pos.x, a.pos.y, a.pos.z] for a in atoms])
    check(np.array_equal(point_coords(poly), theirs), "4x8u.pdbx: coordinates equal python3-gemmi's")
    check(list(point_array(poly, "element")) == [a.element.atomic_number for a in atoms],
          "4x8u.pdbx: element = python3-gemmi's atomic numbers")


def case_gzip_and_extensions():
    src = os.path.join(DATA, "4x8u.pdbx")
    for name in ("4x8u.cif", "4x8u.mmcif"):
        shutil.copy(src, os.path.join(TMP, name))
        check_4x8u(name, os.path.join(TMP, name))
    gz = os.path.join(TMP, "4x8u.cif.gz")
    with open(src, "rb") as s, gzip.open(gz, "wb") as d:
        shutil.copyfileobj(s, d)
    check_4x8u("4x8u.cif.gz", gz)


def two_model_cif(second_count, shift):
    """4x8u.pdbx as model 1, and its first `second_count` atoms moved by `shift` as model 2."""
    head, names, rows, tail = atom_site(os.path.join(DATA, "4x8u.pdbx"))
    col = {n: k for k, n in enumerate(names)}
    second = []
    for r in rows[:second_count]:
        r = list(r)
        for k, a in enumerate("xyz"):
            r[col["Cartn_" + a]] = "%.3f" % (float(r[col["Cartn_" + a]]) + shift[k])
        r[col["pdbx_PDB_model_num"]] = "2"
        second.append(r)
    body = [" ".join(r) for r in rows + second]
    return write("models.cif", "\n".join(head + body + tail) + "\n"), rows, second, col


def case_models():
    path, first, second, col = two_model_cif(40, (10.0, -5.0, 2.5))
    reader, poly, log = read_particles("vtkParticleMMCIFReader", path, time=0.0)
    info = reader.GetOutputInformation(0)
    steps = list(info.Get(STEPS)) if info.Has(STEPS) else None
    check(steps == [0.0, 1.0], "two models: time steps %s, expected [0, 1]" % steps)
    check_good("model 1 (t = 0)", reader, poly, log, 60)
    reader.UpdateTimeStep(1.0)
    poly = reader.GetOutput()
    check_good("model 2 (t = 1)", reader, poly, log, 40)
    want = np.array([[float(r[col["Cartn_" + a]]) for a in "xyz"] for r in second])
    check(np.array_equal(point_coords(poly), want), "model 2: its own coordinates")
    check(poly.GetInformation().Get(vtk.vtkDataObject.DATA_TIME_STEP()) == 1.0 and reader.GetCurrentFrame() == 1,
          "model 2: DATA_TIME_STEP 1, current frame 1")
    reader.UpdateTimeStep(0.0)
    check(reader.GetOutput().GetNumberOfPoints() == 60, "back to model 1: 60 points")


def case_altloc_hetatm():
    """Alternate locations are separate atoms with their "altloc" (as the PDB reader keeps every
    record); HETATM rows are flagged; a type_symbol of two letters (ZN) is that element."""
    head, names, rows, tail = atom_site(os.path.join(DATA, "4x8u.pdbx"))
    col = {n: k for k, n in enumerate(names)}
    rows = [list(r) for r in rows]
    a, b = list(rows[1]), list(rows[1])  # CA of PHE 59 in two conformers
    a[col["label_alt_id"]], b[col["label_alt_id"]] = "A", "B"
    a[col["occupancy"]], b[col["occupancy"]] = "0.60", "0.40"
    b[col["id"]], b[col["Cartn_x"]] = "999", "7.141"
    zn = list(rows[-1])
    for key, value in (("group_PDB", "HETATM"), ("id", "1000"), ("type_symbol", "ZN"), ("label_atom_id", "ZN"),
                       ("label_comp_id", "ZN"), ("auth_comp_id", "ZN"), ("auth_atom_id", "ZN"),
                       ("label_asym_id", "B"), ("label_seq_id", "."), ("auth_seq_id", "301")):
        zn[col[key]] = value
    rows = rows[:1] + [a, b] + rows[2:] + [zn]
    path = write("altloc.cif", "\n".join(head + [" ".join(r) for r in rows] + tail) + "\n")
    reader, poly, log = read_particles("vtkParticleMMCIFReader", path)
    check_good("altloc + HETATM", reader, poly, log, 62)
    ids = list(point_array(poly, "id"))
    alt = {i: chr(c) for i, c in zip(ids, point_array(poly, "altloc"))}
    check(alt.get(316) == "A" and alt.get(999) == "B" and alt.get(315) == " ",
          "altloc: atom 316 'A', atom 999 'B', others ' '")
    x = dict(zip(ids, point_coords(poly)[:, 0]))
    check(x.get(316) == 6.141 and x.get(999) == 7.141, "both conformers keep their coordinates")
    k = ids.index(1000) if 1000 in ids else -1
    check(k >= 0 and point_array(poly, "ishetatm")[k] == 1 and int(point_array(poly, "ishetatm").sum()) == 1,
          "HETATM: only the zinc is flagged")
    check(k >= 0 and point_array(poly, "element")[k] == 30 and point_array(poly, "radius")[k] == 1.39,
          "ZN: zinc (30), Bondi 1.39 Å")


def case_pdb_models():
    """PDB: MODEL records are time steps too (0, 1, ...), the header's CRYST1 for each."""
    recs = [l for l in open(os.path.join(DATA, "il2.pdb")).read().splitlines()
            if l.startswith(("ATOM", "HETATM"))]
    cryst = "CRYST1   50.000   60.000   70.000  90.00  90.00  90.00 P 1           1"
    lines = [cryst, "MODEL        1"] + recs[:100] + ["ENDMDL", "MODEL        2"] + recs[100:130] + \
        ["ENDMDL", "MODEL        3"] + recs[130:131] + ["ENDMDL", "END"]
    path = write("models.pdb", "\n".join(lines) + "\n")
    reader, poly, log = read_particles("vtkParticlePDBReader", path, time=0.0)
    info = reader.GetOutputInformation(0)
    steps = list(info.Get(STEPS)) if info.Has(STEPS) else None
    check(steps == [0.0, 1.0, 2.0], "PDB with 3 models: time steps %s" % steps)
    for t, rows in ((0.0, recs[:100]), (1.0, recs[100:130]), (2.0, recs[130:131])):
        reader.UpdateTimeStep(t)
        poly = reader.GetOutput()
        check_good("PDB model t = %g" % t, reader, poly, log, len(rows))
        xyz = np.array([[float(l[30:38]), float(l[38:46]), float(l[46:54])] for l in rows])
        check(np.array_equal(point_coords(poly), xyz), "PDB model t = %g: its records' coordinates" % t)
        cell = poly.GetFieldData().GetArray("cell")
        check(cell is not None and cell.GetValue(1) == 60.0, "PDB model t = %g: the header's CRYST1 cell" % t)
    # One MODEL: no time steps (as before).
    one = write("one.pdb", "\n".join(["MODEL        1"] + recs[:10] + ["ENDMDL", "END"]) + "\n")
    reader, poly, log = read_particles("vtkParticlePDBReader", one)
    check_good("PDB with one MODEL", reader, poly, log, 10)
    check(not reader.GetOutputInformation(0).Has(STEPS), "PDB with one MODEL: no time steps")


def check_error(label, path, words):
    reader, poly, log = read_particles("vtkParticleMMCIFReader", path)
    message = " ".join(log["errors"])
    short = message.split("): ", 1)[-1].strip()
    check(len(log["errors"]) == 1 and path in message and all(w in message for w in words),
          "%s: one error naming the file%s: %s" % (label, " with %s" % list(words), short))
    check("\n" not in short, "%s: the message is one line" % label)
    check(poly.GetNumberOfPoints() == 0 and poly.GetNumberOfCells() == 0, "%s: empty output" % label)
    check(reader.GetErrorCode() != 0, "%s: error code set (%d)" % (label, reader.GetErrorCode()))


def case_errors():
    text = open(os.path.join(DATA, "4x8u.pdbx")).read()
    check_error("not CIF", write("notcif.cif", "ATOM 1 N 1.0 2.0 3.0\n"), ["1:1", "data_", "mmCIF"])
    check_error("CIF without atoms", write("noatoms.cif", "data_x\n_entry.id X\n"), ["no atom sites"])
    check_error("a coordinate that is not a number", write("badnum.cif", text.replace(" 6.537 ", " abcde ")),
                ["atom 315", "not a number", "Cartn_x"])
    check_error("missing file", os.path.join(TMP, "missing.cif"), ["cannot open"])
    truncated = os.path.join(TMP, "broken.cif.gz")
    with open(truncated, "wb") as f:
        f.write(gzip.compress(text.encode())[:200])
    check_error("truncated gzip", truncated, ["mmCIF"])
    # A good file after a bad one reads again (no stale error), and a bad one after a good one
    # leaves nothing of the good one.
    reader = particleao.vtkParticleMMCIFReader()
    log = observe(reader)
    reader.SetFileName(os.path.join(TMP, "badnum.cif"))
    reader.Update()
    reader.SetFileName(os.path.join(DATA, "4x8u.pdbx"))
    reader.Update()
    check(reader.GetOutput().GetNumberOfPoints() == 60 and reader.GetErrorCode() == 0,
          "good file after a bad one: 60 points, error code 0")
    reader.SetFileName(os.path.join(TMP, "notcif.cif"))
    reader.Update()
    check(reader.GetOutput().GetNumberOfPoints() == 0 and len(log["errors"]) == 2,
          "bad file after a good one: empty output, its own error")


if __name__ == "__main__":
    sys.exit(run_case(globals(), failures, lambda: shutil.rmtree(TMP, ignore_errors=True)))
