"""Memory limits are errors, not aborts (issue 16): a grid that cannot be allocated fails
Update() with a message naming the largest Resolution that fits, and the filter works again
after. Resolutions 4096 (275 GB of level 0 over a cube) and 100000 on the CPU backend (refused
before any allocation) and on the GPU backend (GL's buffer limit; 125-free: skipped with a note
where no GL 4.3 context exists). The suggested CPU resolution is checked against the memory the
system reports, and resolution 96 (a small grid) then runs."""
import re
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import particleao
from particleao_testing import check, observe, voxelizer, FAILURES


def particles():
    rng = np.random.default_rng(3)
    pts = vtk.vtkPoints()
    pts.SetDataTypeToDouble()
    for p in rng.uniform(0, 10, (200, 3)):
        pts.InsertNextPoint(*p)
    poly = vtk.vtkPolyData()
    poly.SetPoints(pts)
    return poly


def available_bytes():
    with open("/proc/meminfo") as f:
        for line in f:
            if line.startswith("MemAvailable:"):
                return float(line.split()[1]) * 1024
    return float("inf")


def main():
    poly = particles()
    for backend in ("CPU", "GPU"):
        vox = voxelizer(poly, Radius=0.5, Bounds=(0, 10, 0, 10, 0, 10), Backend=backend)
        log = observe(vox)
        if backend == "GPU" and particleao.vtkParticleGLContext.GetGlobal().GetMaxStorageBlockSize() <= 0:
            print("no GL 4.3 context: GPU backend not checked")
            continue
        for resolution in (4096, 100000):
            vox.SetResolution(resolution)
            log["errors"].clear()
            vox.Update()
            message = " ".join(log["errors"])
            print("%s resolution %d: %s" % (backend, resolution, message[:400]))
            fits = re.search(r"(?:largest Resolution that fits is|resolution of at most) (\d+)",
                             message)
            check(bool(log["errors"]) and fits is not None and int(fits.group(1)) < resolution,
                  "%s %d: an error naming a resolution that fits" % (backend, resolution))
            if backend == "CPU" and fits:
                k = int(fits.group(1))
                # density + levels + the output's copy: ~9.6 bytes per voxel (the filter's own
                # estimate); k fits in what the system reports, 1.3 k does not.
                check(k ** 3 * 9.6 <= available_bytes() * 1.05 and (1.3 * k) ** 3 * 9.6 > available_bytes() * 0.95,
                      "CPU %d: %d^3 is about the largest grid that fits" % (resolution, k))
        vox.SetResolution(96)
        log["errors"].clear()
        vox.Update()
        density = vox.GetOutput().GetPointData().GetArray("density")
        check(not log["errors"] and density is not None and density.GetNumberOfTuples() == 96 ** 3
              and float(vtk_to_numpy(density).sum()) > 0,
              "%s: resolution 96 works after the errors" % backend)
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
