"""ParaView (pvbatch/pvpython): the "Particle AO" representation's AO from turned cameras (issue 13,
item 1: interactive rotation, then still).

il2.pdb shown as "Particle AO", AO Only (grey = A), 200x200. The camera is turned as a user drags
it: small steps of Azimuth, Elevation and Roll, an interactive render after each (LODThreshold 0,
so that ParaView would switch to its LOD actor's mapper if the representation let it), then a
still render. At each stop (VIEWS) the representation's A (GetAOImage of the mapper the actor
draws with) is compared, over the covered pixels, with
  - the same A right after the last interactive render (the interactive frame is the full AO),
  - the serial particleao.vtkParticleAOMapper in its own window with a copy of the camera
    (Cone Traced: the same algorithm, so the same A up to float rounding),
  - the Embree reference (Testing/Reference/reference_ao.py, 1024 rays per pixel): mean A and RMSE
    within CONE_MEAN, CONE_RMSE (Cone Traced: its approximation) and RAY_MEAN, RAY_RMSE (Ray Cast,
    1024 rays: its own noise and the reference's). The camera bug of issue 13 moved the mean by
    0.2 from Azimuth 30 on.
A failed check or any VTK error/warning (ctest's FAIL_REGULAR_EXPRESSION) fails the test.
"""
import os
import sys

import numpy as np
from paraview.simple import CreateView, Delete, GetActiveCamera, LoadPlugin, OpenDataFile, Render, Show

LoadPlugin(os.environ["PARTICLEAO_PLUGIN"], remote=False, ns=globals())
import particleao  # noqa: E402  before the first GetClientSideObject()
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Reference"))
import reference_ao  # noqa: E402
from particleao_testing import ao_image, check, exit_status  # noqa: E402

PDB = os.path.join(os.environ["PARTICLEAO_DATA"], "il2.pdb")
REFERENCE = os.environ["PARTICLEAO_REFERENCE_AO"]
SIZE = [200, 200]
# Each stop: the turn from the previous one (degrees of Azimuth, Elevation, Roll), dragged in STEPS.
VIEWS = [(30, 0, 0), (40, 50, 40), (100, -60, 75)]
STEPS = 4
# Measured on this machine (llvmpipe; the printed table has every stop's numbers):
SERIAL_RMSE = 0.005  # Cone Traced, representation vs serial mapper: measured 0.0000
# Cone Traced (defaults: the near field's quarters, 9 cones): measured 2026-12-24 RMSE
# 0.0249-0.0259 and mean A 0.0036-0.0059 below the reference's (the first defaults with a near
# field: 0.043-0.045 and 0.020-0.026; cones only: 0.061-0.067): the far field's pyramid makes
# compact molecules a little too dark (TestAOAccuracy.py). The bars leave 40 % above the RMSE
# measured; a camera bug of issue 13's kind (mean moved by 0.2) fails them by far.
CONE_MEAN = 0.015    # Cone Traced (defaults) |mean A - reference's|
CONE_RMSE = 0.035    # Cone Traced (defaults) vs reference
RAY_MEAN = 0.01      # Ray Cast 1024 rays |mean A - reference's|: measured 0.0003
RAY_RMSE = 0.02      # Ray Cast 1024 rays vs reference (1024 rays): measured 0.0136


def compared(A, B):
    """(mean A, mean B, RMSE, share of pixels covered in one only) over the pixels both cover."""
    both = np.isfinite(A) & np.isfinite(B)
    return (float(A[both].mean()), float(B[both].mean()),
            float(np.sqrt(np.mean((A[both] - B[both]) ** 2))),
            float(np.mean(np.isfinite(A) != np.isfinite(B))))


# The particles, for the serial mapper and the reference.
pdb = particleao.vtkParticlePDBReader()
pdb.SetFileName(PDB)
pdb.Update()
particles = pdb.GetOutput()
spheres = np.hstack([vtk_to_numpy(particles.GetPoints().GetData()),
                     vtk_to_numpy(particles.GetPointData().GetArray("radius"))[:, None]])


def serial_ao(camera, mode):
    """A of the serial mapper (defaults, AO only) in its own window, through a copy of `camera`."""
    mapper = particleao.vtkParticleAOMapper()
    mapper.SetInputData(particles)
    mapper.SetAOOnly(True)
    getattr(mapper, "SetAOModeTo" + mode)()
    serial = particleao.OffscreenView(mapper, SIZE)
    serial.renderer.GetActiveCamera().DeepCopy(camera)
    serial.window.Render()
    A = ao_image(mapper)
    serial.window.Finalize()
    return A


view = CreateView("RenderView")
view.ViewSize = SIZE
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]
view.UseFXAA = 0
view.LODThreshold = 0.0  # interactive renders would use the LOD actor's mapper if allowed
display = Show(OpenDataFile(PDB), view)
display.SetRepresentationType("Particle AO")
display.ColorArrayName = ["POINTS", ""]
display.AOMode = "Cone Traced"
display.AOOnly = 1
view.ResetCamera()
Render(view)
actor = display.GetClientSideObject().GetActiveRepresentation().GetActor()
mapper = actor.GetMapper()
lod = actor.GetLODMapper()
check(mapper.GetClassName() == "vtkParticleAOMapper", f"the actor draws with {mapper.GetClassName()}")
camera = GetActiveCamera()  # turned as a user turns it (a wrapper that keeps the proxy in step)
vtk_camera = view.GetClientSideObject().GetActiveCamera()  # the vtkCamera it turns, to copy
R = mapper.GetAORadiusUsed()

