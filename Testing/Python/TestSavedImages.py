"""Saved images keep what converged (issue 13, item 4).

A converged Ray Cast estimate (IsConverged(), GetNumberOfAccumulatedRays() == TotalRays) must be
what a saved image holds, not the one frame of rays that a restart would give. Three ways a user
saves, each its own case (TestSavedImages.py <case>):

  window_to_image   VTK: vtkWindowToImageFilter on the window (it re-renders), then vtkPNGWriter
  cli               python3 -m particleao render ... --ao ray --ao-only -o a.png
  screenshot        pvpython/pvbatch: SaveScreenshot of the plugin's "Particle AO" representation,
                    at the view's resolution (the estimate goes on), with ParaView's default view
                    settings (FXAA, orientation axes), and at another resolution (see below)

Each image is AO only (grey = A), from a turned camera (Azimuth 30, Elevation 20) on il2.pdb, with
TotalRays 64: a converged A is k/64, so the PNG has up to 65 grey levels; one frame of R rays has
at most R + 1. Checked: the rays are still TotalRays after saving, the grey levels over the
covered pixels are many (> LEVELS), and the PNG's grey / 255 against the mapper's GetAOImage()
has RMSE <= RMSE_8BIT (8-bit rounding is 0.29/255 RMS). The CLI's mapper is out of reach: its
PNG is compared with the same scene rendered here as the CLI renders it.

At another resolution than the view's, ParaView's SaveScreenshot resizes the view and renders it
once (vtkSMRenderViewProxy::RenderForImageCapture: one StillRender, no progressive loop); the
viewport changed, so the estimate restarts. The representation turns the mapper's
ConvergeInOneRender on while the view captures, so that one render adds every ray up to
TotalRays: the PNG at the other size is converged too (checked, as the others). The case also
checks ViewSize set to the resolution, rendered until converged, saved at that resolution.
"""
import os
import subprocess
import sys
import tempfile

import numpy as np

from particleao_testing import ao_image, check, exit_status

DATA = os.environ.get("PARTICLEAO_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))
PDB = os.path.join(DATA, "il2.pdb")
SIZE = 200
TOTAL = 64
PER_FRAME = 4
AZIMUTH, ELEVATION = 30.0, 20.0
LEVELS = TOTAL // 2  # measured 65 (all of k/64); a restarted frame has at most PER_FRAME + 1
RMSE_8BIT = 1.5 / 255  # measured 0.26-0.27/255; restarted: 50.8/255 (4 rays), 36.6/255 (8, cli)
TMP = tempfile.mkdtemp()


def read_png(path):
    """Red channel of a PNG as float, rows from the bottom."""
    import vtk
    from vtkmodules.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, 0].astype(float)


def compare(name, grey, A, rays, total=TOTAL):
    """The checks of every saved image: rays kept (rays None: the saver's mapper is out of reach),
    many grey levels, grey = A."""
    covered = np.isfinite(A)
    check(grey.shape == A.shape, f"{name}: PNG {grey.shape} has the AO image's size {A.shape}")
    if grey.shape != A.shape:
        return
    levels = len(np.unique(grey[covered]))
    rmse = float(np.sqrt(np.mean((grey[covered] / 255.0 - A[covered]) ** 2)))
    print(f"{name}: {'?' if rays is None else rays} rays accumulated after saving, {levels} grey "
          f"levels over {covered.sum()} covered pixels, RMSE(PNG / 255, A) = {rmse * 255:.2f}/255")
    if rays is not None:
        check(rays == total, f"{name}: the estimate kept its {total} rays ({rays})")
    check(levels > LEVELS, f"{name}: {levels} grey levels > {LEVELS} (converged, not one frame)")
    check(rmse <= RMSE_8BIT, f"{name}: the PNG is the converged A (RMSE {rmse * 255:.2f}/255 "
                             f"<= {RMSE_8BIT * 255:.1f}/255)")


