"""vtkParticleAOMapper: A(p) of both AO modes on scenes with known values, against a CPU
ray-casting reference, RayCast's 1/sqrt(rays) convergence, and what is (not) rebuilt.

Run one case: TestAOMapper.py <case>; ctest runs each case as its own entry (under Xvfb). A is
read back as float per pixel with vtkParticleAOMapper.GetAOImage (NaN where no particle is).
Tolerances are stated per case with the measured values in Testing/Benchmarks/RESULTS.md.
"""
import math
import os
import re
import sys

import numpy as np
import vtk
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import particleao
from particleao_testing import FAILURES, AOWindow, ao_image, check, closed_shell, observe, spheres

DATA = os.environ.get("PARTICLEAO_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))
class View(AOWindow):
    """One renderer with a vtkParticleAOMapper in AO-only mode."""

    def __init__(self, poly, size=(240, 240)):
        super().__init__(poly, size)
        self.camera = self.renderer.GetActiveCamera()

    def top_down(self, scale, centre=(0.0, 0.0)):
        self.camera.ParallelProjectionOn()
        self.camera.SetPosition(centre[0], centre[1], 100)
        self.camera.SetFocalPoint(centre[0], centre[1], 0)
        self.camera.SetViewUp(0, 1, 0)
        self.camera.SetParallelScale(scale)
        self.renderer.ResetCameraClippingRange()

    def image(self):
        return ao_image(self.mapper)

    def render_ao(self, mode, rays=1024, per_frame=16):
        """Render until the estimate is complete; returns A per pixel."""
        m = self.mapper
        getattr(m, "SetAOModeTo" + mode)()
        m.SetTotalRays(rays)
        m.SetRaysPerFrame(per_frame)
        m.Modified()  # start a new accumulation
        self.window.Render()
        while mode == "RayCast" and not m.IsConverged():
            self.window.Render()
        return self.image()

    def pixel(self, world):
        """(column, row) of the pixel that shows world point `world`."""
        r = self.renderer
        r.SetWorldPoint(world[0], world[1], world[2], 1.0)
        r.WorldToDisplay()
        x, y, _ = r.GetDisplayPoint()
        return int(math.floor(x)), int(math.floor(y))

    def around(self, image, world, half=1):
        """A at the pixels within `half` of world point `world` (its neighbourhood's mean)."""
        c, r = self.pixel(world)
        patch = image[r - half : r + half + 1, c - half : c + half + 1]
        return float(np.mean(patch))


def plane(n=13, spacing=1.0, radius=0.5):
    g = (np.arange(n) - (n - 1) / 2) * spacing
    x, y = np.meshgrid(g, g)
    return np.column_stack([x.ravel(), y.ravel(), np.zeros(x.size)]), radius


def form_factor(p, centre, a):
    """Cosine-weighted fraction of the hemisphere above +z at p blocked by a sphere of radius a
    that is wholly above p's tangent plane: (a / D)^2 cos(theta) (differential area to sphere)."""
    d = np.asarray(centre, float) - np.asarray(p, float)
    D = np.linalg.norm(d)
    return (a / D) ** 2 * d[2] / D


# Tolerances (|A - exact|), from the measurements in RESULTS.md with a margin.
RAY_MC = 0.03  # 512 rays x 9 pixels: 4 sigma of the Monte Carlo estimate is below 0.03
RAY_TOP = 0.01  # a pixel centre lies up to half a pixel from the top point: neighbours graze it
# ConeTraced, measured with the defaults: 0.000 (lone sphere), 0.020 (plane; 0.048 with the far cones'
# footprints not lifted off the tangent plane, which fails this bar); cones only: 0.042, 0.089.
CONE_OPEN = 0.035
CONE_ANALYTIC = 0.07  # MeanDensity: measured at most 0.043 (9 cones; 0.065 with the footprints not lifted)
# DirectionalOpacity (what Automatic picks here: the spheres do not overlap) is darker by 0.044 to
# 0.092 under the floating sphere (6 or 9 cones): a solid sphere's crossed opacity counted again at
# each overlapping step of a cone, where the step correction assumes an uncorrelated medium.
CONE_ANALYTIC_DIRECTIONAL = 0.10
CONE_CLOSED = 0.05  # issue 18's bar inside a closed shell (measured: the defaults 0.000; see case_closed)


def case_open():
    """A single sphere and a plane of touching spheres: A = 1 at every top point (nothing rises
    above the tangent plane there; for the lone sphere, everywhere)."""
    v = View(spheres([[0, 0, 0]], 2.0))
    v.top_down(3.0)
    v.mapper.SetAORadius(6.0)
    for mode, tol in (("RayCast", 1e-6), ("ConeTraced", CONE_OPEN)):
        A = v.render_ao(mode, rays=256)
        covered = A[np.isfinite(A)]
        check(covered.size > 1000, f"{mode}: the sphere covers {covered.size} pixels")
        worst = float(np.max(np.abs(covered - 1.0))) if mode == "RayCast" else abs(v.around(A, [0, 0, 2], 2) - 1.0)
        check(worst <= tol, f"{mode}: lone sphere, |A - 1| = {worst:.4f} <= {tol}")
    centres, r = plane()
    v = View(spheres(centres, r))
    v.top_down(7.0)
    v.mapper.SetAORadius(3.0)
    for mode, tol in (("RayCast", RAY_TOP), ("ConeTraced", CONE_OPEN)):
        A = v.render_ao(mode, rays=256)
        tops = [v.around(A, [x, y, r], 0) for x, y in [(0, 0), (2, 1), (-3, 2), (1, -4)]]
        worst = max(abs(t - 1.0) for t in tops)
        check(worst <= tol, f"{mode}: open plane, top points |A - 1| = {worst:.4f} <= {tol}")
    check(not v.log["errors"] and not v.log["warnings"], "no errors or warnings")


def worst_inside_shell(v, mode, checked=True, **kw):
    """The largest A that `v` (a View of closed_shell) shows at the central sphere's points facing
    the camera and 36 degrees off it (up and sideways), over 4 cameras inside the shell: VTK's
    default direction and 3 turned ones with roll. `checked`: check that the shell fills each
    view."""
    rng = np.random.default_rng(5)
    views = [(np.array([0.0, 0.0, 1.0]), np.array([0.0, 1.0, 0.0]))]
    for _ in range(3):
        d = rng.normal(size=3)
        d /= np.linalg.norm(d)
        up = rng.normal(size=3)
        up -= d * d.dot(up)
        views.append((d, up / np.linalg.norm(up)))
    worst = 0.0
    for d, up in views:
        v.camera.SetPosition(*(3.5 * d))
        v.camera.SetFocalPoint(0, 0, 0)
        v.camera.SetViewUp(*up)
        v.camera.SetViewAngle(60)
        v.camera.SetClippingRange(0.1, 40)
        A = v.render_ao(mode, **kw)
        if checked:
            check(np.isfinite(A).all(), f"{mode}: the shell fills the view")
        for p in (d, d + 0.6 * up, d - 0.6 * np.cross(d, up)):
            worst = max(worst, v.around(A, list(p / np.linalg.norm(p)), 1))
    return worst


def case_closed():
    """A sphere inside a closed shell of overlapping spheres, seen from inside: A = 0, from VTK's
    default camera direction and from three turned cameras with roll."""
    v = View(spheres(*closed_shell()), size=(120, 120))  # every pixel sees the inside: rays of R = 8 radii
    v.mapper.SetAORadius(8.0)
    worst = worst_inside_shell(v, "RayCast", rays=256)
    check(worst == 0.0, f"RayCast: points inside the shell, largest A = {worst:.4f} (exact 0)")
    # ConeTraced with the defaults: the shell is 4.2 radii away, beyond the near field
    # (NearFieldLength 2.5), where the cones read a mean-density pyramid that dilutes a layer one
    # sphere thick (the shell's spheres overlap, so Automatic reads the mean). But the near field
    # there is empty and every cone meets the shell: the near field is extended to the AO radius
    # (glsl/ParticleAOConeTracedEstimatorFS.glsl), and its rays' quarters close where the shell's
    # spheres together cover them. Measured 0.0000; without the extension 0.45, with it but each
    # ray's largest single cover (the cover table before) 0.18.
    worst = worst_inside_shell(v, "ConeTraced")
    check(worst <= CONE_CLOSED, f"ConeTraced defaults: largest A = {worst:.4f} inside the shell "
          f"(exact 0, issue 18's bar {CONE_CLOSED})")
    check(v.mapper.GetConePyramidUsed() == v.mapper.MEAN_DENSITY, "Automatic: MeanDensity (overlapping spheres)")
    # The cones alone (no near field) see through the shell at coarse levels (documented at
    # SetConeLevelBias; measured 0.68); the directional opacity pyramid keeps the crossed shell
    # opaque at coarse levels (0.29; with 32 cones 0.13: the cones' gaps between the shell's
    # spheres remain), and reading 2 levels finer with 32 cones closes it (0.006).
    v.mapper.SetNearFieldRays(0)
    default = worst_inside_shell(v, "ConeTraced")
    check(default > 0.5, f"ConeTraced cones alone: A = {default:.4f} inside the shell (known dilution, > 0.5)")
    v.mapper.SetConePyramidToDirectionalOpacity()
    directional = worst_inside_shell(v, "ConeTraced")
    check(directional <= 0.4 and directional < default - 0.3,
          f"ConeTraced cones alone, DirectionalOpacity: A = {directional:.4f} inside the shell "
          f"(<= 0.4, mean density's {default:.4f} - 0.3)")
    v.mapper.SetConePyramidToMeanDensity()
    v.mapper.SetNumberOfCones(32)
    v.mapper.SetConeLevelBias(2.0)
    worst = worst_inside_shell(v, "ConeTraced")
    check(worst <= CONE_CLOSED, f"ConeTraced cones alone, 32 cones 2 levels finer: A = {worst:.4f} "
          f"(exact 0, tolerance {CONE_CLOSED})")


def case_analytic():
    """Top points of a plane of spheres beside a large sphere that floats above it:
    A = 1 - (a / D)^2 cos(theta), the form factor of a sphere seen from a plane."""
    centres, r = plane(n=17)
    big, a = [0.0, 0.0, 4.0], 2.0
    poly = spheres(np.vstack([centres, [big]]), np.concatenate([np.full(len(centres), r), [a]]))
    # The view holds the five points at 0.06 units per pixel (the whole plane and sphere are in
    # the scene, most of the plane outside the view: the ray caster's 512 rays cost per pixel).
    v = View(poly, size=(180, 180))
    v.top_down(5.5, centre=(-1.0, -1.0))
    v.mapper.SetAORadius(9.0)
    points = [[x, y, r] for x, y in [(3, 0), (0, 4), (-5, 0), (3, 3), (0, -6)]]
    exact = [1.0 - form_factor(p, big, a) for p in points]
    for mode, kind, tol in (("RayCast", "", RAY_MC), ("ConeTraced", "MeanDensity", CONE_ANALYTIC),
                            ("ConeTraced", "DirectionalOpacity", CONE_ANALYTIC_DIRECTIONAL),
                            ("ConeTraced", "Automatic", CONE_ANALYTIC_DIRECTIONAL)):
        if kind:
            getattr(v.mapper, "SetConePyramidTo" + kind)()
        A = v.render_ao(mode, rays=512, per_frame=4)
        got = [v.around(A, p, 1) for p in points]
        for p, e, g in zip(points, exact, got):
            check(abs(g - e) <= tol, f"{mode} {kind}: top point {p[:2]}: A = {g:.4f}, exact {e:.4f} (tolerance {tol})")
    check(v.mapper.GetConePyramidUsed() == 1, "Automatic picks DirectionalOpacity (disjoint spheres)")
    check(not v.log["warnings"], "no warnings (loop budget)")


def primary_hits(v, poly, pixels):
    """CPU: the sphere and surface point seen through each pixel centre (parallel camera)."""
    c = vtk_to_numpy(poly.GetPoints().GetData()).astype(float)
    rad = vtk_to_numpy(poly.GetPointData().GetArray("radius")).astype(float)
    out = []
    ren = v.renderer
    for col, row in pixels:
        ren.SetDisplayPoint(col + 0.5, row + 0.5, 0.0)
        ren.DisplayToWorld()
        w = ren.GetWorldPoint()
        o = np.array(w[:3]) / w[3]
        d = np.array(v.camera.GetDirectionOfProjection())
        oc = o - c
        b = oc @ d
        disc = b * b - (np.einsum("ij,ij->i", oc, oc) - rad**2)
        t = np.where(disc >= 0, -b - np.sqrt(np.maximum(disc, 0)), np.inf)
        k = int(np.argmin(t))
        if not np.isfinite(t[k]):
            out.append(None)
            continue
        p = o + t[k] * d
        out.append((p, (p - c[k]) / rad[k]))
    return out


def cpu_accessibility(p, n, centres, radii, R, rays, rng):
    """CPU reference of A(p): cosine-weighted rays against every sphere within reach."""
    near = np.linalg.norm(centres - p, axis=1) <= R + radii
    c, r = centres[near], radii[near]
    u1, u2 = rng.random(rays), rng.random(rays)
    s = np.sqrt(u1)
    local = np.column_stack([s * np.cos(2 * np.pi * u2), s * np.sin(2 * np.pi * u2), np.sqrt(1 - u1)])
    t1 = np.cross(n, [1.0, 0, 0] if abs(n[0]) < 0.9 else [0, 1.0, 0])
    t1 /= np.linalg.norm(t1)
    t2 = np.cross(n, t1)
    d = local[:, :1] * t1 + local[:, 1:2] * t2 + local[:, 2:] * n
    o = p + n * 1e-6
    oc = o - c  # spheres x 3
    b = d @ oc.T  # rays x spheres
    cq = np.einsum("ij,ij->i", oc, oc) - r**2
    disc = b * b - cq
    t0 = -b - np.sqrt(np.maximum(disc, 0))
    hit = (disc >= 0) & (t0 > 0) & (t0 <= R)
    return 1.0 - np.mean(np.any(hit, axis=1))


def rgb(window):
    """The window's colours (vtkWindowToImageFilter: what a screenshot saves)."""
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    return vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).copy()


