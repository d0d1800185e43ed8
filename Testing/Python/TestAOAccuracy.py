"""The AO accuracy suite (ctest -L ao, entries AOAccuracy.<data>.<radius>): vtkParticleAOMapper's
A, pixel by pixel, against the independent Embree reference (Testing/Reference, no shared code),
from views a user would take: random camera rotations with roll, perspective and parallel
projections, an actor rotated, moved and scaled, and VTK's default view.

Per view, over the pixels both images cover:
  ConeTraced with the mapper defaults: RMSE, |mean error| and the largest pixel error within
                                       the bars of CONE below
  RayCast, converged with 1024 rays:   RMSE <= 0.02 and |mean A - reference mean A| <= 0.01,
                                       on the views of RAY_VIEWS (each kind of view once: VTK's
                                       default, a turned perspective and a turned parallel
                                       camera, a rotated and a scaled actor; its 1024 rays are
                                       90 % of the suite's time, so not on all 14)
and the two images cover the same pixels (at most 0.5 % of them differ, silhouettes only).
The ConeTraced bars are per data set and AO radius (CONE, CONE_MAX): at the smaller radius
issue 18's (RMSE 0.03, largest error 0.25) on every view, at both radii (the larger radius holds
it with the mapper's 9 cones: 0.028-0.029; with 6 cones 0.029-0.033 fails it). The mean-error bars are
the present estimator's with a margin. The near field (the mapper's NearFieldRays, NearFieldLength: 32 thick rays against the
spheres within 2.5 radii, whose covers come from a table) reaches the whole AO radius at the
smaller radius; at the larger one the error left is the far field's, beyond 2.5 radii: with the
mapper's ConePyramid Automatic the proteins read the mean-density pyramid and the granular drum
the directional opacity pyramid (the mean density left it too bright, RMSE 0.050, largest
errors 0.31). With the near field's 16 rays of the last release (NearFieldRays
16) il2's and the drum's smaller radius fail the 0.03 bar (0.032, 0.039); without a near field the RMSE is 0.064-0.072 on
the proteins and 0.11-0.15 on the drum, and every data set fails.
The reference uses 32 x 32 stratified cosine-weighted rays per pixel (its own error is far below
RayCast's 1024 random rays: 0.014 RMS at these radii). A failure names the view; every view's
row is printed.

Usage: TestAOAccuracy.py <reference executable> <data set> <radius index> [--table FILE]
           [--set Setter=value ...] [--cone-only]
--set calls vtkParticleAOMapper.Set<Setter>(value) before the views (e.g. --set NearFieldLength=3.0),
--cone-only skips RayCast: with them the script measures an estimator's variant against the
reference (the bars still apply; RESULTS.md lists such runs).
"""
import math
import os
import sys

import numpy as np
import vtk
from vtkmodules.util.numpy_support import vtk_to_numpy

import particleao
from particleao_testing import AOWindow, ao_image

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Reference"))
from reference_ao import camera_of, reference_image  # noqa: E402

