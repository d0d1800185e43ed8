"""particleao.TrajectoryReader: molecular-dynamics topology + trajectory files as VTK time steps,
read through MDAnalysis (python3-mdanalysis: GRO, TPR, PSF, PDB, ... with XTC, TRR, DCD, NetCDF,
LAMMPS, ...).

The output is what ParticleAO's C++ readers give: a vtkPolyData with points (double, **Å**:
MDAnalysis converts every format to Å, e.g. GRO/XTC nm x 10), one vertex cell per atom, and
point data "radius" (double, Å), "element" (int, atomic number, 0 = unknown), "id" (int, the
topology's atom ids), "residue" (int, resid), "atom_name", "residue_name", "segment_name"
(strings). Field data "cell" (a, b, c in Å, alpha, beta, gamma in degrees) where the frame has
a box.

Elements: the topology's own where it has them (PDB element column, ...), else MDAnalysis's
guess from the atom name (MDAnalysis.topology.guessers.guess_types: "OW" O, "HW1" H, "NA" in
residue "NA+" sodium). Radii: Bondi's van der Waals radii by element, the same table as the C++
readers (Filters/IO/Private/ParticleAOElementRadii.h, mirrored below as BONDI_RADII and checked against the
C++ table by the tests), 1.70 Å where Bondi gives none or the element is unknown; 0 for what
MDAnalysis guesses as "DUMMY", a massless virtual site (TIP4P water's "MW", 0.15 Å from its
oxygen: vtkParticleGROReader, which has no such rule, gives it 1.70 Å).

Time: TIME_STEPS are MDAnalysis's frame times (ts.time, in ps), read once by a pass over the
trajectory when the files change (about 3 ms per frame of 48k atoms for XTC). An update reads
only the frame of UPDATE_TIME_STEP: the last frame whose time is at most the requested time
(to a relative 1e-6: times are often float32 in the file, XTC's 900.00006 is frame 900),
clamped to the first and last, as the C++ readers do. Arrays that do not change between frames
(radius, element, names, ids) are built once per pair of files and shared by every frame.

Files: SetFileName(topology), and SetTrajectoryFileName(trajectory) where the topology file does
not hold the frames (a GRO or PDB file alone is read with its own frame(s)). A FileName that is a
trajectory without topology (.xtc .trr .dcd .nc .ncdf, what ParaView's File > Open passes) takes
its topology from the file next to it with the same stem (adk.xtc: adk.tpr, adk.gro, adk.psf,
adk.pdb, ...). MDAnalysis writes its XTC/TRR frame index next to the trajectory
(.<name>_offsets.npz) the first time.

Errors: one error event (observable like vtkErrorMacro's; printed through vtkOutputWindow when
nobody observes), an empty output, GetErrorCode() = vtkErrorCode.FileFormatError (or
CannotOpenFileError for a missing file). A topology/trajectory pair whose atom counts differ
names both files and both counts.
"""
import os
import warnings

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonCore import vtkCommand, vtkOutputWindow, vtkPoints, vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkDataObject, vtkPolyData
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm, vtkStreamingDemandDrivenPipeline
from vtkmodules.vtkCommonMisc import vtkErrorCode

# Filters/IO/Private/ParticleAOElementRadii.cxx: symbols by atomic number (index) and Bondi (1964) radii (Å).
ELEMENT_SYMBOLS = (
    "", "H", "He", "Li", "Be", "B", "C", "N", "O", "F", "Ne", "Na", "Mg", "Al", "Si", "P", "S",
    "Cl", "Ar", "K", "Ca", "Sc", "Ti", "V", "Cr", "Mn", "Fe", "Co", "Ni", "Cu", "Zn", "Ga", "Ge",
    "As", "Se", "Br", "Kr", "Rb", "Sr", "Y", "Zr", "Nb", "Mo", "Tc", "Ru", "Rh", "Pd", "Ag", "Cd",
    "In", "Sn", "Sb", "Te", "I", "Xe", "Cs", "Ba", "La", "Ce", "Pr", "Nd", "Pm", "Sm", "Eu", "Gd",
    "Tb", "Dy", "Ho", "Er", "Tm", "Yb", "Lu", "Hf", "Ta", "W", "Re", "Os", "Ir", "Pt", "Au", "Hg",
    "Tl", "Pb", "Bi", "Po", "At", "Rn", "Fr", "Ra", "Ac", "Th", "Pa", "U", "Np", "Pu", "Am", "Cm",
    "Bk", "Cf", "Es", "Fm", "Md", "No", "Lr")