def real_view(size=(200, 200)):
    reader = particleao.vtkParticlePDBReader()
    reader.SetFileName(os.path.join(DATA, "il2.pdb"))
    reader.Update()
    poly = reader.GetOutput()
    v = View(poly, size=size)
    v.renderer.ResetCamera()
    v.camera.ParallelProjectionOn()
    v.renderer.ResetCamera()
    return v, poly


def case_cpu_reference():
    """RayCast (GPU, 1024 rays) against a CPU ray caster (8192 rays) at 40 pixels of real data
    (il2.pdb), each point and normal found by the CPU itself: |difference| within 4 sigma."""
    v, poly = real_view()
    A = v.render_ao("RayCast", rays=1024, per_frame=16)
    R = v.mapper.GetAORadiusUsed()
    rng = np.random.default_rng(7)
    rows, cols = np.nonzero(np.isfinite(A))
    pick = rng.choice(len(rows), 120, replace=False)
    hits = primary_hits(v, poly, [(cols[i], rows[i]) for i in pick])
    centres = vtk_to_numpy(poly.GetPoints().GetData()).astype(float)
    radii = vtk_to_numpy(poly.GetPointData().GetArray("radius")).astype(float)
    tested, bad = 0, 0
    worst = 0.0
    for i, h in zip(pick, hits):
        if h is None or tested == 40:
            continue
        # interior pixels only: the GPU sees the same sphere at all four pixel neighbours
        r_, c_ = rows[i], cols[i]
        if not np.all(np.isfinite(A[r_ - 1 : r_ + 2, c_ - 1 : c_ + 2])):
            continue
        ref = cpu_accessibility(h[0], h[1], centres, radii, R, 8192, rng)
        gpu = float(A[r_, c_])
        sigma = math.sqrt(max(ref * (1 - ref), 0.01) * (1 / 1024 + 1 / 8192))
        worst = max(worst, abs(gpu - ref) / sigma)
        bad += abs(gpu - ref) > 4 * sigma + 0.02  # + pixel-centre mismatch at sharp creases
        tested += 1
    check(tested == 40, f"{tested} interior pixels compared")
    check(bad <= 1, f"GPU RayCast = CPU reference within 4 sigma at {tested - bad} of {tested} pixels (worst {worst:.2f} sigma)")