def vtk_scene(background=(0.0, 0.0, 0.0), zoom=1.0, resolution=None):
    """il2.pdb drawn by a Ray Cast, AO-only mapper from the turned camera: (window, mapper)."""
    import particleao
    reader = particleao.vtkParticlePDBReader()
    reader.SetFileName(PDB)
    mapper = particleao.vtkParticleAOMapper()
    mapper.SetInputConnection(reader.GetOutputPort())
    mapper.SetAOModeToRayCast()
    mapper.SetAOOnly(True)
    mapper.SetTotalRays(TOTAL)
    mapper.SetRaysPerFrame(PER_FRAME)
    if resolution:
        mapper.SetVoxelResolution(resolution)
    view = particleao.OffscreenView(mapper, (SIZE, SIZE), background=background)
    view.turn(AZIMUTH, ELEVATION, zoom=zoom)
    return view.window, mapper


def case_window_to_image():
    import vtk
    window, mapper = vtk_scene()
    renders = 0
    while not mapper.IsConverged() and renders < 2 * TOTAL:
        window.Render()
        renders += 1
    check(mapper.IsConverged() and renders == TOTAL // PER_FRAME,
          f"converged in {renders} renders of {PER_FRAME} rays")
    A = ao_image(mapper)
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    path = os.path.join(TMP, "window_to_image.png")
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    compare("vtkWindowToImageFilter", read_png(path), A, mapper.GetNumberOfAccumulatedRays())
    after = ao_image(mapper)
    check(np.array_equal(np.isfinite(after), np.isfinite(A)) and np.nanmax(np.abs(after - A)) == 0.0,
          "the AO image after saving is the converged one, unchanged")


def case_cli():
    # The CLI's PNG, against the same scene rendered here as the CLI renders it (its camera, its
    # RaysPerFrame min(8, rays), its voxel resolution, the same sequence of renders: the rays of
    # frame k are the same, so the converged A is the same up to float rounding).
    out = os.path.join(TMP, "cli.png")
    command = [sys.executable, "-m", "particleao", "render", PDB, "-o", out, "--ao", "ray",
               "--rays", str(TOTAL), "--ao-only", "--size", str(SIZE),
               "--azimuth", str(AZIMUTH), "--elevation", str(ELEVATION)]
    result = subprocess.run(command, capture_output=True, text=True)
    check(result.returncode == 0, f"the CLI ran (exit {result.returncode})")
    if result.returncode != 0:
        print(result.stderr[-2000:])
        return
    window, mapper = vtk_scene(background=(1.0, 1.0, 1.0), zoom=1.3, resolution=128)
    mapper.SetRaysPerFrame(min(8, TOTAL))
    window.Render()
    while not mapper.IsConverged():
        window.Render()
    A = ao_image(mapper)
    grey = read_png(out)
    check(grey.shape == A.shape and np.all(grey[~np.isfinite(A)] == 255),
          "the CLI's PNG has the particles where this scene has them (white elsewhere)")
    compare("CLI --ao ray", grey, A, None)