DATA = os.environ.get("PARTICLEAO_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "Data"))
SIZE = (128, 128)
RAY_RMSE, RAY_MEAN, COVER = 0.02, 0.01, 0.005
# (Data set, radius index) -> ConeTraced (RMSE, |mean error|, largest |A - reference| of a pixel)
# bars: issue 18's RMSE 0.03 and largest error 0.25 everywhere. Measured (worst view, the
# defaults: 9 cones, ConePyramid Automatic): il2 0.019 / 0.0285 RMSE, adk 0.018 / 0.028, drum
# 0.022 / 0.028; largest errors il2 0.13 / 0.16, adk 0.13 / 0.16, drum 0.18 / 0.20 (the far
# field's); mean error of the worst view at the larger radius il2 -0.006, adk -0.009, drum
# -0.011 (-0.010 / -0.012 / -0.013 before the far steps' correlation, RESULTS.md "A far closed
# layer"). With 6 cones the larger radius is 0.033 / 0.029 / 0.031 (il2 and the drum fail). The
# drum's larger radius is Automatic's DirectionalOpacity (its spheres do not overlap); with the
# mean density (6 cones) it is 0.050 / 0.31 / +0.031 and fails. The proteins' mean errors were
# -0.019 / -0.018 before the far footprints cleared the tangent plane by a quarter footprint.
CONE = {("il2", 0): (0.03, 0.02, 0.25), ("il2", 1): (0.03, 0.02, 0.25),
        ("adk", 0): (0.03, 0.02, 0.25), ("adk", 1): (0.03, 0.02, 0.25),
        ("drum", 0): (0.03, 0.02, 0.25), ("drum", 1): (0.03, 0.02, 0.25)}
RAYS, RAYS_PER_FRAME, REFERENCE_RAYS_SQRT = 1024, 16, 32
RAY_VIEWS = ("default", "random0", "random1", "actor-rotated", "actor-scaled")


def read_il2():
    r = particleao.vtkParticlePDBReader()
    r.SetFileName(os.path.join(DATA, "il2.pdb"))
    r.Update()
    return r.GetOutput()


def read_adk():
    r = particleao.vtkParticlePQRReader()  # the file's own radii
    r.SetFileName(os.path.join(DATA, "adk_open.pqr"))
    r.Update()
    return r.GetOutput()


def read_drum():
    r = particleao.vtkParticleLAMMPSDumpReader()  # a granular pour: the last frame is full
    r.SetFileName(os.path.join(DATA, "drum.lammpstrj"))
    r.UpdateInformation()
    steps = r.GetOutputInformation(0).Get(vtk.vtkStreamingDemandDrivenPipeline.TIME_STEPS())
    r.UpdateTimeStep(steps[-1])
    return r.GetOutput()


# Data set -> (reader, two AO radii in the data's units: a few particle radii, and more).
DATASETS = {"il2": (read_il2, (4.0, 10.0)), "adk": (read_adk, (4.0, 10.0)),
            "drum": (read_drum, (None, None))}


def random_rotation(rng):
    """A uniformly random rotation matrix (from a unit quaternion)."""
    q = rng.normal(size=4)
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def views():
    """(name, parallel, camera rotation or None for VTK's default, actor settings or None)."""
    out = [("default", False, None, None)]
    rng = np.random.default_rng(2026)
    for i in range(11):
        out.append((f"random{i}", i % 2 == 1, random_rotation(rng), None))
    out.append(("actor-rotated", False, random_rotation(rng),
                dict(orientation=(30, -50, 70), position=(5, -3, 2), scale=1.0)))
    out.append(("actor-scaled", True, random_rotation(rng),
                dict(orientation=(-20, 10, 120), position=(0, 0, 0), scale=1.5)))
    return out


class Scene(AOWindow):
    """One window of SIZE with a vtkParticleAOMapper in AO-only mode."""

    def __init__(self, poly, radius):
        super().__init__(poly, SIZE)
        self.poly = poly
        self.mapper.SetAORadius(radius)

    def set_view(self, parallel, rotation, actor):
        a = self.actor
        a.SetOrientation(*(actor["orientation"] if actor else (0, 0, 0)))
        a.SetPosition(*(actor["position"] if actor else (0, 0, 0)))
        a.SetScale(actor["scale"] if actor else 1.0)
        cam = vtk.vtkCamera()  # a fresh camera: VTK's default view, then turned
        self.renderer.SetActiveCamera(cam)
        cam.SetParallelProjection(parallel)
        if rotation is not None:
            cam.SetFocalPoint(0, 0, 0)
            cam.SetPosition(*rotation[:, 2])  # looks along -(third column)
            cam.SetViewUp(*rotation[:, 1])  # any roll
        self.renderer.ResetCamera()
        self.renderer.ResetCameraClippingRange()

    def render(self, mode):
        m = self.mapper
        getattr(m, "SetAOModeTo" + mode)()
        m.SetTotalRays(RAYS)
        m.SetRaysPerFrame(RAYS_PER_FRAME)
        self.window.Render()
        while mode == "RayCast" and not m.IsConverged():
            self.window.Render()
        return ao_image(m)

    def world_spheres(self):
        """The spheres as the actor places them, (N, 4): centres through its matrix, radii times
        its (uniform) scale; and that scale."""
        centres = vtk_to_numpy(self.poly.GetPoints().GetData()).astype(np.float64)
        radii = vtk_to_numpy(self.poly.GetPointData().GetArray("radius")).astype(np.float64)
        m = np.array([[self.actor.GetMatrix().GetElement(r, c) for c in range(4)] for r in range(4)])
        world = centres @ m[:3, :3].T + m[:3, 3]
        scale = abs(np.linalg.det(m[:3, :3])) ** (1.0 / 3.0)
        return np.column_stack([world, radii * scale]), scale


def compare(A, ref):
    both = np.isfinite(A) & np.isfinite(ref)
    covered = np.isfinite(A) | np.isfinite(ref)
    d = A[both] - ref[both]
    return dict(pixels=int(both.sum()), cover=1.0 - both.sum() / max(1, covered.sum()),
                rmse=float(np.sqrt(np.mean(d * d))), mean=float(np.mean(d)),
                max=float(np.max(np.abs(d))))


def main():
    exe, name, which = sys.argv[1], sys.argv[2], int(sys.argv[3])
    table = sys.argv[sys.argv.index("--table") + 1] if "--table" in sys.argv else None
    settings = [sys.argv[i + 1] for i, a in enumerate(sys.argv) if a == "--set"]
    ray_views = () if "--cone-only" in sys.argv else RAY_VIEWS
    reader, radii = DATASETS[name]
    poly = reader()
    r = vtk_to_numpy(poly.GetPointData().GetArray("radius"))
    if radii[which] is None:  # granular: in particle radii
        radii = (2.5 * float(np.mean(r)), 6.0 * float(np.mean(r)))
    R = radii[which]
    print(f"{name}: {poly.GetNumberOfPoints()} particles, radius {r.min():.3g}..{r.max():.3g}, "
          f"AO radius {R:.3g}, {SIZE[0]}x{SIZE[1]}")
    scene = Scene(poly, R)
    for setting in settings:
        key, value = setting.split("=")
        getattr(scene.mapper, "Set" + key)(float(value) if "." in value else int(value))
        print(f"mapper: Set{key}({value})")
    failures = []
    rows = []
    summary = []  # ConeTraced (RMSE, mean error, largest error) per view
    header = ("| data | R | view | projection | pixels | cover diff | reference mean A | "
              "RayCast RMSE | RayCast mean err | ConeTraced RMSE | ConeTraced mean err | "
              "ConeTraced max err |")
    print(header)
    for view, parallel, rotation, actor in views():
        scene.set_view(parallel, rotation, actor)
        ray = scene.render("RayCast") if view in ray_views else None
        cone = scene.render("ConeTraced")
        spheres, scale = scene.world_spheres()
        # AORadius is in the data's units: an actor's scale scales it with the particles.
        ref, _, _ = reference_image(exe, spheres, camera_of(scene.renderer.GetActiveCamera()),
                                    SIZE, R * scale, REFERENCE_RAYS_SQRT)
        ref = ref.astype(np.float64)
        cc = compare(cone, ref)
        summary.append((cc["rmse"], cc["mean"], cc["max"]))
        cr = compare(ray, ref) if ray is not None else None
        ray_cells = (f"{cr['rmse']:.4f} | {cr['mean']:+.4f}" if cr else "- | -")
        row = (f"| {name} | {R:.3g} | {view} | {'parallel' if parallel else 'perspective'} | "
               f"{cc['pixels']} | {cc['cover']:.4f} | {np.nanmean(ref):.4f} | {ray_cells} | "
               f"{cc['rmse']:.4f} | {cc['mean']:+.4f} | {cc['max']:.3f} |")
        print(row, flush=True)
        rows.append(row)
        checks = [(cc["pixels"] > 500, f"covers {cc['pixels']} pixels (> 500)"),
                  (cc["cover"] <= COVER, f"covered pixels differ by {cc['cover']:.4f} (<= {COVER})")]
        if cr:
            checks += [(cr["cover"] <= COVER, f"RayCast: covered pixels differ by {cr['cover']:.4f} (<= {COVER})"),
                       (cr["rmse"] <= RAY_RMSE, f"RayCast RMSE {cr['rmse']:.4f} (<= {RAY_RMSE})"),
                       (abs(cr["mean"]) <= RAY_MEAN, f"RayCast mean error {cr['mean']:+.4f} (<= {RAY_MEAN})")]
        rmse_bar, mean_bar, max_bar = CONE[(name, which)]
        for ok, what in checks + [
                         (cc["rmse"] <= rmse_bar, f"ConeTraced RMSE {cc['rmse']:.4f} (<= {rmse_bar})"),
                         (abs(cc["mean"]) <= mean_bar, f"ConeTraced mean error {cc['mean']:+.4f} (<= {mean_bar})"),
                         (cc["max"] <= max_bar, f"ConeTraced max error {cc['max']:.3f} (<= {max_bar})")]:
            if not ok:
                failures.append(f"{name} R={R:.3g} view {view}: {what}")
    print(f"ConeTraced over the {len(rows)} views: worst RMSE {max(r[0] for r in summary):.4f}, "
          f"mean error {np.mean([r[1] for r in summary]):+.4f} (worst view "
          f"{max((r[1] for r in summary), key=abs):+.4f}), largest error {max(r[2] for r in summary):.3f}")
    if scene.log["errors"] or scene.log["warnings"]:
        failures.append(f"mapper messages: {scene.log}")
    if table:
        with open(table, "a") as f:
            f.write("\n".join(rows) + "\n")
    return report(failures)


def report(failures):
    """Print the failures and their count; the exit status."""
    for f in failures:
        print("FAIL " + f)
    print(f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