def case_convergence():
    """RayCast error against a 2048-ray reference falls like 1/sqrt(rays) on il2.pdb."""
    v, _ = real_view(size=(160, 160))
    ref = v.render_ao("RayCast", rays=2048, per_frame=32)
    mask = np.isfinite(ref)
    ns, errors = [4, 16, 64, 256], []
    for n in ns:
        A = v.render_ao("RayCast", rays=n, per_frame=4)
        rmse = float(np.sqrt(np.mean((A[mask] - ref[mask]) ** 2)))
        # the reference's own variance adds rmse^2 * n / 2048: remove it
        errors.append(rmse * math.sqrt(1.0 / (1.0 + n / 2048.0)))
        print(f"rays {n:4d}: RMSE {rmse:.4f}")
    slope = np.polyfit(np.log(ns), np.log(errors), 1)[0]
    check(-0.6 <= slope <= -0.4, f"log RMSE vs log rays slope {slope:.3f} (1/sqrt(rays): -0.5)")


def case_scene_cpu_gpu():
    """The ConeTraced scene's density voxelized by compute shaders and on the CPU (what a GL that
    runs on the CPU gets by default) gives the same A: the two paths differ by the coverage
    formula's float rounding only (measured max 2.7e-6 on rho.pdb). The same for the directional
    opacity pyramid (ConePyramid DirectionalOpacity: glsl/ParticleAOPyramidDownsampleDirectional
    .glsl against BuildDirectionalPyramidCPU; measured max 3.6e-6: its GL_RGB16F texture rounds
    both to the same half floats)."""
    by_kind = {}
    for kind, tolerance in (("MeanDensity", 1e-4), ("DirectionalOpacity", 1e-4)):
        images = {}
        for where in ("gpu", "cpu"):
            os.environ["PARTICLEAO_SCENE_VOXELIZER"] = where  # read at each scene build
            v, _ = real_view(size=(160, 160))
            v.camera.Azimuth(35)
            v.camera.Roll(20)
            v.renderer.ResetCameraClippingRange()
            v.mapper.SetAOModeToConeTraced()
            getattr(v.mapper, "SetConePyramidTo" + kind)()
            v.window.Render()
            check(v.mapper.GetSceneDensityOnCPU() == (where == "cpu"),
                  f"{kind}, PARTICLEAO_SCENE_VOXELIZER={where}: density on the CPU is "
                  f"{v.mapper.GetSceneDensityOnCPU()}")
            images[where] = v.image()
            check(not v.log["errors"] and not v.log["warnings"], f"{kind}, {where}: no errors or warnings")
        del os.environ["PARTICLEAO_SCENE_VOXELIZER"]
        a, b = images["gpu"], images["cpu"]
        both = np.isfinite(a) & np.isfinite(b)
        worst = float(np.max(np.abs(a[both] - b[both])))
        check(both.sum() > 2000 and worst <= tolerance,
              f"{kind}: GPU and CPU scenes: max |A difference| {worst:.2e} <= {tolerance:g} "
              f"over {both.sum()} pixels")
        by_kind[kind] = a
    # The two pyramids give different A (the kind reaches the shader).
    moved = float(np.nanmean(np.abs(by_kind["MeanDensity"] - by_kind["DirectionalOpacity"])))
    check(moved > 1e-3, f"MeanDensity and DirectionalOpacity differ (mean |A difference| {moved:.4f})")
    # By default: the CPU under a GL that runs on the CPU (llvmpipe here), else the GPU.
    v, _ = real_view(size=(64, 64))
    v.mapper.SetAOModeToConeTraced()
    v.window.Render()
    renderer = [l for l in v.window.ReportCapabilities().splitlines() if "renderer string" in l]
    software = any(name in renderer[0].lower() for name in ("llvmpipe", "softpipe", "swrast"))
    check(v.mapper.GetSceneDensityOnCPU() == software,
          f"default ({renderer[0].split(':')[-1].strip()}): density on the CPU is "
          f"{v.mapper.GetSceneDensityOnCPU()}")


