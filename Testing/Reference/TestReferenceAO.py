"""Tests of the AO reference (ParticleAOReferenceAO) on its own, against analytic results.

Usage: /usr/bin/python3 TestReferenceAO.py PATH/TO/ParticleAOReferenceAO
Every case prints its measured value, the expected value and the tolerance; the exit status is
non-zero when any case fails.

Analytic results used:
- A sphere of radius a whose centre is at distance h from p, at angle theta from the normal and
  entirely above p's horizon (theta + asin(a/h) <= pi/2), is a cone of half-angle
  gamma = asin(a/h) about that direction; a cone above the horizon has the cosine-weighted
  fraction sin(gamma)^2 cos(theta), so A = 1 - (a/h)^2 cos(theta).
- With an AO radius h - a < R < sqrt(h^2 - a^2), only directions whose first hit on the sphere
  is within R occlude: a cone with cos(gamma_R) = (R^2 + h^2 - a^2) / (2 R h), so
  A = 1 - sin(gamma_R)^2 cos(theta); with R < h - a, A = 1.
- A sphere resting on a plane touches the horizon of every plane point: the first formula with
  h and theta from the geometry (for the plane, cos(theta) = a/h: A = 1 - (a/h)^3).
"""
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from reference_ao import reference_image, reference_points  # noqa: E402

EXE = sys.argv[1]
FAILED = []


def check(name, measured, expected, tolerance):
    ok = abs(measured - expected) <= tolerance
    print("%s %-58s measured %.7g expected %.7g tolerance %.3g"
          % ("PASS" if ok else "FAIL", name, measured, expected, tolerance))
    if not ok:
        FAILED.append(name)


def check_true(name, condition, detail):
    print("%s %-58s %s" % ("PASS" if condition else "FAIL", name, detail))
    if not condition:
        FAILED.append(name)


def random_rotation(rng):
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q *= np.sign(np.diag(r))
    return q if np.linalg.det(q) > 0 else -q


def unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def sphere_at(rng, a, h, theta):
    """Point p, normal n and a sphere (a at distance h, angle theta from n), randomly oriented."""
    rotation = random_rotation(rng)
    p = rng.uniform(-3, 3, 3)
    n = rotation @ [0.0, 0.0, 1.0]
    phi = rng.uniform(0, 2 * math.pi)
    axis = rotation @ [math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi),
                       math.cos(theta)]
    return p, n, np.array([[*(p + h * axis), a]])


COPIES = 16  # independent estimates (one seed per point index) averaged in each case
K = 64       # 4096 rays per estimate: one estimate's standard deviation is ~1e-3


def mean_ao(spheres, p, n, radius, k=K):
    ao = reference_points(EXE, spheres, np.tile(p, (COPIES, 1)), np.tile(n, (COPIES, 1)),
                          radius, k)
    return float(ao.mean()), ao


def test_no_occluder(rng):
    lone = np.array([[0.3, -0.2, 0.5, 0.8]])
    n = unit(rng.normal(size=(8, 3)))
    ao = reference_points(EXE, lone, lone[0, :3] + 0.8 * n, n, 100.0, 32)
    check("no occluder: on a lone sphere (min of 8 points)", ao.min(), 1.0, 0.0)
    below = np.array([[0.5, 0.0, -2.0, 1.0]])
    ao = reference_points(EXE, below, [[0, 0, 0]], [[0, 0, 1]], 100.0, 32)
    check("no occluder: sphere below the horizon", ao[0], 1.0, 0.0)
    big = np.array([[0.0, 0.0, -1e4, 1e4]])
    n = unit(np.column_stack([rng.uniform(-0.3, 0.3, (8, 2)), np.ones(8)]))
    ao = reference_points(EXE, big, big[0, :3] + 1e4 * n, n, math.inf, 32)
    check("no occluder: on a sphere of radius 1e4 (min of 8)", ao.min(), 1.0, 0.0)


