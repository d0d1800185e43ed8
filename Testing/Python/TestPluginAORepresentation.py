"""ParaView (pvbatch/pvpython): the plugin's "Particle AO" representation as a user walks it.

Opens il2.pdb with the plugin's PDB reader, shows it as "Particle AO" and checks
- the properties and their defaults (the mapper's own defaults, the "radius" array);
- the screenshots numerically: with Cone Traced and AO Only the saved PNG is the mapper's A per
  pixel as grey, it shows occlusion (dark crevices, open tops), and the shaded Cone Traced image
  is the shaded None image times A; Ray Cast (32 rays in one render) gives nearly the same A
  (progressive accumulation over renders: a strict expected failure, see PROGRESSIVE_RAYCAST_...);
  colouring by an array through ParaView's lookup table;
- the AO-only screenshot against Testing/Data/Baseline/TestPluginAORepresentation.png
  (vtkImageDifference; PARTICLEAO_WRITE_BASELINE=<file> copies the screenshot to <file> instead);
- data without a "radius" array (constant radius, also points without cells), a multiblock
  (drawn as one set of particles) and an unstructured grid;
- "Particle Voxelizer" on the same reader saved as .vdb with Save Data.
A failed check or any VTK error/warning (ctest's FAIL_REGULAR_EXPRESSION) fails the test.
"""
import os
import sys
import tempfile

import numpy as np
from paraview import servermanager
from paraview.simple import (Calculator, ColorBy, CreateView, Delete, GetColorTransferFunction, GroupDatasets,
                             LoadPlugin, MergeBlocks,
                             OpenDataFile, OutputPort, PointSource, ProgrammableSource,
                             Render, SaveData, SaveScreenshot, Show, Transform, UpdatePipeline)

LoadPlugin(os.environ["PARTICLEAO_PLUGIN"], remote=False, ns=globals())
import particleao  # noqa: E402  before the first GetClientSideObject()
import vtk  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from particleao_testing import check, exit_status  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
BASELINE = os.path.join(HERE, "..", "Data", "Baseline", "TestPluginAORepresentation.png")
SIZE = [300, 300]
TMP = tempfile.mkdtemp()


def mapper_of(display, view):
    """The vtkParticleAOMapper drawing `display` (its active representation is ours). After a
    render: until the mapper has input, the actor (vtkPVLODActor) answers with its LOD mapper."""
    Render(view)
    rep = display.GetClientSideObject().GetActiveRepresentation()
    assert rep.GetClassName() == "vtkParticleAORepresentation", rep.GetClassName()
    return rep.GetActor().GetMapper()


def screenshot(view, name):
    """Render, save a PNG as a user would, read it back: uint8 array rows x columns x 3."""
    path = os.path.join(TMP, name + ".png")
    SaveScreenshot(path, view, ImageResolution=SIZE, TransparentBackground=0)
    reader = vtk.vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3]
    return path, pixels.astype(float)


def ao_image(mapper):
    """A per pixel of the mapper's last AO render (rows from the bottom, as the PNG reader's)."""
    a = vtk.vtkFloatArray()
    size = [0, 0]
    assert mapper.GetAOImage(a, size), "no AO image"
    return vtk_to_numpy(a).reshape(size[1], size[0]).copy()


view = CreateView("RenderView")
view.ViewSize = SIZE
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]
view.UseFXAA = 0  # on by default: it would blend the pixels compared below with their neighbours

reader = OpenDataFile(os.path.join(os.environ["PARTICLEAO_DATA"], "il2.pdb"))
check(reader.GetXMLName() == "ParticlePDBReader", "il2.pdb opens with the plugin's PDB reader")
display = Show(reader, view)
check("Particle AO" in display.Representation.Available, "'Particle AO' is a representation type")
display.SetRepresentationType("Particle AO")
display.ColorArrayName = ["POINTS", ""]
display.DiffuseColor = [1.0, 1.0, 1.0]
display.AmbientColor = [1.0, 1.0, 1.0]
view.ResetCamera()

