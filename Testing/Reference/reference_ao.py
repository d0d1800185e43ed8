"""Python wrapper of ParticleAOReferenceAO, the Embree ambient-occlusion reference.

reference_image(...) -> (A, t, ids), arrays of shape (H, W) in VTK's image order (row 0 is the
bottom row): A float32 (NaN where no sphere is hit), t float32 (distance of the first hit from
the ray origin, +inf where none), ids int32 (index of the hit sphere, -1 where none).
reference_points(...) -> A float32 of shape (N,) at given surface points and normals.
See ParticleAOReferenceAO.cxx for the definition of A and the camera conventions.
"""
import os
import subprocess
import tempfile

import numpy as np


def camera_of(vtk_camera):
    """The camera dict of reference_image() from a vtkCamera.

    Only the plain vtkCamera model is reproduced: a horizontal view angle, a window centre, an
    off-axis projection or a view shear raise ValueError.
    """
    c = vtk_camera
    if (c.GetUseHorizontalViewAngle() or tuple(c.GetWindowCenter()) != (0.0, 0.0)
            or c.GetUseOffAxisProjection() or tuple(c.GetViewShear()) != (0.0, 0.0, 1.0)):
        raise ValueError("camera_of: only a vertical view angle without window centre, "
                         "off-axis projection or shear is supported")
    return dict(eye=c.GetPosition(), focal=c.GetFocalPoint(), up=c.GetViewUp(),
                view_angle=c.GetViewAngle(), parallel=bool(c.GetParallelProjection()),
                parallel_scale=c.GetParallelScale())


def _write_float64(path, array, columns):
    array = np.ascontiguousarray(array, dtype="<f8")
    if array.ndim != 2 or array.shape[1] != columns:
        raise ValueError("expected an (N, %d) array, got shape %s" % (columns, array.shape))
    array.tofile(path)


def _run(exe, arguments):
    result = subprocess.run([exe] + [str(a) for a in arguments], capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError("%s failed (exit %d): %s" % (exe, result.returncode,
                                                       result.stderr.strip()))
    return result.stdout


def reference_image(exe, spheres, camera, size, radius, rays_sqrt):
    """Render spheres ((N, 4): x, y, z, radius) with the reference; size = (W, H)."""
    width, height = (int(v) for v in size)
    with tempfile.TemporaryDirectory() as tmp:
        spheres_path = os.path.join(tmp, "spheres.bin")
        out_path = os.path.join(tmp, "out.bin")
        _write_float64(spheres_path, spheres, 4)
        _run(exe, ["image", "--spheres", spheres_path, "--size", width, height,
                   "--eye", *map(repr, map(float, camera["eye"])),
                   "--focal", *map(repr, map(float, camera["focal"])),
                   "--up", *map(repr, map(float, camera["up"])),
                   "--view-angle", repr(float(camera["view_angle"])),
                   "--parallel", int(bool(camera["parallel"])),
                   "--parallel-scale", repr(float(camera["parallel_scale"])),
                   "--radius", repr(float(radius)), "--rays-sqrt", int(rays_sqrt),
                   "--out", out_path])
        data = np.fromfile(out_path, dtype=np.uint8)
    n = width * height
    if data.size != 12 * n:
        raise RuntimeError("unexpected output size %d for %d pixels" % (data.size, n))
    ao = data[:4 * n].view("<f4").reshape(height, width)
    t = data[4 * n:8 * n].view("<f4").reshape(height, width)
    ids = data[8 * n:].view("<i4").reshape(height, width)
    return ao, t, ids


def reference_points(exe, spheres, points, normals, radius, rays_sqrt):
    """A at points ((N, 3)) with outward normals ((N, 3), need not be unit) among spheres."""
    records = np.hstack([np.asarray(points, float).reshape(-1, 3),
                         np.asarray(normals, float).reshape(-1, 3)])
    with tempfile.TemporaryDirectory() as tmp:
        spheres_path = os.path.join(tmp, "spheres.bin")
        points_path = os.path.join(tmp, "points.bin")
        out_path = os.path.join(tmp, "out.bin")
        _write_float64(spheres_path, spheres, 4)
        _write_float64(points_path, records, 6)
        _run(exe, ["points", "--spheres", spheres_path, "--points", points_path,
                   "--radius", repr(float(radius)), "--rays-sqrt", int(rays_sqrt),
                   "--out", out_path])
        ao = np.fromfile(out_path, dtype="<f4")
    if ao.size != len(records):
        raise RuntimeError("unexpected output size %d for %d points" % (ao.size, len(records)))
    return ao
