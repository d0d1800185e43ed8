"""Helpers shared by ParticleAO's Python tests (imported from the tests' own folder)."""
import numpy as np
import vtk
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

FAILURES = []  # what check() found wrong, in order


def check(ok, what):
    """Print one check's outcome; a failed one is kept in FAILURES (the test's exit status).
    Returns `ok`."""
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        FAILURES.append(what)
    return ok


def run_case(namespace, failures, cleanup=None):
    """The test program's main: run the case sys.argv[1] names among the namespace's case_*
    functions, then `cleanup`; print the failures' count; the exit status (2: no such case)."""
    import os
    import sys
    cases = {name[5:]: f for name, f in namespace.items() if name.startswith("case_")}
    if len(sys.argv) != 2 or sys.argv[1] not in cases:
        print(f"usage: {os.path.basename(sys.argv[0])} <case>; cases:", " ".join(cases))
        return 2
    try:
        cases[sys.argv[1]]()
    finally:
        if cleanup:
            cleanup()
    print("failures:", len(failures))
    return 1 if failures else 0


def ao_image(mapper):
    """A vtkParticleAOMapper's A per pixel as float64 (rows from the bottom; NaN: no particle)."""
    a = vtk.vtkFloatArray()
    size = [0, 0]
    assert mapper.GetAOImage(a, size), "no AO image"
    return vtk_to_numpy(a).reshape(size[1], size[0]).astype(np.float64)


class AOWindow:
    """One off-screen window of `size` whose renderer draws `poly` with a vtkParticleAOMapper
    in AO-only mode (its messages collected in `log`)."""

    def __init__(self, poly, size):
        import particleao
        self.mapper = particleao.vtkParticleAOMapper()
        self.mapper.SetInputData(poly)
        self.mapper.SetAOOnly(True)
        self.log = observe(self.mapper)
        self.actor = vtk.vtkActor()
        self.actor.SetMapper(self.mapper)
        self.renderer = vtk.vtkRenderer()
        self.renderer.AddActor(self.actor)
        self.window = vtk.vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.AddRenderer(self.renderer)
        self.window.SetSize(*size)


def observe(obj):
    """Collect an object's error and warning messages (observed: VTK does not print them).
    Returns {"errors": [...], "warnings": [...]}, filled as the object reports."""
    log = {"errors": [], "warnings": []}

    def on(kind):
        def callback(caller, event, calldata):
            log[kind].append(calldata)
        callback.CallDataType = vtk.VTK_STRING
        return callback

    obj.AddObserver("ErrorEvent", on("errors"))
    obj.AddObserver("WarningEvent", on("warnings"))
    return log


def spheres(centres, radii):
    """vtkPolyData of spheres: points (double), one vertex cell each (what the sphere mappers
    draw), and a "radius" point array (double; one value broadcast to all)."""
    centres = np.ascontiguousarray(np.asarray(centres, dtype=np.float64).reshape(-1, 3))
    points = vtk.vtkPoints()
    points.SetData(numpy_to_vtk(centres, deep=True))
    poly = vtk.vtkPolyData()
    poly.SetPoints(points)
    verts = vtk.vtkCellArray()
    for i in range(len(centres)):
        verts.InsertNextCell(1)
        verts.InsertCellPoint(i)
    poly.SetVerts(verts)
    r = numpy_to_vtk(np.broadcast_to(np.asarray(radii, dtype=np.float64), (len(centres),)).copy(), deep=True)
    r.SetName("radius")
    poly.GetPointData().AddArray(r)
    return poly