# Properties: defaults are the mapper's, the radius array is "radius".
fresh = particleao.vtkParticleAOMapper()
defaults = {
    "AOMode": (display.AOMode, fresh.GetAOModeAsString()),
    "ParticleRadius": (display.ParticleRadius, fresh.GetRadius()),
    "AORadius": (display.AORadius, fresh.GetAORadius()),
    "NumberOfCones": (display.NumberOfCones, fresh.GetNumberOfCones()),
    "ConeAperture": (display.ConeAperture, fresh.GetConeAperture()),
    "ConeLevelBias": (display.ConeLevelBias, fresh.GetConeLevelBias()),
    "ConePyramid": (display.ConePyramid, {0: "Mean Density", 1: "Directional Opacity",
                                          2: "Automatic"}[fresh.GetConePyramid()]),
    "NearFieldRays": (display.NearFieldRays, fresh.GetNearFieldRays()),
    "NearFieldLength": (display.NearFieldLength, fresh.GetNearFieldLength()),
    "SurfaceCacheResolution": (display.SurfaceCacheResolution, fresh.GetSurfaceCacheResolution()),
    "SurfaceCacheInteractiveTexels": (display.SurfaceCacheInteractiveTexels,
                                      fresh.GetSurfaceCacheInteractiveTexels()),
    "SurfaceCacheMemory": (display.SurfaceCacheMemory, fresh.GetSurfaceCacheMaxMemoryInBytes() >> 20),
    "VoxelResolution": (display.VoxelResolution, fresh.GetVoxelResolution()),
    "RaysPerFrame": (display.RaysPerFrame, fresh.GetRaysPerFrame()),
    "TotalRays": (display.TotalRays, fresh.GetTotalRays()),
    "AOOnly": (bool(display.AOOnly), fresh.GetAOOnly()),
}
for name, (got, want) in defaults.items():
    check(got == want, f"{name} defaults to the mapper's {want!r} (got {got!r})")
check(list(display.RadiusArray) == ["POINTS", "radius"], f"RadiusArray defaults to 'radius' ({list(display.RadiusArray)})")
mapper = mapper_of(display, view)
display.NearFieldRays = 4
display.NearFieldLength = 3.0
check(mapper.GetNearFieldRays() == 4 and mapper.GetNearFieldLength() == 3.0,
      "NearFieldRays and NearFieldLength reach the mapper")
display.NearFieldRays = fresh.GetNearFieldRays()
display.ConePyramid = "Directional Opacity"
check(mapper.GetConePyramid() == mapper.DIRECTIONAL_OPACITY, "ConePyramid reaches the mapper")
display.ConePyramid = "Automatic"
display.NearFieldLength = fresh.GetNearFieldLength()

# 1. AO mode None, shaded: as vtkOpenGLSphereMapper, nothing built.
none_path, none_shaded = screenshot(view, "none_shaded")
check(mapper.GetNumberOfSceneBuilds() == 0, "AO mode None builds no scene")

# 2. Cone Traced, AO only: the PNG is A as grey.
display.AOMode = "Cone Traced"
display.AOOnly = 1
cone_path, cone_only = screenshot(view, "cone_aoonly")
A = ao_image(mapper)
covered = np.isfinite(A)
print(f"Cone Traced: AO radius used {mapper.GetAORadiusUsed():.3f}, {covered.sum()} covered pixels, "
      f"scene builds {mapper.GetNumberOfSceneBuilds()}")
check(mapper.GetAOModeAsString() == "ConeTraced" and mapper.GetAOOnly(), "the mapper got Cone Traced, AO only")
check(abs(mapper.GetAORadiusUsed() - 4 * 1.8) < 1e-6, "AO radius 0 means 4 x the largest radius (1.8, sulfur)")
check(mapper.GetNumberOfSceneBuilds() == 1, "one scene build")
check(A.shape == tuple(SIZE[::-1]) and covered.sum() > 5000, "A covers the molecule")
check(np.all(cone_only[~covered] == 0) and np.all(cone_only[covered & (A > 0.02)].sum(axis=1) > 0),
      "the screenshot shows particles exactly where the AO image has them")
grey = cone_only[covered]
check(np.abs(grey[:, 0] - grey[:, 1]).max() <= 1 and np.abs(grey[:, 0] - grey[:, 2]).max() <= 1,
      "AO only is grey")
