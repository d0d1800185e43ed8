"""particleao.TrajectoryReader (MDAnalysis) on Data/adk_oplsaa.gro + adk_oplsaa.xtc (47,681
atoms, 10 frames), against MDAnalysis's own Universe of the same files.
Usage: TestTrajectory.py <case>   (cases: see CASES below; each is its own ctest entry Trajectory.<case>)

The data files are copied to a temporary directory first: MDAnalysis writes its XTC frame index
(.adk_oplsaa.xtc_offsets.npz) next to the trajectory, and the source tree stays clean.
"""
import os
import shutil
import sys
import tempfile

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import particleao
from particleao import trajectory
from particleao_testing import FAILURES, check, observe, run_case  # noqa: E402  (Testing/Python)

DATA = os.environ.get("PARTICLEAO_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))
TMP = tempfile.mkdtemp(prefix="particleao_trajectory_")
STEPS = vtk.vtkStreamingDemandDrivenPipeline.TIME_STEPS()
# Data/SOURCES.md: Bondi radii by element (Å).
BONDI = {"H": 1.20, "C": 1.70, "N": 1.55, "O": 1.52, "S": 1.80, "P": 1.80, "NA": 2.27}
failures = FAILURES  # check() (particleao_testing) records there


def copy(name):
    path = os.path.join(TMP, name)
    if not os.path.exists(path):
        shutil.copy(os.path.join(DATA, name), path)
    return path


def gro_xtc():
    return copy("adk_oplsaa.gro"), copy("adk_oplsaa.xtc")


def universe(*files):
    import MDAnalysis
    return MDAnalysis.Universe(*files)


def new_reader(top, traj=None):
    reader = particleao.TrajectoryReader()
    reader.log = observe(reader)
    reader.SetFileName(top)
    if traj:
        reader.SetTrajectoryFileName(traj)
    return reader


def arr(poly, name):
    a = poly.GetPointData().GetAbstractArray(name)
    if a is None:
        return None
    if isinstance(a, vtk.vtkStringArray):
        return np.array([a.GetValue(i) for i in range(a.GetNumberOfValues())])
    return vtk_to_numpy(a)


def points(poly):
    return vtk_to_numpy(poly.GetPoints().GetData()) if poly.GetPoints() else np.zeros((0, 3))


def check_quiet(label, reader):
    log = reader.log
    check(not log["errors"] and not log["warnings"] and reader.GetErrorCode() == 0,
          "%s: no errors or warnings, error code 0 (%s)" % (label, (log["errors"] + log["warnings"])[:1]))


def case_frames():
    """Time steps = MDAnalysis's frame times; each frame's positions = MDAnalysis's (Å); one
    frame read per update."""
    top, traj = gro_xtc()
    u = universe(top, traj)
    times = [ts.time for ts in u.trajectory]
    reader = new_reader(top, traj)
    reader.UpdateInformation()
    info = reader.GetOutputInformation(0)
    steps = list(info.Get(STEPS)) if info.Has(STEPS) else None
    check(steps == times and len(times) == 10, "TIME_STEPS = MDAnalysis's ts.time of the 10 frames: %s" % steps)
    check(info.Get(vtk.vtkStreamingDemandDrivenPipeline.TIME_RANGE()) == (times[0], times[-1]), "TIME_RANGE")
    # Count the frames MDAnalysis decodes during each update: its XTC reader decodes each frame,
    # sought or iterated, in _read_next_timestep().
    traj_reader = reader.GetUniverse().trajectory
    decoded = []
    original = traj_reader._read_next_timestep

    def counting(*args, **kwargs):
        ts = original(*args, **kwargs)
        decoded.append(ts.frame)
        return ts
    traj_reader._read_next_timestep = counting
    for i in (0, 7, 3, 9, 1):
        decoded.clear()
        reader.UpdateTimeStep(times[i])
        poly = reader.GetOutput()
        want = u.trajectory[i].positions.astype(np.float64)
        check(poly.GetNumberOfPoints() == 47681 and np.array_equal(points(poly), want),
              "frame %d (t = %g ps): 47,681 positions equal MDAnalysis's (float32 -> double, exact)" % (i, times[i]))
        check(decoded == [i], "frame %d: MDAnalysis decoded only frame %d (%s)" % (i, i, decoded))
        check(reader.GetCurrentFrame() == i and
              poly.GetInformation().Get(vtk.vtkDataObject.DATA_TIME_STEP()) == times[i],
              "frame %d: current frame and DATA_TIME_STEP" % i)
        check(poly.GetNumberOfVerts() == 47681, "frame %d: one vertex cell per atom" % i)
        cell = vtk_to_numpy(poly.GetFieldData().GetArray("cell"))
        check(np.allclose(cell, u.trajectory[i].dimensions), "frame %d: cell = MDAnalysis's dimensions" % i)
    traj_reader._read_next_timestep = original
    # Between and beyond the times: the last frame not after it, clamped.
    for t, frame in ((350.0, 3), (900.0, 9), (-5.0, 0), (1e9, 9)):
        reader.UpdateTimeStep(t)
        check(reader.GetCurrentFrame() == frame, "t = %g: frame %d (got %d)" % (t, frame, reader.GetCurrentFrame()))
    check(np.array_equal(points(reader.GetOutput()), u.trajectory[9].positions.astype(np.float64)),
          "t = 1e9: frame 9's positions")
    check_quiet("frames", reader)


def case_radii():
    """Radii by element: MDAnalysis's guessed elements, Bondi's table (SOURCES.md); the Python
    table is the C++ readers' table."""
    top, traj = gro_xtc()
    reader = new_reader(top, traj)
    reader.Update()
    poly = reader.GetOutput()
    from MDAnalysis.topology.guessers import guess_types
    u = universe(top)
    guessed = guess_types(u.atoms.names)
    want = np.array([0.0 if g == "DUMMY" else BONDI.get(g, 1.70) for g in guessed])
    check(np.array_equal(arr(poly, "radius"), want),
          "radius = Bondi radius of MDAnalysis's guessed element, 0 for virtual sites (%s)" % sorted(set(guessed)))
    names = np.asarray(u.atoms.names)
    r = arr(poly, "radius")
    check(set(r[names == "OW"]) == {1.52} and set(r[names == "HW1"]) == {1.20} and set(r[names == "MW"]) == {0.0},
          "water: OW 1.52, HW1 1.20, MW (TIP4P virtual site) 0")
    na = (names == "NA") & (np.asarray(u.atoms.resnames) == "NA+")
    check(na.sum() == 4 and set(r[na]) == {2.27} and set(arr(poly, "element")[na]) == {11},
          "the 4 Na+ ions: sodium, 2.27 Å (vtkParticleGROReader's name rule makes them nitrogen)")
    # The mirrored table against the C++ one: one PDB atom per element symbol (element column).
    symbols = trajectory.ELEMENT_SYMBOLS[1:]
    lines = ["HETATM%5d  X   UNK A   1       0.000   0.000   0.000  1.00  0.00          %2s"
             % (i + 1, s.upper()) for i, s in enumerate(symbols)]
    path = os.path.join(TMP, "elements.pdb")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\nEND\n")
    pdb = particleao.vtkParticlePDBReader()
    pdb.SetFileName(path)
    pdb.Update()
    cxx_z = arr(pdb.GetOutput(), "element")
    cxx_r = arr(pdb.GetOutput(), "radius")
    py_z = np.array([trajectory.element_number(s) for s in symbols])
    py_r = np.array([trajectory.vdw_radius(z) for z in py_z])
    check(len(cxx_z) == len(symbols) and np.array_equal(cxx_z, py_z) and np.array_equal(cxx_r, py_r),
          "Python table = C++ table (vtkParticlePDBReader) for all %d elements (%d radii differ)"
          % (len(symbols), int((cxx_r != py_r).sum()) if len(cxx_r) == len(py_r) else -1))
    check_quiet("radii", reader)


def case_arrays_units():
    """Names, residues, segments as arrays; GRO nm read as Å (x 10 of vtkParticleGROReader)."""
    top, traj = gro_xtc()
    u = universe(top, traj)
    reader = new_reader(top, traj)
    reader.Update()
    poly = reader.GetOutput()
    a = u.atoms
    for name, values in (("atom_name", a.names), ("residue_name", a.resnames),
                         ("segment_name", a.segids), ("residue", a.resids), ("id", a.ids)):
        check(np.array_equal(arr(poly, name), np.asarray(values)), "%s = MDAnalysis's" % name)
    # The topology alone: the GRO file's own coordinates, in Å.
    alone = new_reader(top)
    alone.Update()
    gro = particleao.vtkParticleGROReader()
    gro.SetFileName(top)
    gro.Update()
    nm = points(gro.GetOutput())
    check(not alone.GetOutputInformation(0).Has(STEPS), "GRO alone: one frame, no time steps")
    check(np.allclose(points(alone.GetOutput()), 10.0 * nm, rtol=0, atol=1e-4),
          "GRO alone: positions = vtkParticleGROReader's x 10 (nm -> Å), to float rounding")
    check_quiet("arrays", reader)
    check_quiet("GRO alone", alone)


def check_error(label, reader, words, code=vtk.vtkErrorCode.FileFormatError):
    reader.log["errors"].clear()
    reader.Update()
    poly = reader.GetOutput()
    message = " ".join(reader.log["errors"])
    check(len(reader.log["errors"]) == 1 and all(w in message for w in words),
          "%s: one error with %s: %s" % (label, list(words), message))
    check(poly.GetNumberOfPoints() == 0 and poly.GetNumberOfCells() == 0, "%s: empty output" % label)
    check(reader.GetErrorCode() == code, "%s: error code %d" % (label, reader.GetErrorCode()))
    check(not reader.GetOutputInformation(0).Has(STEPS), "%s: no time steps" % label)


def case_errors():
    top, traj = gro_xtc()
    pqr = copy("adk_open.pqr")
    reader = new_reader(pqr, traj)
    check_error("PQR topology (3,341 atoms) + XTC (47,681)", reader,
                [traj, pqr, "3341", "47681", "does not fit"])
    # The same reader, the right topology: reads again.
    reader.SetFileName(top)
    reader.log["errors"].clear()
    reader.Update()
    check(reader.GetOutput().GetNumberOfPoints() == 47681 and reader.GetErrorCode() == 0,
          "after the bad pair, the good pair reads (47,681 points, error code 0)")
    check_error("missing trajectory", new_reader(top, os.path.join(TMP, "missing.xtc")),
                ["missing.xtc", "cannot open"], vtk.vtkErrorCode.CannotOpenFileError)
    junk = os.path.join(TMP, "junk.xtc")
    with open(junk, "wb") as f:
        f.write(b"not an xtc file at all\n" * 10)
    check_error("a trajectory that is not XTC", new_reader(top, junk), ["junk.xtc", top])
    lonely = os.path.join(TMP, "lonely.xtc")
    shutil.copy(traj, lonely)
    check_error("XTC without a topology beside it", new_reader(lonely), ["lonely.xtc", "no topology", "lonely.{tpr,gro"])
    bad_top = os.path.join(TMP, "bad.gro")
    with open(bad_top, "w") as f:
        f.write("title\nnot a count\n")
    check_error("a topology MDAnalysis cannot read", new_reader(bad_top, traj), ["bad.gro", "topology"])


def case_sibling():
    """A trajectory as FileName (ParaView's File > Open) takes the topology with its stem."""
    top, traj = gro_xtc()
    reader = new_reader(traj)
    reader.UpdateInformation()
    reader.UpdateTimeStep(reader.GetFrameTime(5))
    u = universe(top, traj)
    check(reader.GetNumberOfFrames() == 10 and reader.GetCurrentFrame() == 5 and
          np.array_equal(points(reader.GetOutput()), u.trajectory[5].positions.astype(np.float64)),
          "adk_oplsaa.xtc alone: adk_oplsaa.gro beside it, frame 5 = MDAnalysis's")
    check_quiet("sibling", reader)


def case_pieces():
    """Piece p of n (MPI ranks under pvbatch): the atoms [p N / n, (p + 1) N / n) of the frame,
    with their arrays."""
    top, traj = gro_xtc()
    u = universe(top, traj)
    n = u.atoms.n_atoms
    reader = new_reader(top, traj)
    reader.UpdateInformation()
    got = []
    for piece in range(3):
        reader.UpdatePiece(piece, 3, 0)
        reader.UpdateTimeStep(reader.GetFrameTime(4))
        poly = reader.GetOutput()
        begin, end = n * piece // 3, n * (piece + 1) // 3
        check(np.array_equal(points(poly), u.trajectory[4].positions[begin:end].astype(np.float64)) and
              np.array_equal(arr(poly, "id"), u.atoms.ids[begin:end]) and poly.GetNumberOfVerts() == end - begin,
              "frame 4, piece %d of 3: atoms [%d, %d) with their ids" % (piece, begin, end))
        got.append(poly.GetNumberOfPoints())
    check(sum(got) == n, "the 3 pieces hold the %d atoms once (%s)" % (n, got))
    check_quiet("pieces", reader)


if __name__ == "__main__":
    sys.exit(run_case(globals(), failures, lambda: shutil.rmtree(TMP, ignore_errors=True)))