BONDI_RADII = {
    "H": 1.20, "He": 1.40, "Li": 1.82, "C": 1.70, "N": 1.55, "O": 1.52, "F": 1.47, "Ne": 1.54,
    "Na": 2.27, "Mg": 1.73, "Si": 2.10, "P": 1.80, "S": 1.80, "Cl": 1.75, "Ar": 1.88, "K": 2.75,
    "Ni": 1.63, "Cu": 1.40, "Zn": 1.39, "Ga": 1.87, "As": 1.85, "Se": 1.90, "Br": 1.85,
    "Kr": 2.02, "Pd": 1.63, "Ag": 1.72, "Cd": 1.58, "In": 1.93, "Sn": 2.17, "Te": 2.06, "I": 1.98,
    "Xe": 2.16, "Pt": 1.72, "Au": 1.66, "Hg": 1.55, "Tl": 1.96, "Pb": 2.02, "U": 1.86}
DEFAULT_RADIUS = 1.70
_NUMBER = {s.upper(): z for z, s in enumerate(ELEMENT_SYMBOLS) if s}
_NUMBER["D"] = 1  # deuterium is hydrogen

# Trajectory formats that hold no topology, and the topology extensions looked for beside them.
TRAJECTORY_ONLY = ("xtc", "trr", "dcd", "nc", "ncdf")
TOPOLOGY_EXTENSIONS = ("tpr", "gro", "psf", "pdb", "prmtop", "parm7", "pqr", "mol2", "data")


def element_number(symbol):
    """Atomic number of an element symbol (any case; "D" = 1); 0 when unknown."""
    return _NUMBER.get(str(symbol).strip().upper(), 0)


def vdw_radius(number):
    """Bondi radius (Å) of an atomic number; DEFAULT_RADIUS where Bondi gives none (and for 0)."""
    symbol = ELEMENT_SYMBOLS[number] if 0 < number < len(ELEMENT_SYMBOLS) else ""
    return BONDI_RADII.get(symbol, DEFAULT_RADIUS)


class TrajectoryError(Exception):
    def __init__(self, message, cannot_open=False):
        Exception.__init__(self, message)
        self.cannot_open = cannot_open


def _one_line(text):
    return " ".join(str(text).split())


def _file_state(path):
    try:
        st = os.stat(path)
        return (path, st.st_size, st.st_mtime_ns)
    except OSError:
        return (path, None, None)