err = np.abs(grey[:, 0] / 255.0 - A[covered])
print(f"screenshot grey - A: mean {err.mean():.4f}, 99th percentile {np.percentile(err, 99):.4f}")
check(np.percentile(err, 99) <= 2.5 / 255, "the screenshot's grey is A (within 8-bit rounding)")
a = A[covered]
print(f"A: mean {a.mean():.3f}, 5th percentile {np.percentile(a, 5):.3f}, max {a.max():.3f}, "
      f"share below 0.5 {np.mean(a < 0.5):.3f}")
check(0.3 < a.mean() < 0.9, f"mean A {a.mean():.3f} in (0.3, 0.9): occluded, not black")
check(np.mean(a < 0.5) > 0.05 and a.max() > 0.9, "dark crevices and open tops")

# 3. Cone Traced, shaded: the None image times A.
display.AOOnly = 0
_, cone_shaded = screenshot(view, "cone_shaded")
lit = covered & (none_shaded[:, :, 0] > 40)
predicted = none_shaded[lit] * A[lit][:, None]
diff = np.abs(cone_shaded[lit] - predicted)
print(f"shaded AO - shaded None x A: mean {diff.mean():.2f}, 99th percentile {np.percentile(diff, 99):.2f} (of 255)")
check(np.percentile(diff, 99) <= 3.0, "shaded Cone Traced = shaded None x A")
check(cone_shaded[covered].mean() < 0.9 * none_shaded[covered].mean(), "AO darkens the shaded image")

# 3b. The surface cache as a user turning the view uses it: the still render after a setting
# change takes the sparse estimate (one image: a cache no frame may reuse), the first turn fills
# the cache, and a turned camera then estimates only the texels newly in view (ParaView's
# representation must not clear the cache at every render).
display.SurfaceCacheResolution = 24
Render(view)
check(mapper.GetSurfaceCacheResolution() == 24 and not mapper.GetSurfaceCacheUsed(),
      "SurfaceCacheResolution reaches the mapper; the render after the change takes the sparse estimate")
SaveScreenshot(os.path.join(TMP, "cache-wide.png"), view, ImageResolution=[2 * SIZE[0], SIZE[1]],
               TransparentBackground=0)
check(not mapper.GetSurfaceCacheUsed(), "a screenshot at another size, the camera unmoved: still the sparse estimate")
view.GetActiveCamera().Azimuth(1.5)
Render(view)
cold = mapper.GetSurfaceCacheTexelsEstimated()
check(mapper.GetSurfaceCacheUsed() and cold > 0, f"the first turn fills the cache: {cold} texels")
view.GetActiveCamera().Azimuth(1.5)
Render(view)
warm = mapper.GetSurfaceCacheTexelsEstimated()
check(0 < warm < 0.5 * cold, f"a turned camera estimates {warm} texels (< half the cold frame's {cold})")
# 3c. ParaView's interactive renders (the camera dragged: vtkPVRenderView asks for 5 frames a
# second) estimate at most Surface Cache Interactive Texels; the still render that ends the
# interaction completes the cache. The budget does not clear the cache; the resolution does.
display.SurfaceCacheInteractiveTexels = 256
display.SurfaceCacheResolution = fresh.GetSurfaceCacheResolution()
view.InteractiveRender()
dragged = mapper.GetSurfaceCacheTexelsEstimated()
check(mapper.GetSurfaceCacheInteractiveTexels() == 256 and not mapper.IsConverged() and 0 < dragged,
      f"an interactive render after a setting change estimates {dragged} texels and leaves some for later")
view.StillRender()
check(mapper.IsConverged(), "the still render that follows completes the cache")
display.SurfaceCacheInteractiveTexels = fresh.GetSurfaceCacheInteractiveTexels()
display.SurfaceCacheResolution = fresh.GetSurfaceCacheResolution()
display.SurfaceCacheMemory = 3
check(mapper.GetSurfaceCacheMaxMemoryInBytes() == 3 << 20, "Surface Cache Memory (MiB) reaches the mapper in bytes")
display.SurfaceCacheMemory = fresh.GetSurfaceCacheMaxMemoryInBytes() >> 20
view.GetActiveCamera().Azimuth(-3.0)

