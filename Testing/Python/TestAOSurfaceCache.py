"""vtkParticleAOMapper's surface cache (SurfaceCacheResolution, ConeTraced; ctest AO.surface_cache):
A over every sphere's surface kept across frames, as a user turning the camera uses it. il2.pdb at
320^2 (atoms 12-25 pixels in radius), three windows on one camera: "warm" keeps its cache while the
camera turns (with roll) and the actor rotates, "cold" clears its cache before every frame (marked
modified; it renders at the interactive rate with no budget, so that it fills the cache at once),
"off" has no cache (the sparse estimate).
  - The first still render of a new mapper takes the sparse estimate (one image: a cache no frame
    reuses), bit for bit "off"'s, and so do still renders at other window sizes while the view
    stays (a screenshot at another size); the first turn fills the cache.
  - A warm frame estimates fewer texels than a cold one (the cache is reused), and its A is the
    cold frame's bit for bit: what a texel holds does not depend on the frames before it.
  - Against the independent Embree reference, the cache's RMSE is within CACHE_RMSE of "off"'s and
    its mean A within CACHE_MEAN; where spheres meet or at silhouettes (a neighbour pixel on
    another sphere: some texels around such pixels lie inside the other sphere) within EDGE_RMSE.
  - A screenshot (vtkWindowToImageFilter) estimates nothing more and matches the window.
  - A changed setting (NumberOfCones) or changed data (the points moved): the warm window's next
    still render takes the sparse estimate, as a new mapper's, and the turn after it fills the
    cache again as a cold frame does.
  - More spheres than the cache's memory has tiles for (SurfaceCacheMaxMemoryInBytes): a pool of
    tiles estimates the same texels and gives the same A as a tile for each sphere, bit for bit,
    over turns that bring more spheres into view; a pool too small for the view is drawn without
    the cache, as "off" draws it; zoomed in on a few atoms, the small pool holds the view again.
  - Play (time steps drawn once each, still renders): every step takes the sparse estimate (bit
    for bit the cache-off mapper's A) instead of filling a cache that no frame would reuse; the
    camera turned, the cache is filled.
Smaller windows of the same view: atoms under 6 pixels in radius on screen estimate per pixel
(no texel), as the mapper without the cache estimating every pixel does; where both kinds of
pixels meet, every covered pixel still has an A.
A fourth window, "drag", renders as while the user drags the camera (the window's
DesiredUpdateRate 15, as vtkRenderWindowInteractor sets it) with a budget of INTERACTIVE_TEXELS
fine texels a frame (SurfaceCacheInteractiveTexels), far fewer than its frames need:
  - every covered pixel has an A (those whose fine texels wait read the coarse map), within
    DRAG_RMSE of "off"'s RMSE against the reference, and the frame is not converged;
  - with the camera left still, renders at the interactive rate estimate the waiting texels until
    IsConverged(), and the A is then the warm window's bit for bit; so is a still render's (the one
    vtkRenderWindowInteractor draws when the drag ends), at once.
A drag with the mouse through VTK's own interactor (vtkGenericRenderWindowInteractor and
vtkInteractorStyleTrackballCamera, button press, four moves, release): each move is an interactive
render that leaves texels waiting; the release's still render converges, to the A of a fresh
mapper that filled its cache at that view, bit for bit.
Usage: TestAOSurfaceCache.py <reference executable>
"""
import sys

import numpy as np
import vtk
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

from TestAOAccuracy import Scene, compare, random_rotation, read_il2, report
from TestAOSparse import edges
from particleao_testing import ao_image
from reference_ao import camera_of, reference_image  # on the path through TestAOAccuracy