class TrajectoryReader(VTKPythonAlgorithmBase):
    """A VTK source (vtkPolyData): SetFileName(topology), SetTrajectoryFileName(trajectory)."""

    def __init__(self):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=0, nOutputPorts=1, outputType="vtkPolyData")
        self._file_name = None
        self._trajectory_file_name = None
        self._opened_key = None     # the files (and their sizes and times) of the open universe
        self._universe = None
        self._times = []
        self._time_series = False
        self._static = {}           # (begin, end) -> arrays that do not change between frames
        self._error = None          # TrajectoryError of the last open, reported by RequestData
        self._error_code = vtkErrorCode.NoError
        self._current_frame = -1
        self._warnings = []         # MDAnalysis's warnings of the last open, reported once

    # --------------------------------------------------------------------------------- API
    def _set_file_name(self, attribute, name):
        """A file name setter's work: "" and None both mean none; Modified() only on a change."""
        name = name or None
        if name != getattr(self, attribute):
            setattr(self, attribute, name)
            self.Modified()

    def SetFileName(self, name):
        self._set_file_name("_file_name", name)

    def GetFileName(self):
        return self._file_name

    def SetTrajectoryFileName(self, name):
        self._set_file_name("_trajectory_file_name", name)

    def GetTrajectoryFileName(self):
        return self._trajectory_file_name

    def GetNumberOfFrames(self):
        """Frames of the last opened pair (call UpdateInformation() first); 0 after an error."""
        return len(self._times)

    def GetFrameTime(self, frame):
        """MDAnalysis's time (ps) of a frame; 0 out of range."""
        return float(self._times[frame]) if 0 <= frame < len(self._times) else 0.0

    def GetCurrentFrame(self):
        """The frame the last update read (0-based); -1 before the first or after an error."""
        return self._current_frame

    def GetErrorCode(self):
        return self._error_code

    def GetOutput(self):
        """The output vtkPolyData (as vtkPolyDataAlgorithm.GetOutput())."""
        return self.GetOutputDataObject(0)

    def GetUniverse(self):
        """The MDAnalysis Universe of the last opened pair (None before or after an error)."""
        return self._universe

    # ---------------------------------------------------------------------------- opening
    def _files(self):
        """(topology, trajectory or None), with a trajectory-only FileName's topology found."""
        top, traj = self._file_name, self._trajectory_file_name
        if not top:
            raise TrajectoryError("no file name; expected a topology file (SetFileName)", True)
        ext = os.path.splitext(top)[1].lstrip(".").lower()
        if traj is None and ext in TRAJECTORY_ONLY:
            stem = os.path.splitext(top)[0]
            found = [stem + "." + e for e in TOPOLOGY_EXTENSIONS if os.path.isfile(stem + "." + e)]
            if not found:
                raise TrajectoryError(
                    "%s: a .%s trajectory holds no topology, and none was found beside it (%s.{%s}); "
                    "expected the topology as FileName and the trajectory as TrajectoryFileName"
                    % (top, ext, os.path.basename(stem), ",".join(TOPOLOGY_EXTENSIONS)))
            top, traj = found[0], top
        for path in (top, traj):
            if path is not None and not os.path.isfile(path):
                raise TrajectoryError("%s: cannot open the file; expected a readable file" % path, True)
        return top, traj

    def _open(self):
        top, traj = self._files()
        key = (_file_state(top), _file_state(traj) if traj else None)
        if key == self._opened_key and self._universe is not None:
            return
        self._close()
        import MDAnalysis  # here, not at import time: importing MDAnalysis takes ~0.8 s
        from MDAnalysis.topology.guessers import guess_types

        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:
                universe = MDAnalysis.Universe(top, traj) if traj else MDAnalysis.Universe(top)
            except Exception as e:
                pair_error = e
            else:
                pair_error = None
            if pair_error is not None:
                # Which file is at fault: the topology alone, or the pair.
                try:
                    topology = MDAnalysis.Universe(top)
                except Exception as e:
                    raise TrajectoryError("%s: MDAnalysis cannot read it as a topology (%s: %s); "
                                          "expected a topology file MDAnalysis reads (GRO, TPR, PSF, "
                                          "PDB, ...)" % (top, type(e).__name__, _one_line(e)))
                message = _one_line(pair_error)
                if traj and "number of atoms" in message:
                    raise TrajectoryError(
                        "%s does not fit the topology %s: %s; expected a trajectory of the "
                        "topology's %d atoms" % (traj, top, message, topology.atoms.n_atoms))
                raise TrajectoryError("%s: MDAnalysis cannot read it as a trajectory of %s (%s: %s)"
                                      % (traj, top, type(pair_error).__name__, message))
            times = np.array([ts.time for ts in universe.trajectory], dtype=np.float64)
        # Masses MDAnalysis guesses for itself are not used here, and a single frame needs no
        # time step (dt); other warnings are passed on.
        self._warnings = [_one_line(w.message) for w in caught
                          if not issubclass(w.category, DeprecationWarning)
                          and "guess the mass" not in str(w.message)
                          and not (len(times) == 1 and "no dt information" in str(w.message))]

        atoms = universe.atoms
        names = np.asarray(atoms.names, dtype=str)
        symbols = np.asarray(atoms.elements, dtype=str) if hasattr(atoms, "elements") else \
            np.full(len(atoms), "", dtype=str)
        missing = np.char.strip(symbols) == ""
        if missing.any():
            symbols = symbols.astype(object)
            symbols[missing] = guess_types(names[missing])
        numbers = np.array([element_number(s) for s in symbols], dtype=np.int32)
        # MDAnalysis's "DUMMY": a massless virtual site (TIP4P's "MW"), not an atom to draw.
        self._virtual = np.array([str(s).upper() == "DUMMY" for s in symbols], dtype=bool)
        self._universe = universe
        self._times = times
        self._time_series = len(times) > 1
        self._numbers = numbers
        self._opened_key = key
        self._top, self._traj = top, traj

    def _close(self):
        self._universe = None
        self._times = []
        self._time_series = False
        self._static = {}
        self._opened_key = None
        self._warnings = []

    def _static_arrays(self, begin, end):
        """The arrays that are the same in every frame, for atoms [begin, end)."""
        if (begin, end) in self._static:
            return self._static[(begin, end)]
        atoms = self._universe.atoms[begin:end]
        numbers = self._numbers[begin:end]
        arrays = []

        def add(array, name):
            array.SetName(name)
            arrays.append(array)

        radii = np.array([vdw_radius(z) for z in numbers], dtype=np.float64)
        radii[self._virtual[begin:end]] = 0.0
        add(numpy_to_vtk(radii, deep=1), "radius")
        add(numpy_to_vtk(numbers, deep=1), "element")
        add(numpy_to_vtk(np.asarray(atoms.ids, dtype=np.int32), deep=1), "id")
        add(numpy_to_vtk(np.asarray(atoms.resids, dtype=np.int32), deep=1), "residue")
        for attribute, name in (("names", "atom_name"), ("resnames", "residue_name"),
                                ("segids", "segment_name")):
            strings = vtkStringArray()
            values = getattr(atoms, attribute)
            strings.SetNumberOfValues(len(values))
            for i, v in enumerate(values):
                strings.SetValue(i, str(v))
            add(strings, name)
        self._static[(begin, end)] = arrays
        return arrays

    # ---------------------------------------------------------------------------- errors
    def _report(self, kind, message):
        event = vtkCommand.ErrorEvent if kind == "error" else vtkCommand.WarningEvent
        if self.HasObserver(event):
            self.InvokeEvent(event, message)
        elif kind == "error":
            vtkOutputWindow.GetInstance().DisplayErrorText("ERROR: In TrajectoryReader: %s\n" % message)
        else:
            vtkOutputWindow.GetInstance().DisplayWarningText("Warning: In TrajectoryReader: %s\n" % message)

    # ---------------------------------------------------------------------------- pipeline
    def RequestInformation(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        info.Set(vtkAlgorithm.CAN_HANDLE_PIECE_REQUEST(), 1)
        info.Remove(vtkStreamingDemandDrivenPipeline.TIME_STEPS())
        info.Remove(vtkStreamingDemandDrivenPipeline.TIME_RANGE())
        self._error = None
        try:
            self._open()
        except TrajectoryError as e:
            self._close()
            self._error = e
        except Exception as e:  # a library's failure on this file: an error, not a crash
            self._close()
            self._error = TrajectoryError("%s: cannot read the files (%s: %s)"
                                          % (self._file_name, type(e).__name__, _one_line(e)))
        if self._time_series:
            info.Set(vtkStreamingDemandDrivenPipeline.TIME_STEPS(), list(self._times), len(self._times))
            info.Set(vtkStreamingDemandDrivenPipeline.TIME_RANGE(), [self._times[0], self._times[-1]], 2)
        return 1

    def RequestData(self, request, inInfo, outInfo):
        info = outInfo.GetInformationObject(0)
        output = vtkPolyData.GetData(outInfo, 0)
        output.Initialize()
        self._current_frame = -1
        self._error_code = vtkErrorCode.NoError
        if self._error is not None:
            self._report("error", str(self._error))
            self._error_code = (vtkErrorCode.CannotOpenFileError if self._error.cannot_open
                                else vtkErrorCode.FileFormatError)
            return 1
        for w in self._warnings:
            self._report("warning", "%s: %s" % (self._traj or self._top, w))
        self._warnings = []

        index = 0
        if self._time_series and info.Has(vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP()):
            t = info.Get(vtkStreamingDemandDrivenPipeline.UPDATE_TIME_STEP())
            # Frame times are often float32 in the file (XTC: 900.00006 for 900): a relative 1e-6.
            t += 1e-6 * max(1.0, abs(t))
            index = int(np.clip(np.searchsorted(self._times, t, side="right") - 1, 0, len(self._times) - 1))
        try:
            ts = self._universe.trajectory[index]  # seeks: reads this frame only
            positions = ts.positions
        except Exception as e:
            self._report("error", "%s: cannot read frame %d (%s: %s)"
                         % (self._traj or self._top, index, type(e).__name__, _one_line(e)))
            self._error_code = vtkErrorCode.FileFormatError
            return 1

        n = len(positions)
        pieces = info.Get(vtkStreamingDemandDrivenPipeline.UPDATE_NUMBER_OF_PIECES()) \
            if info.Has(vtkStreamingDemandDrivenPipeline.UPDATE_NUMBER_OF_PIECES()) else 1
        piece = info.Get(vtkStreamingDemandDrivenPipeline.UPDATE_PIECE_NUMBER()) if pieces > 1 else 0
        begin, end = n * piece // pieces, n * (piece + 1) // pieces

        points = vtkPoints()
        points.SetData(numpy_to_vtk(np.ascontiguousarray(positions[begin:end], dtype=np.float64), deep=1))
        output.SetPoints(points)
        count = end - begin
        verts = vtkCellArray()
        verts.SetData(numpy_to_vtkIdTypeArray(np.arange(count + 1, dtype=np.int64), deep=1),
                      numpy_to_vtkIdTypeArray(np.arange(count, dtype=np.int64), deep=1))
        output.SetVerts(verts)
        for array in self._static_arrays(begin, end):
            output.GetPointData().AddArray(array)
        if ts.dimensions is not None:
            cell = numpy_to_vtk(np.asarray(ts.dimensions, dtype=np.float64), deep=1)
            cell.SetName("cell")
            output.GetFieldData().AddArray(cell)
        if self._time_series:
            output.GetInformation().Set(vtkDataObject.DATA_TIME_STEP(), float(self._times[index]))
        self._current_frame = index
        return 1