# 4. Ray Cast: 32 rays per pixel in one render give about the same A; then progressively.
display.AOMode = "Ray Cast"
display.AOOnly = 1
display.RaysPerFrame = 32  # more per frame exceeds llvmpipe's loop budget here (a warning)
display.TotalRays = 32
Render(view)
A_ray = ao_image(mapper)
check(mapper.IsConverged() and mapper.GetNumberOfAccumulatedRays() == 32, "Ray Cast: 32 rays per pixel")
both = covered & np.isfinite(A_ray)
rmse = float(np.sqrt(np.mean((A_ray[both] - A[both]) ** 2)))
print(f"Ray Cast (32 rays) vs Cone Traced: RMSE {rmse:.4f}")
check(rmse <= 0.15, f"Ray Cast vs Cone Traced RMSE {rmse:.4f} <= 0.15")
# Progressive: rays accumulate over renders while the view stays still. (ParaView's LOD actor
# touches its matrix at every render; the mapper compares the view by value, not by MTime.)
display.RaysPerFrame = 8  # 32 rays: 4 renders
display.TotalRays = 32
Render(view)
renders = 1
while not mapper.IsConverged() and renders < 8:
    Render(view)
    renders += 1
print(f"progressive Ray Cast: {mapper.GetNumberOfAccumulatedRays()} rays per pixel after {renders} renders")
check(mapper.IsConverged() and renders == 4, "progressive Ray Cast reaches Total Rays in 4 renders of 8 rays")
# The user recolours the converged view: shaded, coloured by an array, then another colour map
# preset. The picture changes; the rays are kept (colours are not A). One ray a render, so that
# a restart could not converge again within the screenshots' renders.
display.RaysPerFrame = 1
renders = 0
while (renders == 0 or not mapper.IsConverged()) and renders < 40:
    Render(view)
    renders += 1
# (A screenshot of a view whose rays restarted would converge again: SaveScreenshot renders
# until converged. So the rays are read after a plain Render.)
display.AOOnly = 0
ColorBy(display, ("POINTS", "bfactor"))
display.RescaleTransferFunctionToDataRange(False, True)
Render(view)
kept = mapper.GetNumberOfAccumulatedRays()
_, before = screenshot(view, "ray_bfactor")
check(GetColorTransferFunction("bfactor").ApplyPreset("Viridis (matplotlib)", True), "the Viridis preset exists")
Render(view)
kept = min(kept, mapper.GetNumberOfAccumulatedRays())
_, after = screenshot(view, "ray_bfactor_viridis")
check(kept == 32 and float(np.mean(np.abs(after - before))) > 5.0,
      f"Ray Cast recoloured (shaded, by bfactor, then the Viridis preset): the picture changes "
      f"(mean {float(np.mean(np.abs(after - before))):.1f} grey levels), the 32 rays are kept "
      f"(at least {kept} after each render)")
ColorBy(display, None)
display.AOOnly = 1

# Coloured by an array through ParaView's lookup table (InterpolateScalarsBeforeMapping is on
# by default in ParaView: it crashed VTK's sphere mapper).
display.AOMode = "Cone Traced"
display.AOOnly = 0
display.ColorArrayName = ["POINTS", "bfactor"]
display.RescaleTransferFunctionToDataRange(False, True)
_, coloured = screenshot(view, "cone_bfactor")
hues = coloured[covered]
check(np.mean(np.abs(hues[:, 0] - hues[:, 2]) > 20) > 0.2, "coloured by bfactor (not grey)")
display.ColorArrayName = ["POINTS", ""]

# 5. The AO-only image against the baseline.
write_baseline = os.environ.get("PARTICLEAO_WRITE_BASELINE")
if write_baseline:
    import shutil
    shutil.copyfile(cone_path, write_baseline)
    print("wrote baseline", write_baseline)
else:
    def image_error(path):
        """vtkImageDifference's thresholded error of the PNG `path` against the baseline."""
        base = vtk.vtkPNGReader()
        base.SetFileName(BASELINE)
        shot = vtk.vtkPNGReader()
        shot.SetFileName(path)
        difference = vtk.vtkImageDifference()
        difference.SetInputConnection(shot.GetOutputPort())
        difference.SetImageConnection(base.GetOutputPort())
        difference.Update()
        return difference.GetThresholdedError()

    error = image_error(cone_path)
    print(f"baseline: thresholded error {error:.3f} (the None image's: {image_error(none_path):.3f})")
    check(error <= 5.0, f"AO-only screenshot matches the baseline (thresholded error {error:.3f} <= 5)")
    check(image_error(none_path) > 5.0, "the comparison tells the None image from the baseline")