print("| stop | turn (az, el, roll) | mean A | reference | RMSE vs reference | RMSE vs serial | "
      "interactive vs still |")
print("|---|---|---|---|---|---|---|")
references = []
for stop, turn in enumerate(VIEWS):
    for _ in range(STEPS):
        camera.Azimuth(turn[0] / STEPS)
        camera.Elevation(turn[1] / STEPS)
        camera.Roll(turn[2] / STEPS)
        camera.OrthogonalizeViewUp()
        view.InteractiveRender()
    interactive = ao_image(actor.GetMapper())
    view.StillRender()
    A = ao_image(mapper)
    stop_camera = reference_ao.camera_of(vtk_camera)
    ref, _, _ = reference_ao.reference_image(REFERENCE, spheres, stop_camera, SIZE, R, 32)
    references.append(ref)
    mean, ref_mean, rmse, mismatch = compared(A, ref)
    _, _, serial_rmse, serial_mismatch = compared(A, serial_ao(vtk_camera, "ConeTraced"))
    _, _, still_rmse, still_mismatch = compared(interactive, A)
    name = f"stop {stop} (turned by {turn})"
    print(f"| {stop} | {turn} | {mean:.4f} | {ref_mean:.4f} | {rmse:.4f} | {serial_rmse:.4f} | "
          f"{still_rmse:.4f} |", flush=True)
    check(still_rmse == 0.0 and still_mismatch == 0.0,
          f"{name}: the interactive frame has the still frame's AO")
    check(serial_rmse <= SERIAL_RMSE and serial_mismatch < 0.002,
          f"{name}: Cone Traced as the serial mapper's (RMSE {serial_rmse:.4f} <= {SERIAL_RMSE}, "
          f"{serial_mismatch:.4f} of the pixels covered in one only)")
    check(abs(mean - ref_mean) <= CONE_MEAN and mismatch < 0.002,
          f"{name}: Cone Traced mean A {mean:.4f} within {CONE_MEAN} of the reference's {ref_mean:.4f}")
    check(rmse <= CONE_RMSE, f"{name}: Cone Traced RMSE vs reference {rmse:.4f} <= {CONE_RMSE}")
check(lod.GetNumberOfSceneBuilds() == 0 and mapper.GetNumberOfSceneBuilds() == 1,
      f"one scene, no LOD mapper at work (scene builds: {mapper.GetNumberOfSceneBuilds()}, "
      f"LOD mapper's {lod.GetNumberOfSceneBuilds()})")

# Ray Cast, 1024 rays: dragged back to the last stop (the estimate restarts at every interactive
# render), then still renders until converged.
display.AOMode = "Ray Cast"
display.RaysPerFrame = 32  # more per frame exceeds llvmpipe's loop budget (a warning)
display.TotalRays = 1024
turn = VIEWS[-1]
camera.Azimuth(-turn[0] / 2)
view.InteractiveRender()
for _ in range(STEPS):
    camera.Azimuth(turn[0] / 2 / STEPS)
    view.InteractiveRender()
check(mapper.GetNumberOfAccumulatedRays() == 32, "an interactive render restarts the estimate "
      f"({mapper.GetNumberOfAccumulatedRays()} rays)")
renders = 0
while not mapper.IsConverged() and renders < 64:
    view.StillRender()
    renders += 1
check(mapper.IsConverged() and mapper.GetNumberOfAccumulatedRays() == 1024,
      f"Ray Cast converged to 1024 rays in {renders} still renders")
A = ao_image(mapper)
back = reference_ao.camera_of(vtk_camera)
if all(np.allclose(back[k], stop_camera[k], rtol=0, atol=1e-9) for k in ("eye", "focal", "up")):
    ref = references[-1]  # the camera is back at the last stop: its reference image
else:
    ref, _, _ = reference_ao.reference_image(REFERENCE, spheres, back, SIZE, R, 32)
mean, ref_mean, rmse, mismatch = compared(A, ref)
print(f"Ray Cast 1024 rays at stop {len(VIEWS) - 1}: mean A {mean:.4f}, reference {ref_mean:.4f}, "
      f"RMSE {rmse:.4f}", flush=True)
check(abs(mean - ref_mean) <= RAY_MEAN and mismatch < 0.002,
      f"Ray Cast mean A {mean:.4f} within {RAY_MEAN} of the reference's {ref_mean:.4f}")
check(rmse <= RAY_RMSE, f"Ray Cast RMSE vs reference {rmse:.4f} <= {RAY_RMSE}")

# pvbatch (ParaView 5.11) segfaults in sys.exit() while a render view is alive.
Delete(view)
del view

sys.exit(exit_status())
