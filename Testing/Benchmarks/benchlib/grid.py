"""The voxelizer's grid of DESIGN.md, computed in numpy for the benchmarks' predictions."""

import numpy as np


def GridOf(xyz, radii, res, bounds=None):
    """(origin, h, dims): bounds = the spheres' box (or the given bounds), h = longest edge / res."""
    if bounds is None:
        lo = (xyz - radii[:, None]).min(axis=0)
        hi = (xyz + radii[:, None]).max(axis=0)
    else:
        lo = np.array(bounds[0::2], dtype=float)
        hi = np.array(bounds[1::2], dtype=float)
    edges = hi - lo
    h = edges.max() / res
    dims = np.maximum(1, np.ceil(edges / h - 1e-9)).astype(int)
    return lo, h, dims


def BoxVoxels(xyz, radii, origin, h, dims):
    """Sum over particles of the voxels that the sphere's box touches (what Scatter visits)."""
    lo = np.clip(np.floor((xyz - radii[:, None] - origin) / h), 0, dims - 1)
    hi = np.clip(np.floor((xyz + radii[:, None] - origin) / h), 0, dims - 1)
    return float(np.prod(hi - lo + 1, axis=1).sum())