# 6. Data without a "radius" array: constant radius, also for points without any cell.
display.AOMode = "None"
Delete(display)
points = PointSource(NumberOfPoints=300, Radius=6.0)
calc = Calculator(Input=points, Function="coordsX", ResultArrayName="x")
shown = Show(calc, view)
shown.SetRepresentationType("Particle AO")
check(list(shown.RadiusArray) == ["POINTS", "(constant radius)"],
      f"without 'radius', constant radius by default, not the active scalars ({list(shown.RadiusArray)})")
shown.ParticleRadius = 0.5
shown.AOMode = "Cone Traced"
view.ResetCamera()
Render(view)
m = mapper_of(shown, view)
check(abs(m.GetAORadiusUsed() - 2.0) < 1e-6 and np.isfinite(ao_image(m)).sum() > 500,
      f"constant radius 0.5: AO radius {m.GetAORadiusUsed()}, AO drawn")
Delete(shown)

cloud = ProgrammableSource(OutputDataSetType="vtkPolyData")
cloud.Script = """
import numpy as np
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.util.numpy_support import numpy_to_vtk
p = vtkPoints()
p.SetData(numpy_to_vtk(np.random.default_rng(1).random((400, 3)) * 10.0, deep=1))
self.GetPolyDataOutput().SetPoints(p)
"""
shown = Show(cloud, view)
shown.SetRepresentationType("Particle AO")
shown.ParticleRadius = 0.6
shown.AOMode = "Cone Traced"
view.ResetCamera()
Render(view)
m = mapper_of(shown, view)
check(m.GetInput().GetNumberOfVerts() == 400 and np.isfinite(ao_image(m)).sum() > 500,
      "points without cells get one vertex each and are drawn")
Delete(shown)

# 7. A multiblock (two copies of the molecule) is drawn as one set of particles; an
#    unstructured grid (MergeBlocks) has the representation too.
moved = Transform(Input=reader)
moved.Transform.Translate = [40.0, 0.0, 0.0]
group = GroupDatasets(Input=[reader, moved])
shown = Show(group, view)
shown.SetRepresentationType("Particle AO")
shown.AOMode = "Cone Traced"
view.ResetCamera()
Render(view)
m = mapper_of(shown, view)
check(m.GetInput().GetNumberOfPoints() == 2 * 2084 and m.GetInput().GetPointData().GetArray("radius"),
      f"multiblock: one polydata of {m.GetInput().GetNumberOfPoints()} particles with radii")
check(np.isfinite(ao_image(m)).sum() > 3000, "multiblock: AO drawn")
Delete(shown)
merged = MergeBlocks(Input=reader)
shown = Show(merged, view)
check("Particle AO" in shown.Representation.Available, "unstructured grid: 'Particle AO' available")
shown.SetRepresentationType("Particle AO")
shown.AOMode = "Cone Traced"
view.ResetCamera()
Render(view)
m = mapper_of(shown, view)
check(m.GetInput().GetNumberOfVerts() == 2084 and abs(m.GetAORadiusUsed() - 7.2) < 1e-6,
      "unstructured grid: drawn with its radii")
Delete(shown)

# 8. The voxelizer on the same reader, saved as .vdb (File > Save Data).
vox = ParticleVoxelizer(Input=reader)  # noqa: F821 (defined by LoadPlugin)
vox.Resolution = 32
check(list(vox.RadiusArray) == ["POINTS", "radius"], f"voxelizer's RadiusArray defaults to 'radius' ({list(vox.RadiusArray)})")
UpdatePipeline(proxy=vox)
if servermanager.ProxyManager().SMProxyManager.GetPrototypeProxy("writers", "ParticleVDBWriter") is not None:
    out = os.path.join(TMP, "il2.vdb")
    SaveData(out, proxy=OutputPort(vox, 1))
    check(os.path.isfile(out) and os.path.getsize(out) > 0, f"saved {out} ({os.path.getsize(out)} bytes)")
else:
    print("this build has no OpenVDB writer: .vdb not saved")

# pvbatch (ParaView 5.11) segfaults in sys.exit() while a render view is alive (any
# representation): its renderer's resources are released after the GL driver has been unloaded.
Delete(view)
del view

sys.exit(exit_status())