def case_pyramid_automatic():
    """ConePyramid Automatic picks the directional opacity pyramid for spheres that hardly
    overlap and the mean density for overlapping ones, by the union fraction (the clamped level-0
    density's volume over the sum of the spheres' volumes): a lattice of disjoint spheres has
    exactly 1 (exact coverage); the same lattice with every sphere twice sum(min(1, 2 d)) /
    (2 sum(d)) over the single lattice's level 0 d (vtkParticleVoxelizer on the same grid; 1/2
    but for the voxels the spheres cover partly); il2.pdb's atoms 0.535, the granular drum 1.000.
    On both scene paths (the GPU's level 0 is read back for it). The explicit kinds are kept as
    asked."""
    g = np.arange(6) * 2.5
    lattice = np.array(np.meshgrid(g, g, g, indexing="ij")).reshape(3, -1).T
    drum = particleao.vtkParticleLAMMPSDumpReader()
    drum.SetFileName(os.path.join(DATA, "drum.lammpstrj"))
    drum.UpdateInformation()
    drum.UpdateTimeStep(drum.GetOutputInformation(0).Get(vtk.vtkStreamingDemandDrivenPipeline.TIME_STEPS())[-1])
    reader = particleao.vtkParticlePDBReader()
    reader.SetFileName(os.path.join(DATA, "il2.pdb"))
    reader.Update()
    il2 = reader.GetOutput()
    single = spheres(lattice, np.ones(len(lattice)))
    voxelizer = particleao.vtkParticleVoxelizer()
    voxelizer.SetInputData(single)
    voxelizer.SetResolution(64)  # the mapper's VoxelResolution, over the same bounds
    voxelizer.SetBackendToCPU()  # no GL context of its own next to the windows
    voxelizer.Update()
    d = vtk_to_numpy(voxelizer.GetOutput().GetPointData().GetArray("density")).astype(np.float64)
    twice = float(np.minimum(1.0, 2.0 * d).sum() / (2.0 * d.sum()))
    scenes = [("disjoint lattice", single, 1.0, 1e-4, 1),
              ("lattice twice", spheres(np.vstack([lattice, lattice]), np.ones(2 * len(lattice))), twice, 1e-4, 0),
              ("il2.pdb", il2, 0.535, 0.005, 0),
              ("drum", drum.GetOutput(), 1.0, 1e-3, 1)]
    v = View(single, size=(64, 64))  # one window, its input swapped: as a user loads new data
    v.mapper.SetAOModeToConeTraced()
    check(v.mapper.GetConePyramid() == v.mapper.AUTOMATIC, "ConePyramid defaults to Automatic")
    for where in ("gpu", "cpu"):
        os.environ["PARTICLEAO_SCENE_VOXELIZER"] = where  # read at each scene build
        for name, poly, union, tolerance, used in scenes:
            v.mapper.SetInputData(poly)
            v.mapper.SetConePyramidToAutomatic()
            v.renderer.ResetCamera()
            v.window.Render()
            got = v.mapper.GetSceneUnionFraction()
            check(abs(got - union) <= tolerance, f"{where}, {name}: union fraction {got:.5f} ({union} +- {tolerance})")
            check(v.mapper.GetConePyramidUsed() == used,
                  f"{where}, {name}: Automatic uses {['MeanDensity', 'DirectionalOpacity'][used]} "
                  f"(got {v.mapper.GetConePyramidUsed()})")
            for kind, expected in (("MeanDensity", 0), ("DirectionalOpacity", 1)):
                getattr(v.mapper, "SetConePyramidTo" + kind)()
                v.window.Render()
                check(v.mapper.GetConePyramidUsed() == expected and v.mapper.GetSceneUnionFraction() == -1.0,
                      f"{where}, {name}: {kind} as asked (used {v.mapper.GetConePyramidUsed()}, "
                      f"union {v.mapper.GetSceneUnionFraction()})")
            check(not v.log["errors"] and not v.log["warnings"], f"{where}, {name}: no errors or warnings")
    del os.environ["PARTICLEAO_SCENE_VOXELIZER"]