def case_screenshot():
    from paraview.simple import (CreateView, Delete, GetActiveCamera, LoadPlugin, OpenDataFile,
                                 Render, SaveScreenshot, Show)
    LoadPlugin(os.environ["PARTICLEAO_PLUGIN"], remote=False, ns=globals())
    import particleao  # noqa: F401  before the first GetClientSideObject()

    view = CreateView("RenderView")
    view.ViewSize = [SIZE, SIZE]
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    view.UseFXAA = 0  # FXAA blends neighbouring pixels: grey = A only without it
    display = Show(OpenDataFile(PDB), view)
    display.SetRepresentationType("Particle AO")
    display.ColorArrayName = ["POINTS", ""]
    display.AOMode = "Ray Cast"
    display.AOOnly = 1
    display.RaysPerFrame = PER_FRAME
    display.TotalRays = TOTAL
    view.ResetCamera()
    camera = GetActiveCamera()
    camera.Azimuth(AZIMUTH)
    camera.Elevation(ELEVATION)
    camera.OrthogonalizeViewUp()
    view.ResetCamera()
    Render(view)
    rep = display.GetClientSideObject().GetActiveRepresentation()
    mapper = rep.GetActor().GetMapper()
    check(mapper.GetClassName() == "vtkParticleAOMapper", f"the view draws with {mapper.GetClassName()}")

    def converge():
        renders = 1
        while not mapper.IsConverged() and renders < 2 * TOTAL:
            Render(view)
            renders += 1
        return renders

    def save(name, resolution, transparent=0):
        path = os.path.join(TMP, name + ".png")
        SaveScreenshot(path, view, ImageResolution=resolution, TransparentBackground=transparent)
        return read_png(path)

    renders = converge()
    check(mapper.IsConverged(), f"converged after {renders} renders")
    A = ao_image(mapper)
    compare("SaveScreenshot", save("same", [SIZE, SIZE]), A, mapper.GetNumberOfAccumulatedRays())
    compare("SaveScreenshot again", save("again", [SIZE, SIZE]), A, mapper.GetNumberOfAccumulatedRays())
    Render(view)
    check(mapper.GetNumberOfAccumulatedRays() == TOTAL, "a render after saving goes on from the estimate")

    # ParaView's defaults around the representation: FXAA and the orientation axes (another
    # renderer, drawn after ours). The image is blended there: the rays are what is checked.
    view.UseFXAA = 1
    view.OrientationAxesVisibility = 1
    Render(view)
    renders = converge()
    check(mapper.IsConverged(), f"FXAA, orientation axes: converged after {renders} renders")
    save("defaults", [SIZE, SIZE], transparent=1)
    rays = mapper.GetNumberOfAccumulatedRays()
    check(rays == TOTAL, "SaveScreenshot with FXAA, orientation axes, transparent background: "
                         f"the estimate kept its rays ({rays})")
    view.UseFXAA = 0
    view.OrientationAxesVisibility = 0

    # Another resolution: one render at the new size, a restart, converged in that one render.
    big = [2 * SIZE, 2 * SIZE]
    bigger = save("bigger", big)  # compared below with the image converged at that size
    Render(view)
    check(mapper.GetNumberOfAccumulatedRays() < TOTAL, "interactive again after the capture: a "
          f"render at the view's size adds RaysPerFrame rays ({mapper.GetNumberOfAccumulatedRays()})")
    # ... a converged image at that resolution: the view at that size, rendered to convergence.
    view.ViewSize = big
    Render(view)
    renders = converge()
    A = ao_image(mapper)
    converged = save("bigger_converged", big)
    compare(f"ViewSize {big}, converged, SaveScreenshot", converged, A,
            mapper.GetNumberOfAccumulatedRays())
    # The one-render capture at that size holds a converged estimate too: other rays (other
    # frames seed them), so it differs from this one by two estimates' Monte Carlo noise,
    # sqrt(2 mean A(1 - A) / TOTAL) RMS (one frame of RaysPerFrame rays: about 4x more).
    covered = np.isfinite(A)
    levels = len(np.unique(bigger[covered]))
    rmse = float(np.sqrt(np.mean((bigger[covered] / 255.0 - converged[covered] / 255.0) ** 2)))
    noise = float(np.sqrt(2.0 * np.mean(A[covered] * (1.0 - A[covered])) / TOTAL))
    bar = 1.25 * noise + RMSE_8BIT
    print(f"SaveScreenshot at {big} (view {SIZE}x{SIZE}): {levels} grey levels, RMSE against the "
          f"image converged at that size {rmse:.4f} (two estimates' noise {noise:.4f})")
    check(levels > LEVELS, f"SaveScreenshot at {big}: {levels} grey levels > {LEVELS} (converged "
                           "in the capture's one render, not one frame)")
    check(rmse <= bar, f"SaveScreenshot at {big}: a converged image (RMSE {rmse:.4f} <= {bar:.4f})")

    # pvbatch (ParaView 5.11) segfaults in sys.exit() while a render view is alive.
    Delete(view)
    del view


CASES = {name[5:]: f for name, f in globals().items() if name.startswith("case_")}

if __name__ == "__main__":
    if len(sys.argv) != 2 or sys.argv[1] not in CASES:
        print("usage: TestSavedImages.py " + "|".join(CASES))
        sys.exit(2)
    CASES[sys.argv[1]]()
    sys.exit(exit_status())
