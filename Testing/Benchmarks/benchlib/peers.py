"""The voxelizer's peers: vtkPointDensityFilter (in process) and OpenVDB (OpenVDBRasterize.cxx,
a program of the build tree, run once per timing)."""

import os
import re
import statistics
import subprocess
import time

import numpy as np

import vtk


def MakeDensityFilter(poly, image, radius):
    """vtkPointDensityFilter on the voxelizer's grid of sample points (its points = voxel centres):
    fixed radius, volume-normalized (centres within radius of a sample / the ball's volume)."""
    pd = vtk.vtkPointDensityFilter()
    pd.SetInputData(poly)
    pd.SetModelBounds(image.GetBounds())
    pd.SetSampleDimensions(image.GetDimensions())
    pd.SetDensityEstimateToFixedRadius()
    pd.SetRadius(radius)
    pd.SetDensityFormToVolumeNormalized()
    pd.ComputeGradientOff()
    return pd


def RunDensityFilter(pd):
    """One Update() from scratch: {'wall': ms}; the grid must be the one asked for."""
    pd.Modified()
    t = time.perf_counter()
    pd.Update()
    wall = (time.perf_counter() - t) * 1e3
    if list(pd.GetOutput().GetDimensions()) != list(pd.GetSampleDimensions()):
        raise RuntimeError("vtkPointDensityFilter made another grid")
    return dict(wall=wall)


def TimeDensityFilter(pd, runs):
    """(median ms, [ms]) of runs Update() calls after a warm-up."""
    RunDensityFilter(pd)
    times = [RunDensityFilter(pd)["wall"] for _ in range(runs)]
    return statistics.median(times), times


def WriteXYZR(path, xyz, radii):
    """The spheres as OpenVDBRasterize reads them: little-endian float32 x y z r records."""
    a = np.empty((len(xyz), 4), dtype="<f4")
    a[:, :3] = xyz
    a[:, 3] = radii
    a.tofile(path)


def _Field(line, name):
    return float(re.search(name + r" ([0-9.]+) ms", line).group(1))


class OpenVDB:
    """OpenVDBRasterize: exe = the given program, else build/bin/OpenVDBRasterize (built with
    `cmake --build BUILD --target OpenVDBRasterize` when missing). reason = why it cannot run
    (None when it can)."""

    def __init__(self, build, tmp, log, exe=None):
        self.exe = exe or os.path.join(build, "bin", "OpenVDBRasterize")
        self.tmp = tmp
        self.reason = None
        if exe is None and not os.path.exists(self.exe):
            log("building OpenVDBRasterize ...")
            r = subprocess.run(["cmake", "--build", build, "--target", "OpenVDBRasterize"],
                               capture_output=True, text=True)
            if r.returncode != 0 or not os.path.exists(self.exe):
                text = (r.stdout + r.stderr).strip()
                self.reason = ("OpenVDBRasterize could not be built (OpenVDB not found?): "
                               + (text.splitlines()[-1] if text else "no output"))
        elif not os.path.exists(self.exe):
            self.reason = "no OpenVDBRasterize at %s" % self.exe

    def _Run(self, path, h, origin, runs, extra=()):
        cmd = [self.exe, path, repr(h), repr(origin[0]), repr(origin[1]), repr(origin[2]), str(runs)]
        r = subprocess.run(cmd + list(extra), capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError("OpenVDBRasterize failed: %s" % (r.stdout + r.stderr))
        return [ln for ln in r.stdout.splitlines() if ln.startswith("run ")]

    def Time(self, xyz, radii, h, origin, runs):
        """Medians of runs in one process after an in-process warm-up (half band 3, fog):
        {total, sdf, points, fog: ms, active: voxels}; None where it cannot run."""
        if self.reason:
            return None
        path = os.path.join(self.tmp, "spheres.xyzr")
        WriteXYZR(path, xyz, radii)
        # The first of runs + 1 is a warm-up (first touch, TBB's threads).
        runsOut = self._Run(path, h, origin, runs + 1)[1:]
        med = {k: statistics.median(_Field(ln, k) for ln in runsOut)
               for k in ("total", "sdf", "points", "fog")}
        med["active"] = int(re.search(r"active voxels ([0-9]+)", runsOut[-1]).group(1))
        return med

    def Prepare(self, xyz, radii, name="spheres"):
        """Writes the spheres once for Dense(); returns the file."""
        path = os.path.join(self.tmp, name + ".xyzr")
        WriteXYZR(path, xyz, radii)
        return path

    def Dense(self, path, h, centre0, dims, mode="fog", halfband=1.0):
        """One process, two runs (the first a warm-up): (the second's total ms, its values on the
        voxelizer's grid, float32, x fastest). centre0 = the centre of voxel (0,0,0)."""
        out = os.path.join(self.tmp, "openvdb-%s.raw" % mode)
        last = self._Run(path, h, centre0, 2, [repr(halfband), out] + [str(d) for d in dims]
                         + [mode])[-1]
        if (" %s sum" % mode) not in last:  # a program older than MODE ignores it: fog for all
            raise RuntimeError("%s does not know MODE %s (older than OpenVDBRasterize.cxx? rebuild "
                               "it): %s" % (self.exe, mode, last))
        return _Field(last, "total"), np.fromfile(out, dtype="<f4")