def case_rebuilds():
    """A camera move re-renders AO without rebuilding the grid or the pyramid; a data change
    rebuilds; ray accumulation restarts on either, and on an AO setting, not on a colour one."""
    v, poly = real_view(size=(120, 120))
    m = v.mapper
    m.SetAOModeToConeTraced()
    v.window.Render()
    check(m.GetNumberOfSceneBuilds() == 1, f"first render builds once ({m.GetNumberOfSceneBuilds()})")
    for _ in range(5):
        v.camera.Azimuth(20)
        v.window.Render()
    check(m.GetNumberOfSceneBuilds() == 1, f"5 camera moves: still 1 build ({m.GetNumberOfSceneBuilds()})")
    m.SetAOModeToRayCast()
    m.SetRaysPerFrame(4)
    v.window.Render()
    v.window.Render()
    check(m.GetNumberOfAccumulatedRays() == 8, f"two still frames accumulate 8 rays ({m.GetNumberOfAccumulatedRays()})")
    v.camera.Elevation(10)
    v.window.Render()
    check(m.GetNumberOfAccumulatedRays() == 4, f"a camera move restarts accumulation ({m.GetNumberOfAccumulatedRays()})")
    # Colours are not A: a colour map edit, another colouring, AO-only drawing change the
    # picture and keep the accumulation (as a ParaView user recolours a converging view); an AO
    # setting, or Modified() itself, restarts it.
    lut = vtk.vtkLookupTable()
    lut.SetHueRange(0.0, 0.6)
    lut.Build()
    m.SetLookupTable(lut)
    m.SetScalarModeToUsePointFieldData()
    m.SelectColorArray("radius")
    m.SetScalarRange(1.0, 2.0)
    m.SetAOOnly(False)
    v.window.Render()
    before = rgb(v.window)  # (its render accumulates 4 rays more)
    rays = m.GetNumberOfAccumulatedRays()
    for what, change in (("the lookup table's colours edited", lambda: (lut.SetHueRange(0.6, 0.0), lut.Build())),
                         ("ScalarVisibility off", lambda: m.SetScalarVisibility(False)),
                         ("AOOnly on", lambda: m.SetAOOnly(True))):
        change()
        v.window.Render()
        after = rgb(v.window)
        check(m.GetNumberOfAccumulatedRays() == rays + 8 and not np.array_equal(before, after),
              f"{what}: the picture changes, the accumulation goes on ({rays} -> "
              f"{m.GetNumberOfAccumulatedRays()} rays in two renders)")
        before, rays = after, m.GetNumberOfAccumulatedRays()
    m.SetAORadius(1.1 * m.GetAORadiusUsed())
    v.window.Render()
    check(m.GetNumberOfAccumulatedRays() == 4, f"an AO setting (AORadius) restarts it ({m.GetNumberOfAccumulatedRays()})")
    v.window.Render()
    m.Modified()
    v.window.Render()
    check(m.GetNumberOfAccumulatedRays() == 4, f"so does Modified() ({m.GetNumberOfAccumulatedRays()})")
    builds = m.GetNumberOfSceneBuilds()
    poly.GetPoints().SetPoint(0, 1.0, 2.0, 3.0)
    poly.GetPoints().Modified()
    poly.Modified()
    v.window.Render()
    check(m.GetNumberOfSceneBuilds() == builds + 1, f"a data change rebuilds ({builds} -> {m.GetNumberOfSceneBuilds()})")
    m.SetVoxelResolution(32)
    m.SetAOModeToConeTraced()
    v.window.Render()
    check(m.GetNumberOfSceneBuilds() == builds + 2, "a voxel resolution change rebuilds")
    m.SetAOModeToNone()
    v.window.Render()
    check(m.GetNumberOfSceneBuilds() == builds + 2, "AO mode None builds nothing")


