"""vtkParticleHashGrid from Debian's /usr/bin/python3: GPU and CPU grids of a real protein agree,
and the arrays come back to numpy as a user would use them."""
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import particleao

data = os.environ.get("PARTICLEAO_DATA", "Data")
reader = vtk.vtkPDBReader()
reader.SetFileName(os.path.join(data, "1tii.pdb"))
reader.Update()
atoms = reader.GetOutput()
assert atoms.GetNumberOfPoints() > 1000, atoms.GetNumberOfPoints()

grids = {}
for backend in ("GPU", "CPU"):
    grid = particleao.vtkParticleHashGrid()
    grid.SetDataSet(atoms)
    grid.SetRadiusArrayName("radius")
    getattr(grid, "SetBackendTo" + backend)()
    assert grid.Build(), backend
    assert grid.GetBackendUsed() == backend
    starts = vtk_to_numpy(grid.GetCellStarts())
    ids = vtk_to_numpy(grid.GetSortedIds())
    grids[backend] = (starts, ids)
    dims = [0, 0, 0]
    grid.GetDimensions(dims)
    print(backend, "dims", dims, "cell size", grid.GetCellSize(), "build ms", grid.GetBuildTime())

(gs, gi), (cs, ci) = grids["GPU"], grids["CPU"]
assert np.array_equal(gs, cs), "cell starts differ"
assert gs[-1] == atoms.GetNumberOfPoints()
for c in range(len(gs) - 1):
    a, b = np.sort(gi[gs[c]:gs[c + 1]]), np.sort(ci[cs[c]:cs[c + 1]])
    assert np.array_equal(a, b), "cell %d differs" % c
# Ids are a permutation of the points.
assert np.array_equal(np.sort(gi), np.arange(atoms.GetNumberOfPoints()))
ctx = particleao.vtkParticleGLContext.GetGlobal()
print("context:", ctx.GetAPIName(), ctx.GetRendererString())
sys.exit(0)
