"""Helpers shared by ParticleAO's Python tests (imported from the tests' own folder)."""
import numpy as np
import vtk
from vtkmodules.util.numpy_support import numpy_to_vtk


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