def case_cone_vs_ray():
    """ConeTraced against converged RayCast on real data (il2.pdb): the error stays bounded."""
    v, _ = real_view()
    ref = v.render_ao("RayCast", rays=1024, per_frame=16)
    A = v.render_ao("ConeTraced")
    mask = np.isfinite(ref)
    check(np.array_equal(mask, np.isfinite(A)), "both modes cover the same pixels")
    rmse = float(np.sqrt(np.mean((A[mask] - ref[mask]) ** 2)))
    bias = float(np.mean(A[mask] - ref[mask]))
    print(f"ConeTraced vs RayCast: RMSE {rmse:.4f}, mean difference {bias:+.4f}")
    # Measured 2026-12-24 (the defaults: the near field's quarters, 9 cones): RMSE 0.027, mean
    # -0.005 (the far field's slight darkness, TestAOAccuracy.py; RayCast's 1024 rays add their
    # own noise, RMSE 0.011-0.014). Before: 0.032 / -0.008, and 0.044 / -0.020 with 16 rays. The
    # bars leave 30 % above the RMSE measured.
    check(rmse <= 0.035, f"RMSE {rmse:.4f} <= 0.035")
    check(abs(bias) <= 0.015, f"|mean difference| {abs(bias):.4f} <= 0.015")