SIZE = (320, 320)
# Measured (turned frames 0-3): RMSE 0.0211-0.0212 against "off"'s 0.0223-0.0225, mean A within
# 0.0003 of off's, edges 0.0235-0.0237 against 0.0245-0.0249. With the texels inside other spheres
# left out of the interpolation (an earlier version): RMSE 0.0224-0.0226, edges 0.028-0.029.
CACHE_RMSE, CACHE_MEAN, EDGE_RMSE = 0.004, 0.004, 0.008
INTERACTIVE_TEXELS = 2048
DRAG_RMSE = 0.010
# Pixels of spheres under LEAST_CACHE_PIXELS in radius on screen (Private/ParticleAOEstimatePass.cxx)
# estimate for themselves: the same estimate as a pixel of the mapper without the cache, up to
# float rounding between two shader programs (SMALL_EXACT). In a frame with both kinds of pixels
# the cached ones differ from their own estimate by the interpolation (MIXED_RMS).
LEAST_CACHE_PIXELS = 6
SMALL_EXACT, MIXED_RMS = 1e-5, 0.02
REFERENCE_RAYS_SQRT = 24
# A pool of tiles (SurfaceCacheMaxMemoryInBytes under the spheres' 2084 tiles): the turned views
# below need 569-640 tiles (measured), so POOL_TILES holds them and TINY_POOL_TILES does not; the
# view zoomed ZOOM_IN times shows 32 spheres large enough.
POOL_TILES, TINY_POOL_TILES, ZOOM_IN = 1500, 40, 6.0
ZOOM = 2.5
TURNS = 4


def windows(poly, camera):
    """The three scenes (warm, cold, off) on one camera."""
    out = {}
    for name, resolution in (("warm", 32), ("cold", 32), ("off", 0), ("drag", 32)):
        s = Scene(poly, 6.0)
        s.window.SetSize(*SIZE)
        s.renderer.SetActiveCamera(camera)
        s.mapper.SetAOModeToConeTraced()
        s.mapper.SetSurfaceCacheResolution(resolution)
        if name == "drag":
            s.mapper.SetSurfaceCacheInteractiveTexels(INTERACTIVE_TEXELS)
            s.window.SetDesiredUpdateRate(15.0)
        if name == "cold":  # interactive renders always use the cache; no budget: filled at once
            s.mapper.SetSurfaceCacheInteractiveTexels(0)
            s.window.SetDesiredUpdateRate(15.0)
        out[name] = s
    return out


def render(scenes):
    """Each window rendered once (the cold one's cache cleared first); A and the texels each
    estimated in this frame."""
    images, texels = {}, {}
    for name, s in scenes.items():
        if name == "cold":
            s.mapper.Modified()
        s.renderer.ResetCameraClippingRange()
        s.window.Render()
        texels[name] = s.mapper.GetSurfaceCacheTexelsEstimated()
        images[name] = ao_image(s.mapper)
    return images, texels


def same(a, b):
    both = np.isfinite(a) & np.isfinite(b)
    return bool(np.array_equal(np.isfinite(a), np.isfinite(b)) and np.array_equal(a[both], b[both]))


