"""ParaView (pvbatch): the plugin's formats through libraries (issue 17), as a user opens them.

- File > Open of 4x8u.pdbx and of a gzipped copy (.cif.gz) picks "ParticleAO mmCIF Reader"
  (gemmi): 60 atoms;
- File > Open of adk_oplsaa.xtc picks "ParticleAO Trajectory Reader" (MDAnalysis), which takes
  adk_oplsaa.gro beside it: its TimestepValues are MDAnalysis's frame times; shown as "Particle
  AO" (Cone Traced), the animation scene goes through two time steps (Play's steps: the first
  time, then GoToNext), and at each the data ParaView fetched are MDAnalysis's positions of that
  frame and the screenshot is a new image (the AO follows the frame).
A failed check, or any VTK error/warning (ctest's FAIL_REGULAR_EXPRESSION), fails the test.
"""
import os
import shutil
import sys
import tempfile

import numpy as np
from paraview import servermanager
from paraview.simple import (Delete, GetActiveViewOrCreate, GetAnimationScene, LoadPlugin, OpenDataFile,
                             Render, ResetCamera, SaveScreenshot, Show)

LoadPlugin(os.environ["PARTICLEAO_PLUGIN"], remote=False, ns=globals())
import particleao  # noqa: E402,F401  before the first GetClientSideObject()
import vtk  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from particleao_testing import FAILURES, check  # noqa: E402

DATA = os.environ["PARTICLEAO_DATA"]
TMP = tempfile.mkdtemp(prefix="particleao_pv_trajectory_")


def screenshot(view, name):
    path = os.path.join(TMP, name + ".png")
    SaveScreenshot(path, view, ImageResolution=[240, 240], TransparentBackground=0)
    png = vtk.vtkPNGReader()
    png.SetFileName(path)
    png.Update()
    return vtk_to_numpy(png.GetOutput().GetPointData().GetScalars()).astype(np.int32)


try:
    cif = OpenDataFile(os.path.join(DATA, "4x8u.pdbx"))
    cif.UpdatePipeline()
    check(cif.GetXMLName() == "ParticleMMCIFReader" and cif.GetDataInformation().GetNumberOfPoints() == 60,
          "4x8u.pdbx: %s, %d points" % (cif.GetXMLName(), cif.GetDataInformation().GetNumberOfPoints()))
    import gzip
    with open(os.path.join(DATA, "4x8u.pdbx"), "rb") as src, gzip.open(os.path.join(TMP, "4x8u.cif.gz"), "wb") as dst:
        shutil.copyfileobj(src, dst)
    gz = OpenDataFile(os.path.join(TMP, "4x8u.cif.gz"))
    gz.UpdatePipeline()
    check(gz.GetXMLName() == "ParticleMMCIFReader" and gz.GetDataInformation().GetNumberOfPoints() == 60,
          "4x8u.cif.gz: %s, %d points" % (gz.GetXMLName(), gz.GetDataInformation().GetNumberOfPoints()))

    # A copy: MDAnalysis writes its XTC index beside the trajectory.
    for name in ("adk_oplsaa.gro", "adk_oplsaa.xtc"):
        shutil.copy(os.path.join(DATA, name), TMP)
    import MDAnalysis
    u = MDAnalysis.Universe(os.path.join(TMP, "adk_oplsaa.gro"), os.path.join(TMP, "adk_oplsaa.xtc"))
    times = [ts.time for ts in u.trajectory]

    reader = OpenDataFile(os.path.join(TMP, "adk_oplsaa.xtc"))
    check(reader.GetXMLName() == "ParticleTrajectoryReader", "adk_oplsaa.xtc opens with %s" % reader.GetXMLName())
    check(list(reader.TimestepValues) == times, "TimestepValues = MDAnalysis's times (%d)" % len(times))

    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [240, 240]
    display = Show(reader, view)
    display.SetRepresentationType("Particle AO")
    display.AOMode = "Cone Traced"
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = times[0]
    ResetCamera(view)
    images = []
    for step in range(2):
        if step:
            scene.GoToNext()
        t = view.ViewTime
        frame = times.index(t) if t in times else -1
        Render(view)
        data = servermanager.Fetch(reader)
        got = vtk_to_numpy(data.GetPoints().GetData())
        check(frame == step, "step %d: view time %g is frame %d" % (step, t, frame))
        check(np.array_equal(got, u.trajectory[step].positions.astype(np.float64)),
              "step %d: ParaView's data = MDAnalysis's positions of frame %d" % (step, step))
        images.append(screenshot(view, "step%d" % step))
        check(images[-1].std() > 5, "step %d: the screenshot shows the particles (grey std %.1f)"
              % (step, images[-1].std()))
    changed = np.abs(images[1] - images[0]).max(axis=1) > 8
    check(changed.mean() > 0.01, "the second step's image differs from the first (%.1f %% of pixels)"
          % (100 * changed.mean()))
    # pvbatch 5.11 fails at exit while a render view is alive (as in TestPluginAORepresentation).
    Delete(view)
    del view
finally:
    shutil.rmtree(TMP, ignore_errors=True)

print("failures:", len(FAILURES))
sys.exit(1 if FAILURES else 0)