def case_compose():
    """The impostors with AO compose with VTK: picking finds the actor and the point, vtkSSAOPass
    renders them (None and ConeTraced), perspective and parallel cameras give covered pixels."""
    v, poly = real_view(size=(160, 160))
    m = v.mapper
    m.SetAOOnly(False)
    m.SetAOModeToConeTraced()
    v.window.Render()
    picker = vtk.vtkPropPicker()
    picked = picker.Pick(80, 80, 0, v.renderer)
    check(picked and picker.GetActor() is v.actor, "vtkPropPicker picks the AO actor at the centre")
    selector = vtk.vtkHardwareSelector()
    selector.SetRenderer(v.renderer)
    selector.SetArea(70, 70, 90, 90)
    selector.SetFieldAssociation(vtk.vtkDataObject.FIELD_ASSOCIATION_POINTS)
    selection = selector.Select()
    ids = selection.GetNode(0).GetSelectionList() if selection.GetNumberOfNodes() else None
    check(ids is not None and ids.GetNumberOfTuples() > 0, f"vtkHardwareSelector selects points ({ids.GetNumberOfTuples() if ids else 0})")
    check(ids is not None and max(vtk_to_numpy(ids)) < poly.GetNumberOfPoints(), "selected ids are input points")
    for parallel in (True, False):
        v.camera.SetParallelProjection(parallel)
        v.renderer.ResetCamera()
        A = v.render_ao("ConeTraced")
        check(np.isfinite(A).sum() > 2000, f"{'parallel' if parallel else 'perspective'} camera: {np.isfinite(A).sum()} pixels with AO")
    ssao = vtk.vtkSSAOPass()
    ssao.SetRadius(2.0)
    basic = vtk.vtkRenderStepsPass()
    ssao.SetDelegatePass(basic)
    v.renderer.SetPass(ssao)
    for mode in ("None", "ConeTraced"):
        getattr(m, "SetAOModeTo" + mode)()
        v.window.Render()
        pixels = vtk.vtkUnsignedCharArray()
        v.window.GetPixelData(0, 0, 159, 159, 0, pixels, 0)
        rgb = vtk_to_numpy(pixels).reshape(-1, 3).astype(int)
        lit = int(np.sum(rgb.sum(axis=1) > 30))
        check(lit > 2000, f"under vtkSSAOPass, AO mode {mode}: {lit} lit pixels")
    check(not v.log["errors"], "no errors")


def rss_mb():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return 0.0