def main():
    exe = sys.argv[1]
    poly = read_il2()
    failures = []
    rng = np.random.default_rng(1818)
    camera = vtk.vtkCamera()
    scenes = windows(poly, camera)
    warm = scenes["warm"]
    rotation = random_rotation(rng)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetPosition(*rotation[:, 2])
    camera.SetViewUp(*rotation[:, 1])
    warm.renderer.ResetCamera()
    camera.Zoom(ZOOM)
    first = None
    drag = scenes["drag"]
    # The first render: a still one of a new mapper takes the sparse estimate.
    images, texels = render(scenes)
    for ok, what in (
            (not warm.mapper.GetSurfaceCacheUsed() and texels["warm"] == 0,
             "the first still render of a new mapper does not fill the cache"),
            (same(images["warm"], images["off"]), "it takes the sparse estimate, bit for bit the cache-off A"),
            (scenes["cold"].mapper.GetSurfaceCacheUsed() and texels["cold"] > 0,
             "an interactive first render fills it")):
        print(("ok   " if ok else "FAIL ") + what, flush=True)
        if not ok:
            failures.append(what)
    # A screenshot at another size (the window resized, rendered, and back): the same view, so
    # still the sparse estimate.
    for size in ((SIZE[0] + 40, SIZE[1]), SIZE):
        warm.window.SetSize(*size)
        warm.window.Render()
        ok = not warm.mapper.GetSurfaceCacheUsed() and warm.mapper.GetSurfaceCacheTexelsEstimated() == 0
        what = f"a still render at {size[0]}x{size[1]}, the view unmoved: still without the cache"
        print(("ok   " if ok else "FAIL ") + what, flush=True)
        if not ok:
            failures.append(what)
    if not same(ao_image(warm.mapper), images["off"]):
        failures.append("back at the first size: not the sparse estimate")
    for turn in range(TURNS):
        camera.Azimuth(1.0 if turn == 0 else 4.0)  # the user turns the view, and the actor once
        if turn > 0:
            camera.Elevation(2.0)
            camera.Roll(3.0)
            camera.OrthogonalizeViewUp()
            if turn == 2:
                for s in scenes.values():
                    s.actor.SetOrientation(10, -15, 20)
        images, texels = render(scenes)
        spheres_world, scale = warm.world_spheres()
        ref, _, ids = reference_image(exe, spheres_world, camera_of(camera), SIZE, 6.0 * scale,
                                      REFERENCE_RAYS_SQRT)
        ref = ref.astype(np.float64)
        c, off = compare(images["warm"], ref), compare(images["off"], ref)
        edge = edges(ids) & np.isfinite(images["warm"]) & np.isfinite(images["off"]) & np.isfinite(ref)
        e_c = float(np.sqrt(np.mean((images["warm"][edge] - ref[edge]) ** 2)))
        e_off = float(np.sqrt(np.mean((images["off"][edge] - ref[edge]) ** 2)))
        print(f"turn {turn}: cache RMSE {c['rmse']:.4f} mean {c['mean']:+.4f}, off {off['rmse']:.4f} "
              f"{off['mean']:+.4f}; edges ({int(edge.sum())} px) {e_c:.4f} vs {e_off:.4f}; texels "
              f"warm {texels['warm']:.0f}, cold {texels['cold']:.0f}", flush=True)
        checks = [
            (warm.mapper.GetSurfaceCacheUsed(), "the cache is used"),
            (same(images["warm"], images["cold"]), "the warm frame's A is the cold frame's, bit for bit"),
            (c["rmse"] <= off["rmse"] + CACHE_RMSE,
             f"cache RMSE {c['rmse']:.4f} <= off's {off['rmse']:.4f} + {CACHE_RMSE}"),
            (abs(c["mean"] - off["mean"]) <= CACHE_MEAN,
             f"cache mean error {c['mean']:+.4f} within {CACHE_MEAN} of off's {off['mean']:+.4f}"),
            (e_c <= e_off + EDGE_RMSE, f"edge RMSE {e_c:.4f} <= off's {e_off:.4f} + {EDGE_RMSE}"),
            (edge.sum() > 1000, f"{int(edge.sum())} edge pixels (> 1000)")]
        d = compare(images["drag"], ref)
        print(f"turn {turn}: drag RMSE {d['rmse']:.4f} mean {d['mean']:+.4f}, texels {texels['drag']:.0f}, "
              f"converged {drag.mapper.IsConverged()}", flush=True)
        checks += [
            (np.array_equal(np.isfinite(images["drag"]), np.isfinite(images["warm"])),
             "drag: every covered pixel has an A"),
            (d["rmse"] <= off["rmse"] + DRAG_RMSE,
             f"drag RMSE {d['rmse']:.4f} <= off's {off['rmse']:.4f} + {DRAG_RMSE}"),
            (not drag.mapper.IsConverged(), "drag: texels wait for later frames (not converged)")]
        if turn == 0:
            first = texels["cold"]
            checks.append((texels["warm"] == texels["cold"] > 0,
                           f"the first turn estimates as a cold frame ({texels['warm']:.0f}, {texels['cold']:.0f})"))
        else:
            checks.append((texels["warm"] < 0.5 * texels["cold"],
                           f"a turned frame estimates {texels['warm']:.0f} texels (< half the cold "
                           f"frame's {texels['cold']:.0f})"))
        for ok, what in checks:
            print(("ok   " if ok else "FAIL ") + f"turn {turn}: {what}", flush=True)
            if not ok:
                failures.append(f"turn {turn}: {what}")

    def expect(ok, what):
        print(("ok   " if ok else "FAIL ") + what, flush=True)
        if not ok:
            failures.append(what)

    # The drag stops: renders of the still camera at the interactive rate fill the waiting texels;
    # the A is then the warm window's.
    renders = 0
    estimated = []
    while not drag.mapper.IsConverged() and renders < 200:
        drag.window.Render()
        renders += 1
        estimated.append(drag.mapper.GetSurfaceCacheTexelsEstimated())
    expect(drag.mapper.IsConverged() and renders > 1 and min(estimated) > 0,
           f"drag: the still camera converges in {renders} renders, each estimating texels "
           f"(least {min(estimated)})")
    expect(same(ao_image(drag.mapper), images["warm"]), "drag: the converged A is the warm window's, bit for bit")
    # A drag again, then the render that ends it, at the still rate: converged at once.
    drag.mapper.Modified()
    drag.window.Render()
    expect(not drag.mapper.IsConverged(), "drag: a cold interactive frame is not converged")
    drag.window.SetDesiredUpdateRate(0.0001)
    drag.window.Render()
    expect(drag.mapper.IsConverged() and same(ao_image(drag.mapper), images["warm"]),
           "drag: the still render that ends a drag converges at once to the warm window's A")

    # Play: each time step (the points moved) drawn once by a still render: each takes the sparse
    # estimate (as without the cache, bit for bit); the camera turned, the step's next render
    # fills the cache.
    play_camera = vtk.vtkCamera()
    play_camera.DeepCopy(camera)
    play, play_off = Scene(poly, 6.0), Scene(poly, 6.0)
    for s, resolution in ((play, 32), (play_off, 0)):
        s.window.SetSize(*SIZE)
        s.renderer.SetActiveCamera(play_camera)
        s.mapper.SetAOModeToConeTraced()
        s.mapper.SetSurfaceCacheResolution(resolution)
    base = vtk_to_numpy(poly.GetPoints().GetData()).copy()
    for step in range(4):
        frame = vtk.vtkPolyData()
        frame.DeepCopy(poly)
        frame.GetPoints().SetData(numpy_to_vtk(base + 0.05 * step * rng.standard_normal(base.shape), deep=True))
        for s in (play, play_off):
            s.mapper.SetInputData(frame)
            s.renderer.ResetCameraClippingRange()
            s.window.Render()
        used = play.mapper.GetSurfaceCacheUsed()
        expect(not used and same(ao_image(play.mapper), ao_image(play_off.mapper)),
               f"Play, step {step}: the sparse estimate, as without the cache (cache used: {used})")
    play_camera.Azimuth(4.0)
    play.renderer.ResetCameraClippingRange()
    play.window.Render()
    expect(play.mapper.GetSurfaceCacheUsed() and play.mapper.GetSurfaceCacheTexelsEstimated() > 0,
           "Play paused, the camera turned: the cache is filled again")

    # Small spheres on screen: the same view in smaller windows. At 64^2 every atom is under
    # LEAST_CACHE_PIXELS in radius: its pixels estimate for themselves (no texel), as the mapper
    # estimating every pixel does. At 128^2 (atoms 5-10 pixels) both kinds of pixels meet in one
    # frame, and in the frame after a turn; every covered pixel has an A.
    small_camera = vtk.vtkCamera()
    small_camera.DeepCopy(camera)
    for size in ((64, 64), (128, 128)):
        cached, every = Scene(poly, 6.0), Scene(poly, 6.0)
        for s, resolution in ((cached, 32), (every, 0)):
            s.window.SetSize(*size)
            s.renderer.SetActiveCamera(small_camera)
            s.actor.SetOrientation(warm.actor.GetOrientation())
            s.mapper.SetAOModeToConeTraced()
            s.mapper.SetSurfaceCacheResolution(resolution)
            s.mapper.SetSparseEstimate(False)
        for s in (cached, every):  # the first render (sparse); the frames below fill the cache
            s.window.Render()
        for frame in range(2):
            small_camera.Azimuth(4.0)
            for s in (cached, every):
                s.renderer.ResetCameraClippingRange()
                s.window.Render()
            a_cached, a_every = ao_image(cached.mapper), ao_image(every.mapper)
            texels_small = cached.mapper.GetSurfaceCacheTexelsEstimated()
            both = np.isfinite(a_cached) & np.isfinite(a_every)
            rms = float(np.sqrt(np.mean((a_cached[both] - a_every[both]) ** 2)))
            largest = float(np.abs(a_cached[both] - a_every[both]).max())
            print(f"{size[0]}^2, frame {frame}: {texels_small} texels; against every pixel's own estimate "
                  f"RMS {rms:.4f}, largest {largest:.4f}", flush=True)
            expect(cached.mapper.GetSurfaceCacheUsed() and
                   np.array_equal(np.isfinite(a_cached), np.isfinite(a_every)),
                   f"{size[0]}^2, frame {frame}: every covered pixel has an A")
            if size[0] == 64:
                expect(texels_small == 0 and largest <= SMALL_EXACT,
                       f"{size[0]}^2, frame {frame}: atoms under {LEAST_CACHE_PIXELS} pixels estimate per pixel "
                       f"(texels {texels_small}, largest difference {largest:.2g} <= {SMALL_EXACT})")
            else:
                expect(texels_small > 0 and rms <= MIXED_RMS,
                       f"{size[0]}^2, frame {frame}: the larger atoms read the cache ({texels_small} texels), "
                       f"RMS {rms:.4f} <= {MIXED_RMS} from every pixel's own estimate")
        for s in (cached, every):
            if s.log["errors"] or s.log["warnings"]:
                failures.append(f"mapper messages: {s.log}")

    # A screenshot renders through a copy of the camera: no texel estimated, the same picture.
    shown = vtk.vtkUnsignedCharArray()
    warm.window.GetPixelData(0, 0, SIZE[0] - 1, SIZE[1] - 1, 0, shown, 0)
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(warm.window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    shot = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).reshape(-1)
    expect(warm.mapper.GetSurfaceCacheTexelsEstimated() == 0, "a screenshot estimates no texel")
    expect(np.array_equal(shot, vtk_to_numpy(shown).reshape(-1)), "the screenshot is the window's picture")
    # A colour map edit and AO-only drawing change the picture, not A: the cache is kept.
    kept = ao_image(warm.mapper)
    lut = warm.mapper.GetLookupTable()
    lut.SetHueRange(0.3, 0.1)
    lut.Build()
    warm.mapper.SetAOOnly(False)
    warm.window.Render()
    expect(warm.mapper.GetSurfaceCacheUsed() and warm.mapper.GetSurfaceCacheTexelsEstimated() == 0 and
           same(ao_image(warm.mapper), kept),
           "a colour map edit and AOOnly off: the cache kept, no texel estimated, the same A")
    warm.mapper.SetAOOnly(True)

    def fresh(data):
        """A new mapper and window (no frame before it) on the same view, 16 cones."""
        s = Scene(data, 6.0)
        s.window.SetSize(*SIZE)
        s.renderer.SetActiveCamera(camera)
        s.actor.SetOrientation(warm.actor.GetOrientation())
        s.mapper.SetAOModeToConeTraced()
        s.mapper.SetNumberOfCones(16)
        s.window.Render()
        return ao_image(s.mapper)

    # A setting changed, then the data: the warm window starts again, as a new mapper does: its
    # next still render takes the sparse estimate, and the turn after it fills the cache as the
    # cold window does.
    def refills(what):
        camera.Azimuth(2.0)
        images, texels = render(scenes)
        expect(warm.mapper.GetSurfaceCacheUsed() and texels["warm"] == texels["cold"] > 0 and
               same(images["warm"], images["cold"]),
               f"{what}: the next turn fills the cache as a cold frame ({texels['warm']:.0f}, "
               f"{texels['cold']:.0f} texels; the same A)")
        return texels

    for s in scenes.values():
        s.mapper.SetNumberOfCones(16)
    images, _ = render(scenes)
    expect(not warm.mapper.GetSurfaceCacheUsed() and same(images["warm"], fresh(poly)),
           "after SetNumberOfCones(16) the warm window's render takes the sparse estimate, as a new mapper's")
    refills("SetNumberOfCones(16)")
    points = vtk_to_numpy(poly.GetPoints().GetData()).copy()
    points[: len(points) // 2] += np.array([0.8, -0.5, 0.3])  # half the atoms move
    moved = vtk.vtkPolyData()
    moved.DeepCopy(poly)
    moved.GetPoints().SetData(numpy_to_vtk(points, deep=True))
    for s in scenes.values():
        s.mapper.SetInputData(moved)
    images, texels = render(scenes)
    expect(not warm.mapper.GetSurfaceCacheUsed() and same(images["warm"], fresh(moved)),
           "after the points moved the warm window's render takes the sparse estimate, as a new mapper's")
    refills("the points moved")

    # More spheres than the cache's memory holds tiles for (SurfaceCacheMaxMemoryInBytes): a pool
    # of tiles, given to the spheres that the view shows large enough. From a view of its own (a
    # camera of its own, turned as a user turns it), against a mapper with a tile for every
    # sphere: the same texels estimated and the same A, bit for bit. First zoomed in on a few
    # atoms, then zoomed out and turned three times: the pool grows from its first 256 tiles,
    # keeping the zoomed view's, and more spheres come into view at each turn. A pool too small
    # for the wide views draws them without the cache, as the cache-off mapper; zoomed in again,
    # it holds the view (it started again empty).
    tile_bytes = 4 * ((32 + 2) ** 2 + (16 + 2) ** 2)
    pool_camera = vtk.vtkCamera()
    pool_camera.DeepCopy(camera)

    def pool_scene(memory_tiles, resolution=32):
        s = Scene(poly, 6.0)
        s.window.SetSize(*SIZE)
        s.renderer.SetActiveCamera(pool_camera)
        s.actor.SetOrientation(warm.actor.GetOrientation())
        s.mapper.SetAOModeToConeTraced()
        s.mapper.SetSurfaceCacheResolution(resolution)
        if memory_tiles:
            s.mapper.SetSurfaceCacheMaxMemoryInBytes(memory_tiles * tile_bytes)
        s.window.Render()  # the first view: the sparse estimate
        return s

    own, pool, tiny = pool_scene(0), pool_scene(POOL_TILES), pool_scene(TINY_POOL_TILES)
    pool_off = pool_scene(0, resolution=0)
    pool_camera.Zoom(ZOOM_IN)
    for step in ("zoomed in", "zoomed out, turned", "turned twice", "turned three times", "zoomed in again"):
        if step == "zoomed out, turned":
            pool_camera.Zoom(1.0 / ZOOM_IN)
        if step == "zoomed in again":
            pool_camera.Zoom(ZOOM_IN)
        else:
            pool_camera.Azimuth(3.0)
            pool_camera.Elevation(1.5)
            pool_camera.OrthogonalizeViewUp()
        out = {}
        for name, s in (("own", own), ("pool", pool), ("tiny", tiny), ("off", pool_off)):
            s.renderer.ResetCameraClippingRange()
            s.window.Render()
            out[name] = (ao_image(s.mapper), s.mapper.GetSurfaceCacheTexelsEstimated(),
                         s.mapper.GetSurfaceCacheUsed())
        expect(out["own"][2] and out["pool"][2] and out["pool"][1] == out["own"][1] and
               same(out["pool"][0], out["own"][0]),
               f"{step}: a pool of {POOL_TILES} tiles for {poly.GetNumberOfPoints()} spheres estimates "
               f"what a tile for each does ({out['pool'][1]}, {out['own'][1]} texels), the same A")
        if step.startswith("zoomed in"):
            expect(out["tiny"][2] and same(out["tiny"][0], out["own"][0]),
                   f"{step}: a pool of {TINY_POOL_TILES} tiles holds the view, the same A")
        else:
            expect(not out["tiny"][2] and same(out["tiny"][0], out["off"][0]),
                   f"{step}: a pool of {TINY_POOL_TILES} tiles, too few for the view: drawn without "
                   f"the cache, as the cache-off mapper")
    # A drag with the mouse, through VTK's interactor and its trackball camera style: the button
    # pressed, the mouse moved (each move renders at the interactor's desired rate: the budget,
    # texels left waiting), the button released (the style's still render completes the cache).
    # Its A is then a fresh mapper's whose cache was filled at that view, bit for bit.
    user_camera = vtk.vtkCamera()
    user_camera.DeepCopy(camera)
    user = Scene(poly, 6.0)
    user.window.SetSize(*SIZE)
    user.renderer.SetActiveCamera(user_camera)
    user.actor.SetOrientation(warm.actor.GetOrientation())
    user.mapper.SetAOModeToConeTraced()
    interactor = vtk.vtkGenericRenderWindowInteractor()
    interactor.SetRenderWindow(user.window)
    interactor.SetInteractorStyle(vtk.vtkInteractorStyleTrackballCamera())
    interactor.Initialize()
    user.renderer.ResetCameraClippingRange()
    user.window.Render()
    x, y = SIZE[0] // 2, SIZE[1] // 2
    interactor.SetEventInformation(x, y)
    interactor.LeftButtonPressEvent()
    for k in range(1, 5):
        interactor.SetEventInformation(x + 8 * k, y + 3 * k)
        interactor.MouseMoveEvent()
        expect(user.window.GetDesiredUpdateRate() >= 1.0 and user.mapper.GetSurfaceCacheUsed() and
               not user.mapper.IsConverged() and user.mapper.GetSurfaceCacheTexelsEstimated() > 0,
               f"mouse move {k}: an interactive render ({user.window.GetDesiredUpdateRate():g} frames a "
               f"second) that leaves texels waiting ({user.mapper.GetSurfaceCacheTexelsEstimated()} "
               f"estimated)")
    interactor.LeftButtonReleaseEvent()
    released = ao_image(user.mapper)
    expect(user.window.GetDesiredUpdateRate() < 1.0 and user.mapper.IsConverged(),
           "mouse released: the still render converges")
    reference = Scene(poly, 6.0)
    reference.window.SetSize(*SIZE)
    reference.actor.SetOrientation(warm.actor.GetOrientation())
    reference.mapper.SetAOModeToConeTraced()
    elsewhere = vtk.vtkCamera()
    elsewhere.DeepCopy(camera)
    reference.renderer.SetActiveCamera(elsewhere)
    reference.window.Render()  # another view first, so that the released view fills the cache
    final = vtk.vtkCamera()
    final.DeepCopy(user_camera)
    reference.renderer.SetActiveCamera(final)
    reference.window.Render()
    expect(reference.mapper.GetSurfaceCacheUsed() and same(released, ao_image(reference.mapper)),
           "mouse released: the A of a fresh mapper that filled its cache at that view, bit for bit")
    for s in list(scenes.values()) + [own, pool, tiny, pool_off, user, reference, play, play_off]:
        if s.log["errors"] or s.log["warnings"]:
            failures.append(f"mapper messages: {s.log}")
    return report(failures)


if __name__ == "__main__":
    sys.exit(main())
