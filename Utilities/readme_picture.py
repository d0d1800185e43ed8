"""Makes the README's picture: Data/rho.pdb voxelized (Exact coverage), a slice of level 0 and
the column sums of three pyramid levels. Run: PYTHONPATH=build/lib/python3/dist-packages
/usr/bin/python3 Utilities/readme_picture.py Utilities/readme-density.png"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import vtk  # noqa: E402,F401
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402

import particleao  # noqa: E402

reader = particleao.vtkParticlePDBReader()
reader.SetFileName("Data/rho.pdb")
vox = particleao.vtkParticleVoxelizer()
vox.SetInputConnection(reader.GetOutputPort())
vox.SetResolution(128)
vox.SetMethodToScatterSorted()
vox.Update()
levels = vox.GetOutputDataObject(1)


def volume(level):
    image = levels.GetBlock(level)
    nx, ny, nz = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetArray("density")).reshape(nz, ny, nx)


d0 = volume(0)
fig, axes = plt.subplots(1, 4, figsize=(16, 4.4))
axes[0].imshow(d0[:, d0.shape[1] // 2, :], origin="lower", cmap="magma", vmin=0, vmax=1)
axes[0].set_title("level 0, slice y = middle: d(v)")
for ax, level in zip(axes[1:], (0, 2, 4)):
    d = volume(level)
    ax.imshow(d.mean(axis=1), origin="lower", cmap="viridis")
    ax.set_title("level %d (%dx%dx%d), mean along y" % ((level,) + d.shape[::-1]))
for ax in axes:
    ax.set_xlabel("x voxel")
    ax.set_ylabel("z voxel")
fd = vox.GetOutput().GetFieldData()
fig.suptitle("rho.pdb (51,983 atoms) voxelized by ParticleAO: exact sphere-voxel coverage, %s on %s, "
             "%.0f ms" % (fd.GetAbstractArray("method_used").GetValue(0),
                          fd.GetAbstractArray("backend_used").GetValue(0),
                          fd.GetArray("time_total_ms").GetValue(0)))
fig.tight_layout()
fig.savefig(sys.argv[1] if len(sys.argv) > 1 else "readme-density.png", dpi=80)