def case_stress_repeated():
    """300 renders, the data changing at every one (count, positions, radii), both AO modes:
    every change rebuilds once, the GPU bytes for a given size do not grow (no GL object kept
    from one build to the next), the process does not grow (llvmpipe keeps GL objects in host
    memory, so a leaked texture or buffer shows there), no errors."""
    rng = np.random.default_rng(3)
    v = View(spheres(rng.random((100, 3)) * 10, 0.5), size=(96, 96))
    m = v.mapper
    sizes, gpu, rss = [1000, 3000, 2000], {}, []
    for i in range(300):
        n = sizes[i % 3]
        poly = spheres(rng.random((n, 3)) * 20, 0.3 + 0.4 * rng.random(n))
        m.SetInputData(poly)
        if i % 2:
            m.SetAOModeToRayCast()
        else:
            m.SetAOModeToConeTraced()
        if i == 0:
            v.renderer.ResetCamera()
        v.window.Render()
        gpu.setdefault((n, i % 2), []).append(m.GetGPUBytes())
        if i in (50, 299):
            rss.append(rss_mb())
    check(m.GetNumberOfSceneBuilds() == 300, f"300 data changes, {m.GetNumberOfSceneBuilds()} builds")
    # (random bounds and radii change the grid's cell count a little: bytes vary, never grow)
    grows = {k: (max(b[: len(b) // 3]), max(b[-len(b) // 3 :])) for k, b in gpu.items()}
    check(all(late <= early for early, late in grows.values()),
          f"GPU bytes per (particles, mode), most in the first vs the last third of the renders: {grows}")
    growth = rss[1] - rss[0]
    check(growth < 40.0, f"resident memory from render 50 to 300: {rss[0]:.0f} -> {rss[1]:.0f} MB (< 40 MB growth)")
    m.ReleaseGraphicsResources(v.window)
    check(m.GetGPUBytes() == 0, f"ReleaseGraphicsResources frees the GPU side ({m.GetGPUBytes()} bytes left)")
    v.window.Render()
    check(m.GetNumberOfSceneBuilds() == 301, "renders again after ReleaseGraphicsResources")
    check(not v.log["errors"], "no errors")


def case_stress_invalid():
    """Bad particles: NaN or Inf coordinates, negative radii: a clear error naming the particle,
    the particles still drawn without AO, and AO back once the data is fixed. Empty input, one
    particle, zero radii, 1e5 coincident particles: no error, the right A."""
    v = View(spheres([[0, 0, 0], [3, 0, 0], [0, 3, 0]], 1.0))
    v.top_down(6.0)
    m = v.mapper
    m.SetAOModeToConeTraced()
    for label, centres, radii in (("NaN coordinate", [[0, 0, 0], [np.nan, 0, 0], [0, 3, 0]], 1.0),
                                  ("Inf coordinate", [[0, 0, 0], [3, 0, 0], [0, np.inf, 0]], 1.0),
                                  ("negative radius", [[0, 0, 0], [3, 0, 0], [0, 3, 0]], [1.0, -1.0, 1.0])):
        v.log["errors"].clear()
        m.SetInputData(spheres(centres, radii))
        v.window.Render()
        errors = " ".join(v.log["errors"])
        check("Cannot compute ambient occlusion" in errors and ("point 1" in errors or "point 2" in errors),
              f"{label}: error names the particle: {errors[:160]!r}")
    # A voxel grid beyond the GPU's limits (llvmpipe: 128 MiB per storage buffer): an error that
    # names the resolution that fits, drawn without AO; on a software GL (density voxelized on the
    # CPU, then uploaded) the limit is checked before the CPU fills the grid (it used to allocate
    # 16 GB, then fail at the texture upload with a bare GL error).
    m.SetInputData(spheres([[0, 0, 0], [3, 0, 0], [0, 3, 0]], 1.0))
    m.SetVoxelResolution(2048)
    v.log["errors"].clear()
    v.window.Render()
    errors = " ".join(v.log["errors"])
    check("Cannot compute ambient occlusion" in errors and re.search(r"resolution of at most \d+", errors),
          f"resolution 2048: a clear error naming the resolution that fits: {errors[-220:]!r}")
    m.SetVoxelResolution(64)
    v.log["errors"].clear()
    A = v.render_ao("ConeTraced")
    check(np.isfinite(A).sum() > 500 and not v.log["errors"], "fixed data: AO again, no error")
    m.SetInputData(vtk.vtkPolyData())
    v.window.Render()
    check(not v.log["errors"], "empty input: no error")
    m.SetInputData(spheres([[0, 0, 0]], 1.0))
    for mode in ("ConeTraced", "RayCast"):
        A = v.render_ao(mode, rays=32)
        check(abs(v.around(A, [0, 0, 1], 1) - 1.0) < 0.05, f"{mode}: one particle, A = 1 at its top")
    m.SetInputData(spheres([[0, 0, 0], [1, 1, 1]], 0.0))
    v.window.Render()
    check(not v.log["errors"], "zero radii: no error (nothing to draw)")
    # 1e5 coincident particles: each covers every voxel of a grid fitted to it, so the scatter
    # costs 1e5 x resolution^3 coverage evaluations: a coarse grid keeps llvmpipe in seconds.
    v = View(spheres(np.zeros((100000, 3)), 1.0), size=(48, 48))
    v.top_down(1.5)
    m = v.mapper
    m.SetVoxelResolution(8)
    A = v.render_ao("ConeTraced")
    top = v.around(A, [0, 0, 1], 1)
    check(top > 0.85, f"ConeTraced: 1e5 coincident particles, A = {top:.3f} at the top (exact 1)")
    check(not v.log["errors"], "no errors")
    # Ray casting meets 1e5 spheres in one cell: beyond llvmpipe's per-pixel loop budget that is a
    # warning naming the budget, and pixels without a finished ray show A = 1 (exact here).
    A = v.render_ao("RayCast", rays=2, per_frame=1)
    top = v.around(A, [0, 0, 1], 1)
    warned = any("loop budget" in w for w in v.log["warnings"])
    if warned:  # GetAOImage: NaN = no estimate at that pixel
        check(np.isnan(top), "RayCast: 1e5 coincident particles beyond the loop budget: warned, no estimate")
    else:
        check(abs(top - 1.0) < 1e-6, f"RayCast: 1e5 coincident particles, A = {top:.3f} at the top")
    check(not v.log["errors"], "no errors")


def case_stress_offset():
    """Coordinates offset by 1e7 with a small extent: the same A as at the origin (the
    view-to-scene transform is composed in double)."""
    rng = np.random.default_rng(11)
    centres = rng.random((400, 3)) * 12
    images = []
    for offset in (0.0, 1e7):
        v = View(spheres(centres + offset, 0.8), size=(128, 128))
        v.camera.ParallelProjectionOn()
        v.camera.SetFocalPoint(offset + 6, offset + 6, offset + 6)
        v.camera.SetPosition(offset + 6, offset + 6, offset + 60)
        v.camera.SetParallelScale(8)
        v.camera.SetClippingRange(30, 80)
        images.append(v.render_ao("ConeTraced"))
    a, b = images
    both = np.isfinite(a) & np.isfinite(b)
    check(both.sum() > 0.9 * np.isfinite(a).sum(), f"same covered pixels ({both.sum()} of {np.isfinite(a).sum()})")
    diff = float(np.sqrt(np.mean((a[both] - b[both]) ** 2)))
    check(diff < 0.02, f"A at offset 1e7 vs at the origin: RMSE {diff:.4f} (< 0.02)")


CASES = {name[5:]: f for name, f in globals().items() if name.startswith("case_")}

if __name__ == "__main__":
    if len(sys.argv) != 2 or sys.argv[1] not in CASES:
        sys.exit("usage: TestAOMapper.py " + "|".join(CASES))
    CASES[sys.argv[1]]()
    sys.exit(1 if FAILURES else 0)
