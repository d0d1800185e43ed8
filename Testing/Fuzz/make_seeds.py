"""Seed corpora for the reader fuzz targets (Utilities/fuzz.sh), from the real files in Data/.

Usage: make_seeds.py <Data dir> <output dir> [<full dir>]
Writes <output dir>/<format>/<name> for each format (pdb pqr gro xyz lammpsdump lammpsdata):
small but valid excerpts of the real files (a few dozen atoms, counts adjusted, every frame kind
and section the readers know), plus a few broken snippets (truncated, a count too large, a
non-numeric field). Small seeds keep each run fast; the whole real files are replayed once by
fuzz.sh before fuzzing. bigbox.gro.bz2 is decompressed in memory. With <full dir>, also writes
il2.xyz there: all of il2.pdb as XYZ (Data/ has no XYZ file), for that replay.
"""
import bz2
import os
import sys


def lines_of(path):
    with open(path, "rb") as f:
        return f.read().decode("latin-1").splitlines()


def main():
    data, out = sys.argv[1], sys.argv[2]
    seeds = {}

    def seed(fmt, name, lines, end="\n"):
        seeds.setdefault(fmt, {})[name] = ("\n".join(lines) + end).encode("latin-1")

    # ------------------------------------------------------------------ PDB
    for name in ("il2.pdb", "1tii.pdb", "rho.pdb"):
        lines = lines_of(os.path.join(data, name))
        head = [l for l in lines[:600] if l.startswith(("REMARK", "CRYST1", "HEADER", "MODEL"))][:6]
        atoms = [l for l in lines if l.startswith(("ATOM", "HETATM"))]
        seed("pdb", name, head + atoms[:25] + atoms[-5:] + ["END"])
    il2 = [l for l in lines_of(os.path.join(data, "il2.pdb")) if l.startswith("ATOM")]
    seed("pdb", "models.pdb", ["MODEL        1"] + il2[:8] + ["ENDMDL", "MODEL        2"] + il2[8:12] +
         ["ENDMDL", "END"])
    seed("pdb", "noelement.pdb", [l[:66] for l in il2[:12]])
    seed("pdb", "ions.pdb", [
        "HETATM    1 CA    CA A   1       1.000   2.000   3.000  1.00  0.00",
        "ATOM      2  CA  GLY A   2       4.000   5.000   6.000  1.00  0.00",
        "HETATM    3 FE   HEM A   3       7.000   8.000   9.000  1.00  0.00",
        "ATOM      4 HG21 THR A   4       1.000   1.000   1.000  1.00  0.00"])
    seed("pdb", "crlf.pdb", il2[:6], end="\r\n")
    seed("pdb", "broken_short.pdb", il2[:3] + [il2[3][:40]])
    seed("pdb", "broken_coord.pdb", il2[:3] + [il2[3][:38] + "  abcde " + il2[3][46:]])

    # ------------------------------------------------------------------ PQR
    pqr = lines_of(os.path.join(data, "adk_open.pqr"))
    atoms = [l for l in pqr if l.startswith(("ATOM", "HETATM"))]
    seed("pqr", "adk_open.pqr", [l for l in pqr if l.startswith("REMARK")][:8] + atoms[:30] + atoms[-3:] +
         ["TER", "END"])
    seed("pqr", "chain.pqr", ["ATOM      1  N    MET A   1     -11.921   26.307   10.410 -0.3000 1.8500",
                              "HETATM10001  NA    NA B   2       1.0   2.0   3.0  1.0000 2.2700"])
    seed("pqr", "broken_fields.pqr", atoms[:2] + [" ".join(atoms[2].split()[:-1])])
    seed("pqr", "broken_radius.pqr", [" ".join(atoms[0].split()[:-1] + ["-1.0"])])

    # ------------------------------------------------------------------ GRO
    with bz2.open(os.path.join(data, "bigbox.gro.bz2"), "rb") as f:
        gro = f.read().decode("latin-1").splitlines()
    atoms = gro[2:-1]
    seed("gro", "bigbox.gro", [gro[0], "%5d" % 24] + atoms[:21] + atoms[-3:] + [gro[-1]])
    frame = lambda t, dx: ["water t= %g step= %d" % (t, int(t * 500)), " 6"] + [
        "%s%8.3f%8.3f%8.3f%8.4f%8.4f%8.4f" % (l[:20], float(l[20:28]) + dx, float(l[28:36]),
                                              float(l[36:44]), 0.1, -0.2, 0.3) for l in atoms[:6]] + \
        ["   1.00000   1.00000   1.00000   0.0 0.0 0.5 0.0 0.5 0.0"]
    seed("gro", "frames.gro", frame(0.0, 0.0) + frame(2.5, 1.0) + [""])
    seed("gro", "broken_count.gro", [gro[0], "5"] + atoms[:4] + [gro[-1]])
    seed("gro", "broken_short.gro", [gro[0], "3"] + atoms[:2] + [atoms[2][:30], gro[-1]])

    # ------------------------------------------------------------------ XYZ (from il2.pdb)
    def xyz(records, comment):
        return ["%d" % len(records), comment] + [
            "%-2s %s %s %s" % (l[76:78].strip(), l[30:38].strip(), l[38:46].strip(), l[46:54].strip())
            for l in records]
    seed("xyz", "il2.xyz", xyz(il2[:20], "il2.pdb as XYZ"))
    if len(sys.argv) > 3:
        os.makedirs(sys.argv[3], exist_ok=True)
        with open(os.path.join(sys.argv[3], "il2.xyz"), "w") as f:
            f.write("\n".join(xyz(il2, "il2.pdb as XYZ")) + "\n")
    seed("xyz", "frames.xyz", xyz(il2[:4], "frame 0") + xyz(il2[:7], "frame 1") + xyz(il2[:2], "frame 2") +
         ["", ""])
    seed("xyz", "symbols.xyz", ["4", "", "c 0 0 0", "8 1 0 0", "Na 2 0 0", "Xx 3 0 0 extra"])
    seed("xyz", "broken_count.xyz", xyz(il2[:3], "x")[:4] + xyz(il2[:3], "y"))
    seed("xyz", "broken_coord.xyz", ["2", "", "C 1.0 x2 3.0", "C 1 2 3"])

    # ------------------------------------------------------------------ LAMMPS dump
    dump = lines_of(os.path.join(data, "drum.lammpstrj"))
    starts = [i for i, l in enumerate(dump) if l.startswith("ITEM: TIMESTEP")]
    frames = []
    for k, s in enumerate(starts[:2]):
        head = dump[s:s + 9]  # TIMESTEP, value, NUMBER OF ATOMS, value, BOX BOUNDS + 3, ATOMS
        n = min(int(head[3]), 6)
        frames += head[:3] + [str(n)] + head[4:] + dump[s + 9:s + 9 + n]
    seed("lammpsdump", "drum.lammpstrj", frames)
    head = ["ITEM: TIMESTEP", "100", "ITEM: NUMBER OF ATOMS", "2", "ITEM: BOX BOUNDS pp pp ff",
            "0 30", "0 30", "0 50"]
    seed("lammpsdump", "diameter.lammpstrj", head + ["ITEM: ATOMS z diameter y id x element",
                                                     "1 0.5 2 1 3 C", "4 0.25 5 2 6 Na"])
    seed("lammpsdump", "scaled.lammpstrj", head + ["ITEM: ATOMS id type xs ys zs vx", "1 1 0.1 0.2 0.3 1",
                                                   "2 1 0.5 0.5 0.5 2"])
    seed("lammpsdump", "triclinic.lammpstrj", ["ITEM: TIMESTEP", "0", "ITEM: TIME", "0.5", "ITEM: NUMBER OF ATOMS",
                                               "1", "ITEM: BOX BOUNDS xy xz yz pp pp pp", "0 12 2", "0 10 0",
                                               "0 10 0", "ITEM: ATOMS xsu ysu zsu", "0.5 0.5 0.5"])
    seed("lammpsdump", "general.lammpstrj", ["ITEM: TIMESTEP", "0", "ITEM: NUMBER OF ATOMS", "1",
                                             "ITEM: BOX BOUNDS abc origin pp pp pp", "1 0 0 0", "0 1 0 0",
                                             "0 0 1 0", "ITEM: ATOMS id x y z radius", "1 0 0 0 1"])
    seed("lammpsdump", "decreasing.lammpstrj", head + ["ITEM: ATOMS x y z", "1 2 3", "4 5 6"] +
         ["ITEM: TIMESTEP", "50"] + head[2:] + ["ITEM: ATOMS x y z", "1 2 3", "4 5 6"])
    seed("lammpsdump", "broken_truncated.lammpstrj", head + ["ITEM: ATOMS x y z", "1 2 3"])
    seed("lammpsdump", "broken_columns.lammpstrj", head + ["ITEM: ATOMS x y z", "1 2 3", "4 5"])

    # ------------------------------------------------------------------ LAMMPS data
    ld = lines_of(os.path.join(data, "data.powerlaw"))
    a = ld.index("Atoms # sphere")
    v = ld.index("Velocities")
    seed("lammpsdata", "data.powerlaw", [ld[0], "", "8 atoms"] + ld[3:a + 2] + ld[a + 2:a + 10] + ["", "Velocities", ""] +
         ld[v + 2:v + 10])
    seed("lammpsdata", "tilt.data", ["title", "2 atoms", "1 atom types", "0 10 xlo xhi", "0 10 ylo yhi",
                                     "0 10 zlo zhi", "1 0 0 xy xz yz", "", "Masses", "", "1 1.0", "",
                                     "Atoms", "", "1 1 1.0 1.0 1 2 3", "2 1 2.0 1.0 4 5 6 # comment"])
    seed("lammpsdata", "broken_style.data", ["title", "1 atoms", "", "Atoms # full", "", "1 1 1 1 1 1 1"])
    seed("lammpsdata", "broken_truncated.data", ["title", "3 atoms", "", "Atoms # sphere", "", "1 1 1 1 1 1 1"])

    for fmt, files in seeds.items():
        d = os.path.join(out, fmt)
        os.makedirs(d, exist_ok=True)
        for name, content in files.items():
            with open(os.path.join(d, name), "wb") as f:
                f.write(content)
    return 0


if __name__ == "__main__":
    sys.exit(main())