def test_form_factor(rng):
    for a, h, theta_deg in [(0.45, 2.0, 0.0), (1.0, 3.0, 30.0), (0.3, 1.0, 45.0),
                            (1.0, 1.5, 20.0), (0.2, 2.0, 80.0)]:
        theta = math.radians(theta_deg)
        assert theta + math.asin(a / h) < math.pi / 2
        p, n, sphere = sphere_at(rng, a, h, theta)
        measured, ao = mean_ao(sphere, p, n, 1e3)
        expected = 1 - (a / h) ** 2 * math.cos(theta)
        check("form factor a=%g h=%g theta=%g (mean of %d)" % (a, h, theta_deg, COPIES),
              measured, expected, 2e-3)
        check("form factor a=%g h=%g theta=%g (worst single)" % (a, h, theta_deg),
              ao[np.argmax(abs(ao - expected))], expected, 6e-3)


def test_radius_cut(rng):
    a, h, theta = 0.5, 2.0, math.radians(25.0)
    p, n, sphere = sphere_at(rng, a, h, theta)
    ao = reference_points(EXE, sphere, [p], [n], 0.99 * (h - a), K)
    check("AO radius cut: R = 0.99 (h - a)", ao[0], 1.0, 0.0)
    for fraction in (0.3, 0.7):
        radius = (h - a) + fraction * (math.sqrt(h * h - a * a) - (h - a))
        cos_gamma = (radius ** 2 + h * h - a * a) / (2 * radius * h)
        expected = 1 - (1 - cos_gamma ** 2) * math.cos(theta)
        measured, _ = mean_ao(sphere, p, n, radius)
        check("AO radius cut: R = %.4f between h-a and sqrt(h^2-a^2)" % radius,
              measured, expected, 2e-3)


def test_sphere_on_plane(rng):
    big_radius, a = 1e4, 1.0
    spheres = np.array([[0.0, 0.0, -big_radius, big_radius], [0.0, 0.0, a, a]])
    for d in (0.25, 0.5, 1.0, 2.0, 4.0):
        phi = rng.uniform(0, 2 * math.pi, COPIES)
        n = unit(np.column_stack([d * np.cos(phi), d * np.sin(phi),
                                  np.full(COPIES, big_radius)]))
        p = spheres[0, :3] + big_radius * n
        ao = reference_points(EXE, spheres, p, n, 1e3, K)
        v = spheres[1, :3] - p
        h = np.linalg.norm(v, axis=1)
        expected = 1 - (a / h) ** 2 * np.sum(n * v, axis=1) / h
        check("sphere on a plane (radius 1e4): d=%g (mean of %d)" % (d, COPIES),
              ao.mean(), expected.mean(), 2e-3)
        check("  plane approximation 1 - (a/h)^3, d=%g" % d, expected.mean(),
              1 - (a / math.hypot(a, d)) ** 3, 2e-4)


def icosphere(subdivisions):
    t = (1 + math.sqrt(5)) / 2
    vertices = [unit(v) for v in [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t),
                                  (0, 1, t), (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1),
                                  (-t, 0, -1), (-t, 0, 1)]]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(subdivisions):
        midpoints = {}

        def midpoint(i, j):
            key = (min(i, j), max(i, j))
            if key not in midpoints:
                midpoints[key] = len(vertices)
                vertices.append(unit(vertices[i] + vertices[j]))
            return midpoints[key]

        refined = []
        for i, j, k in faces:
            ij, jk, ki = midpoint(i, j), midpoint(j, k), midpoint(k, i)
            refined += [(i, ij, ki), (j, jk, ij), (k, ki, jk), (ij, jk, ki)]
        faces = refined
    return np.array(vertices), np.array(faces)


