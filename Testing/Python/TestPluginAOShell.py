"""ParaView (pvbatch/pvpython): the "Particle AO" representation inside a closed shell (issue 18's
target "a closed shell one sphere thick gives A <= 0.05 inside", as a ParaView user sees it).

The scene of AO.closed (particleao_testing.closed_shell: a sphere of radius 1 inside a shell of
600 overlapping spheres of radius 0.8 at radius 6), written as a .vtp with a "radius" array and
opened with OpenDataFile. Shown as "Particle AO", AO Mode Cone Traced with the representation's
defaults otherwise, AO Only (grey = A) and AO Radius 8, the camera inside the shell looking at the central sphere. The camera
is then turned as a user drags it: Azimuth, Elevation and Roll in small steps about the central
sphere, an interactive render after each, then a still render. At each stop:
  - the A the representation drew (GetAOImage of the mapper the actor draws with) at the central
    sphere's pixels facing the camera (the image's centre) is at most SHELL_A (exact: 0);
  - the saved screenshot (SaveScreenshot) shows the same there: grey at most SHELL_A * 255.
Control: the cones alone (Near Field Rays 0) see through the shell (A and the screenshot's grey
above CONES_ALONE_A at the first stop), so the scene is the case the near field's extension is for
and the screenshot shows A.
A failed check or any VTK error/warning (ctest's FAIL_REGULAR_EXPRESSION) fails the test.
"""
import os
import sys
import tempfile

import numpy as np
from paraview.simple import (CreateView, Delete, GetActiveCamera, LoadPlugin, OpenDataFile,
                             SaveScreenshot, SetActiveView, Show)

LoadPlugin(os.environ["PARTICLEAO_PLUGIN"], remote=False, ns=globals())
import particleao  # noqa: E402,F401  before the first GetClientSideObject()
import vtk  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from particleao_testing import ao_image, check, closed_shell, exit_status, spheres  # noqa: E402

SIZE = [160, 160]
SHELL_A = 0.05       # issue 18's bar; measured 0.000 (AO.closed: the same defaults in VTK)
CONES_ALONE_A = 0.5  # the cones alone read the shell diluted: measured 0.68 in AO.closed
# Each stop: the turn from the previous one (degrees of Azimuth, Elevation, Roll), in STEPS.
STOPS = [(0, 0, 0), (50, 20, 30), (-120, 45, 70)]
STEPS = 3


def centre_A(A):
    """The largest A over the 5 x 5 pixels at the image's centre (the central sphere there)."""
    h, w = A.shape
    patch = A[h // 2 - 2:h // 2 + 3, w // 2 - 2:w // 2 + 3]
    return float(np.max(patch)) if np.isfinite(patch).all() else float("nan")


def screenshot_grey(view, path):
    """The largest grey (0-255) of the saved screenshot at the image's centre, 5 x 5 pixels."""
    SaveScreenshot(path, view, ImageResolution=SIZE, TransparentBackground=0)
    r = vtk.vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    w, h, _ = r.GetOutput().GetDimensions()
    rgb = vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3]
    return int(rgb[h // 2 - 2:h // 2 + 3, w // 2 - 2:w // 2 + 3].max())


tmp = tempfile.mkdtemp()
path = os.path.join(tmp, "closed-shell.vtp")
writer = vtk.vtkXMLPolyDataWriter()
writer.SetFileName(path)
writer.SetInputData(spheres(*closed_shell()))
check(writer.Write() == 1, "the shell written to %s" % path)

view = CreateView("RenderView")
SetActiveView(view)
view.ViewSize = SIZE
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]
view.UseFXAA = 0
view.LODThreshold = 0.0  # interactive renders would take ParaView's LOD if the representation let it
display = Show(OpenDataFile(path), view)
display.SetRepresentationType("Particle AO")
display.AOMode = "Cone Traced"
display.AOOnly = 1
display.AORadius = 8.0
view.CameraPosition = [0.0, 0.0, 3.5]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraViewAngle = 60.0
actor = display.GetClientSideObject().GetActiveRepresentation().GetActor()

camera = GetActiveCamera()
for k, (azimuth, elevation, roll) in enumerate(STOPS):
    for _ in range(STEPS if k else 0):
        camera.Azimuth(azimuth / STEPS)
        camera.Elevation(elevation / STEPS)
        camera.OrthogonalizeViewUp()
        camera.Roll(roll / STEPS)
        view.InteractiveRender()
    view.StillRender()
    distance = float(np.linalg.norm(camera.GetPosition()))
    A = ao_image(actor.GetMapper())
    got = centre_A(A)
    grey = screenshot_grey(view, os.path.join(tmp, "shell-%d.png" % k))
    check(abs(distance - 3.5) < 1e-6 and np.isfinite(A).all(),
          "stop %d: the camera inside the shell (%.3f from the centre), the shell fills the view" % (k, distance))
    check(got <= SHELL_A, "stop %d (turned %s): A at the central sphere %.4f (exact 0, bar %.2f)" % (
        k, STOPS[k], got, SHELL_A))
    check(grey <= SHELL_A * 255, "stop %d: the screenshot's grey there %d / 255 (bar %d)" % (
        k, grey, int(SHELL_A * 255)))
    if k == 0:
        rays = display.NearFieldRays
        display.NearFieldRays = 0
        view.StillRender()
        alone = centre_A(ao_image(actor.GetMapper()))
        alone_grey = screenshot_grey(view, os.path.join(tmp, "shell-cones-alone.png"))
        check(alone > CONES_ALONE_A and alone_grey > CONES_ALONE_A * 255,
              "control: the cones alone (Near Field Rays 0) see through the shell, A %.3f, grey %d "
              "(both above %.2f)" % (alone, alone_grey, CONES_ALONE_A))
        display.NearFieldRays = rays
        view.StillRender()
# pvbatch (ParaView 5.11) segfaults in sys.exit() while a render view is alive.
Delete(view)
del view

sys.exit(exit_status())
