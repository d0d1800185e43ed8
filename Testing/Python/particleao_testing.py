"""Helpers shared by ParticleAO's Python tests (imported from the tests' own folder)."""
import vtk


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
