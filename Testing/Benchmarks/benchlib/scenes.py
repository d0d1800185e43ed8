"""Particle scenes for the benchmarks, read through the project's readers.

ReadParticles(path) returns (xyz, radii, box) as float64 arrays in the file's units (GRO: nm,
PDB/PQR/XYZ: Angstrom; radii from the reader's element table, ParticleAOElementRadii.h), box =
the field data "box" (3 values) or None. A .bz2 file (Data/bigbox.gro.bz2) is read from its
plain copy (files.PlainFile).
"""

import os

import numpy as np

import vtk
from vtkmodules.util import numpy_support

import particleao

from .files import DATA, DEFAULT_GRO, PlainFile  # noqa: F401  (DATA, DEFAULT_GRO: for the benchmarks)

READERS = {".gro": "vtkParticleGROReader", ".pdb": "vtkParticlePDBReader",
           ".pqr": "vtkParticlePQRReader", ".xyz": "vtkParticleXYZReader",
           ".cif": "vtkParticleMMCIFReader", ".pdbx": "vtkParticleMMCIFReader"}


def ReadPolyData(path):
    """The reader's vtkPolyData (first frame) for a file of a known extension."""
    plain = PlainFile(path)
    ext = os.path.splitext(plain)[1].lower()
    if ext not in READERS:
        raise ValueError("no particle reader for %s (known: %s)" % (path, ", ".join(sorted(READERS))))
    reader = getattr(particleao, READERS[ext])()
    reader.SetFileName(plain)
    reader.Update()
    out = reader.GetOutput()
    if out.GetNumberOfPoints() == 0:
        raise RuntimeError("%s: the reader gave no particles" % path)
    return out


def Arrays(poly):
    """(xyz, radii) float64 copies of a particle vtkPolyData with a "radius" point array."""
    xyz = numpy_support.vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64)
    radius = poly.GetPointData().GetArray("radius")
    if radius is None:
        raise ValueError("the particles have no 'radius' point array")
    return xyz, numpy_support.vtk_to_numpy(radius).astype(np.float64)


def ReadParticles(path):
    """(xyz, radii, box) of a particle file; box = its field data "box" (3 values) or None."""
    poly = ReadPolyData(path)
    xyz, radii = Arrays(poly)
    box = poly.GetFieldData().GetArray("box")
    box = None if box is None else numpy_support.vtk_to_numpy(box).astype(np.float64)[:3]
    return xyz, radii, box


def Tile(xyz, radii, box, reps=(2, 2, 2)):
    """Periodic images: tile by tile, each in the file's order."""
    parts, rparts = [], []
    for k in range(reps[2]):
        for j in range(reps[1]):
            for i in range(reps[0]):
                parts.append(xyz + box * np.array([i, j, k]))
                rparts.append(radii)
    return np.concatenate(parts), np.concatenate(rparts)


def SubsetCube(xyz, radii, n):
    """The n atoms nearest to the box's lower corner in the max-norm (a cube with the real
    density), kept in their original (tiled file) order."""
    if n >= len(xyz):
        return xyz, radii
    corner = xyz.min(axis=0)
    key = np.max(xyz - corner, axis=1)
    keep = np.sort(np.argpartition(key, n - 1)[:n])
    return xyz[keep], radii[keep]


def RandomSpheres(n, density, rng):
    """n uniform random centres in a cube at the given density, radii uniform in [0.1, 0.17]."""
    side = (n / density) ** (1.0 / 3.0)
    return rng.uniform(0.0, side, size=(n, 3)), rng.uniform(0.10, 0.17, size=n)


def WaterScenes(gro=DEFAULT_GRO):
    """The water box of the voxelizer and hash grid benchmarks: (xyz0, box, tiled, tiledR), tiled
    2x2x2 with its box vector."""
    xyz0, radii0, box = ReadParticles(gro)
    if box is None:
        raise ValueError("%s has no box: cannot tile it" % gro)
    tiled, tiledR = Tile(xyz0, radii0, box)
    return xyz0, box, tiled, tiledR


def MakePolyData(xyz, radii):
    """vtkPolyData (points only, float32 as VTK's default) with a float32 'radius' point array."""
    points = vtk.vtkPoints()
    points.SetData(numpy_support.numpy_to_vtk(np.ascontiguousarray(xyz, dtype=np.float32), deep=1))
    r = numpy_support.numpy_to_vtk(np.ascontiguousarray(radii, dtype=np.float32), deep=1)
    r.SetName("radius")
    poly = vtk.vtkPolyData()
    poly.SetPoints(points)
    poly.GetPointData().AddArray(r)
    return poly