def test_closed_shell(rng):
    shell_radius = 5.0
    vertices, faces = icosphere(3)
    edges = vertices[faces] - vertices[np.roll(faces, 1, axis=1)]
    longest = shell_radius * np.linalg.norm(edges, axis=2).max()
    # Every point of a triangle is within longest/sqrt(3) of one of its corners.
    spheres = np.column_stack([shell_radius * vertices, np.full(len(vertices), 0.75 * longest)])
    points = np.vstack([[0, 0, 0], rng.uniform(-2, 2, (7, 3))])
    normals = rng.normal(size=(8, 3))
    ao = reference_points(EXE, spheres, points, normals, 1e3, 32)
    check("closed shell (%d spheres): max A of 8 points" % len(spheres), ao.max(), 0.0, 0.0)
    ao = reference_points(EXE, spheres, [[0, 0, 0]], [[0, 0, 1]], 0.5 * shell_radius, 32)
    check("closed shell, R inside the shell: A at the centre", ao[0], 1.0, 0.0)


def test_image_parallel():
    width, height, scale = 301, 201, 1.5
    spheres = np.array([[0.0, 0.0, 0.0, 1.0], [1.6, 0.7, -1.0, 0.3]])
    camera = dict(eye=(0, 0, 10), focal=(0, 0, 0), up=(0, 1, 0), view_angle=30,
                  parallel=True, parallel_scale=scale)
    ao, t, ids = reference_image(EXE, spheres, camera, (width, height), 0.01, 4)
    pixel = 2 * scale / height
    check("image parallel: pixels covering sphere 0",
          np.count_nonzero(ids == 0), math.pi / pixel ** 2, 0.01 * math.pi / pixel ** 2)
    check("image parallel: t at the centre pixel = eye distance - r",
          t[height // 2, width // 2], 9.0, 1e-5)
    x = ((np.arange(width) + 0.5) / width * 2 - 1) * scale * width / height
    y = ((np.arange(height) + 0.5) / height * 2 - 1) * scale
    rho2 = x[None, :] ** 2 + y[:, None] ** 2
    inner = (ids == 0) & (rho2 < 0.999)
    check("image parallel: max |t - (10 - sqrt(1 - x^2 - y^2))|",
          np.abs(t[inner] - (10 - np.sqrt(1 - rho2[inner]))).max(), 0.0, 1e-5)
    # Looking down -z with up +y: right is +x, and row 0 is the bottom (y < 0).
    # Pixel centres on a silhouette (to 1e-6, e.g. x^2 + y^2 = 1 exactly) are left out.
    expected_ids = np.full((height, width), -1)
    silhouette = np.zeros((height, width), bool)
    for k in (1, 0):  # sphere 0 is nearer to the eye
        cx, cy, _, r = spheres[k]
        rho2 = (x[None, :] - cx) ** 2 + (y[:, None] - cy) ** 2
        expected_ids[rho2 < r * r] = k
        silhouette |= abs(rho2 - r * r) < 1e-6
    check("image parallel: pixels whose sphere differs from the discs (%d on a silhouette)"
          % np.count_nonzero(silhouette),
          np.count_nonzero((ids != expected_ids) & ~silhouette), 0, 0)
    empty = ids < 0
    check_true("image parallel: NaN / inf / -1 exactly where nothing is hit",
               np.array_equal(np.isnan(ao), empty) and np.array_equal(np.isinf(t), empty),
               "%d empty pixels" % np.count_nonzero(empty))
    check("image parallel: A of a lone sphere (min over sphere 0)", ao[ids == 0].min(), 1.0, 0.0)


def vtk_camera(camera, width, height):
    """A vtkCamera on a renderer of a width x height off-screen window (never rendered)."""
    import vtk
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(True)
    window.SetSize(width, height)
    renderer = vtk.vtkRenderer()
    window.AddRenderer(renderer)
    c = renderer.GetActiveCamera()
    c.SetPosition(camera["eye"])
    c.SetFocalPoint(camera["focal"])
    c.SetViewUp(camera["up"])
    c.SetViewAngle(camera["view_angle"])
    c.SetParallelProjection(camera["parallel"])
    c.SetParallelScale(camera["parallel_scale"])
    c.SetClippingRange(1.0, 40.0)
    return window, renderer


def first_hits(origins, directions, spheres):
    """Nearest t > 0 and sphere index along rays (unit directions); inf / -1 where none."""
    to_centre = spheres[None, :, :3] - origins[:, None, :]
    along = np.einsum("pkc,pc->pk", to_centre, directions)
    perp2 = np.einsum("pkc,pkc->pk", to_centre, to_centre) - along ** 2
    half = np.sqrt(np.maximum(spheres[None, :, 3] ** 2 - perp2, 0))
    t = np.where(perp2 <= spheres[None, :, 3] ** 2, along - half, np.inf)
    t = np.where(t > 0, t, np.inf)
    ids = np.argmin(t, axis=1)
    best = t[np.arange(len(t)), ids]
    return best, np.where(np.isfinite(best), ids, -1)


def vtk_rays(renderer, camera, display_x, display_y):
    """VTK's rays through display points: origins (on the eye plane for parallel) and unit
    directions, from the inverse of the camera's composite projection matrix."""
    width, height = renderer.GetSize()
    c = renderer.GetActiveCamera()
    m = np.array([[c.GetCompositeProjectionTransformMatrix(width / height, -1, 1).GetElement(r, k)
                   for k in range(4)] for r in range(4)])
    inverse = np.linalg.inv(m)
    ndc = np.column_stack([display_x / width * 2 - 1, display_y / height * 2 - 1])

    def unproject(z):
        h = np.column_stack([ndc, np.full(len(ndc), z), np.ones(len(ndc))]) @ inverse.T
        return h[:, :3] / h[:, 3:]

    near, far = unproject(-1.0), unproject(1.0)
    directions = unit(far - near)
    eye = np.asarray(camera["eye"], float)
    if camera["parallel"]:
        origins = near - np.sum((near - eye) * directions, axis=1, keepdims=True) * directions
    else:
        origins = np.tile(eye, (len(ndc), 1))
    return origins, directions


def test_image_against_vtk(rng):
    width, height = 160, 120
    spheres = np.column_stack([rng.uniform(-2, 2, (12, 3)), rng.uniform(0.4, 1.2, 12)])
    for parallel in (False, True):
        camera = dict(eye=(7.0, -4.0, 9.0), focal=(0.5, 0.2, -0.3), up=(0.3, 1.0, 0.2),
                      view_angle=35.0, parallel=parallel, parallel_scale=3.5)
        label = "parallel" if parallel else "perspective"
        window, renderer = vtk_camera(camera, width, height)
        _, t, ids = reference_image(EXE, spheres, camera, (width, height), 0.01, 1)
        jj, ii = np.mgrid[0:height, 0:width]
        cx, cy = ii.ravel() + 0.5, jj.ravel() + 0.5
        origins, directions = vtk_rays(renderer, camera, cx, cy)
        t_vtk, ids_vtk = first_hits(origins, directions, spheres)
        check("VTK %s: pixels whose first sphere differs" % label,
              np.count_nonzero(ids_vtk != ids.ravel()), 0, 2)

        # Pixels where t changes quickly across the image: there a ray displaced by e pixels
        # changes t by |grad t| e; the error in pixels is |t - t_vtk| / |grad t|.
        def t_at(dx, dy):
            o, d = vtk_rays(renderer, camera, cx + dx, cy + dy)
            return first_hits(o, d, spheres)

        (tx0, ix0), (tx1, ix1) = t_at(-0.5, 0), t_at(0.5, 0)
        (ty0, iy0), (ty1, iy1) = t_at(0, -0.5), t_at(0, 0.5)
        with np.errstate(invalid="ignore"):  # inf - inf off the spheres
            gradient = np.hypot(tx1 - tx0, ty1 - ty0)
        same = (ids_vtk >= 0) & (ids_vtk == ix0) & (ids_vtk == ix1) & (ids_vtk == iy0) & \
            (ids_vtk == iy1) & (ids_vtk == ids.ravel())
        steep = same & (gradient > 1e-3 * t_vtk)
        error = np.abs(t.ravel()[steep] - t_vtk[steep]) / gradient[steep]
        check("VTK %s: worst t error in pixels (%d pixels)" % (label, np.count_nonzero(steep)),
              error.max(), 0.0, 1e-3)

        # The rays above are VTK's: vtkRenderer.WorldToDisplay puts their hits at the centres.
        worst = 0.0
        for k in rng.choice(np.nonzero(steep)[0], 10, replace=False):
            renderer.SetWorldPoint(*(origins[k] + t_vtk[k] * directions[k]), 1.0)
            renderer.WorldToDisplay()
            x, y, _ = renderer.GetDisplayPoint()
            worst = max(worst, math.hypot(x - cx[k], y - cy[k]))
        check("VTK %s: WorldToDisplay of those hits - pixel centre" % label, worst, 0.0, 1e-3)
        del window


def test_view_up_roll():
    size = 101
    spheres = np.array([[0.0, 0.0, 0.0, 1.0], [1.2, 0.4, 0.3, 0.5], [-0.3, -1.1, 0.6, 0.4]])
    base = dict(eye=(0.5, 1.0, 9.0), focal=(0.0, 0.0, 0.0), up=(0.2, 1.0, 0.0),
                view_angle=25.0, parallel=False, parallel_scale=1.0)
    direction = unit(np.subtract(base["focal"], base["eye"]))
    right = unit(np.cross(direction, base["up"]))
    # Up rolled by +90 degrees about the view direction: the new up is the old left.
    rolled = dict(base, up=tuple(-right))
    _, t, ids = reference_image(EXE, spheres, base, (size, size), 0.01, 1)
    _, t_rolled, ids_rolled = reference_image(EXE, spheres, rolled, (size, size), 0.01, 1)
    # New image coordinates (x', y') = (y, -x): new[j', i'] = old[i', size - 1 - j'].
    jp, ip = np.mgrid[0:size, 0:size]
    expected_ids, expected_t = ids[ip, size - 1 - jp], t[ip, size - 1 - jp]
    check("view-up roll 90 deg: pixels whose sphere differs from the rotated image",
          np.count_nonzero(ids_rolled != expected_ids), 0, 2)
    both = (ids_rolled >= 0) & (ids_rolled == expected_ids)
    check("view-up roll 90 deg: max |t - rotated t|",
          np.abs(t_rolled[both] - expected_t[both]).max(), 0.0, 1e-4)
    check_true("view-up roll 90 deg: the scene is not symmetric under the rotation",
               np.count_nonzero(ids != ids_rolled) > 100,
               "%d pixels differ between the two images" % np.count_nonzero(ids != ids_rolled))


def test_image_sphere_on_plane():
    big_radius, a = 1e4, 1.0
    spheres = np.array([[0.0, 0.0, -big_radius, big_radius], [0.0, 0.0, a, a]])
    size, scale, k = 96, 4.0, 32
    camera = dict(eye=(0, 0, 50), focal=(0, 0, 0), up=(0, 1, 0), view_angle=30,
                  parallel=True, parallel_scale=scale)
    ao, t, ids = reference_image(EXE, spheres, camera, (size, size), 1e3, k)
    c = ((np.arange(size) + 0.5) / size * 2 - 1) * scale
    x, y = np.meshgrid(c, c)
    plane = ids == 0
    # The plane point under each pixel and its exact normal on the big sphere.
    z = -big_radius + np.sqrt(big_radius ** 2 - x ** 2 - y ** 2)
    p = np.stack([x, y, z], axis=-1)[plane]
    n = unit(p - spheres[0, :3])
    v = spheres[1, :3] - p
    h = np.linalg.norm(v, axis=1)
    expected = 1 - (a / h) ** 2 * np.sum(n * v, axis=1) / h
    check("image sphere on a plane: t of the plane pixels vs 50 - z",
          np.abs(t[plane] - (50 - z[plane])).max(), 0.0, 1e-4)
    error = ao[plane] - expected
    check("image sphere on a plane: mean A - analytic (%d pixels, K=%d)"
          % (np.count_nonzero(plane), k), error.mean(), 0.0, 5e-4)
    check("image sphere on a plane: worst |A - analytic|", np.abs(error).max(), 0.0, 2.5e-2)


def test_reproducible(rng):
    spheres = np.column_stack([rng.uniform(-2, 2, (40, 3)), rng.uniform(0.3, 0.9, 40)])
    camera = dict(eye=(3.0, 4.0, 8.0), focal=(0, 0, 0), up=(0, 1, 0), view_angle=30,
                  parallel=False, parallel_scale=1)
    first = reference_image(EXE, spheres, camera, (64, 48), 1.5, 8)
    second = reference_image(EXE, spheres, camera, (64, 48), 1.5, 8)
    same = all(a.tobytes() == b.tobytes() for a, b in zip(first, second))
    occluded = np.nanmin(first[0]) < 1
    check_true("reproducible: two image runs give identical bytes", same and occluded,
               "identical=%s, min A=%.3f" % (same, np.nanmin(first[0])))


def test_bad_input():
    with tempfile.TemporaryDirectory() as tmp:
        def path(name, values):
            f = os.path.join(tmp, name)
            np.asarray(values, "<f8").tofile(f)
            return f

        good = path("good.bin", [[0, 0, 0, 1]])
        points = path("points.bin", [[0, 0, 1, 0, 0, 1]])
        out = os.path.join(tmp, "out.bin")
        common = ["--rays-sqrt", "4", "--out", out]
        cases = {
            "wrong file size": ["points", "--spheres", path("odd.bin", [1, 2, 3]),
                                "--points", points, "--radius", "1"] + common,
            "empty file": ["points", "--spheres", path("empty.bin", []),
                           "--points", points, "--radius", "1"] + common,
            "negative radius": ["points", "--spheres", path("neg.bin", [[0, 0, 0, -1]]),
                                "--points", points, "--radius", "1"] + common,
            "R <= 0": ["points", "--spheres", good, "--points", points,
                       "--radius", "0"] + common,
            "zero normal": ["points", "--spheres", good, "--points",
                            path("zero.bin", [[0, 0, 1, 0, 0, 0]]), "--radius", "1"] + common,
            "missing file": ["points", "--spheres", os.path.join(tmp, "none.bin"),
                             "--points", points, "--radius", "1"] + common,
            "unknown mode": ["volume"],
            "missing option": ["image", "--spheres", good, "--size", "4", "4"] + common,
            "up parallel to the view": ["image", "--spheres", good, "--size", "4", "4",
                                        "--eye", "0", "0", "5", "--focal", "0", "0", "0",
                                        "--up", "0", "0", "1", "--view-angle", "30",
                                        "--parallel", "0", "--parallel-scale", "1",
                                        "--radius", "1"] + common,
        }
        for name, arguments in cases.items():
            result = subprocess.run([EXE] + arguments, capture_output=True, text=True)
            message = result.stderr.strip().splitlines()[0] if result.stderr else ""
            check_true("bad input exits 2: %s" % name, result.returncode == 2,
                       "exit %d: %s" % (result.returncode, message))


def main():
    rng = np.random.default_rng(20240607)
    test_no_occluder(rng)
    test_form_factor(rng)
    test_radius_cut(rng)
    test_sphere_on_plane(rng)
    test_closed_shell(rng)
    test_image_parallel()
    test_image_against_vtk(rng)
    test_view_up_roll()
    test_image_sphere_on_plane()
    test_reproducible(rng)
    test_bad_input()
    if FAILED:
        print("%d case(s) FAILED: %s" % (len(FAILED), ", ".join(FAILED)))
        return 1
    print("all cases passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
