"""vtkParticleAOMapper's sparse estimate (SparseEstimate, ConeTraced; ctest AO.sparse): one pixel
of each 2 x 2 block estimated, the others from the estimates on their own surface, the rest (where
none is) estimated from a packed list. At a size where spheres are many pixels wide and from turned
views (a turned camera with roll, a rotated and scaled actor, a parallel projection), against the
independent Embree reference and the same mapper estimating every pixel:
  - the sparse image's RMSE is within SPARSE_RMSE of every-pixel's, its mean A within SPARSE_MEAN;
  - on the pixels at a silhouette or where spheres meet (a depth step to a neighbour pixel), where
    the fill must not take A from another surface, its RMSE is within EDGE_RMSE of every-pixel's;
  - the pixels that estimate (their A is that of every-pixel's, bit for bit: the same code on the
    same surface point) are at least the sparse quarter and at most MOST_ESTIMATED of them, so
    that the fill does take A from its neighbours, and the list does estimate where it must.
Usage: TestAOSparse.py <reference executable>
"""
import sys

import numpy as np

from TestAOAccuracy import Scene, compare, random_rotation, read_il2, report
from particleao_testing import ao_image
from reference_ao import camera_of, reference_image  # on the path through TestAOAccuracy

SIZE = (320, 320)
# Measured: RMSE +0.0009 / +0.0017 over every pixel's, mean A -0.0021 / -0.0028, edges +0.0004 / +0.0007;
# without the check for another surface next to the pixel, edges +0.013 / +0.019 and RMSE +0.0045 / +0.010.
SPARSE_RMSE, SPARSE_MEAN, EDGE_RMSE, MOST_ESTIMATED = 0.004, 0.004, 0.005, 0.6
REFERENCE_RAYS_SQRT = 24
ZOOM = 2.5  # the protein's atoms 12-25 pixels in radius: most pixels take A from neighbours


def edges(ids):
    """Pixels with a neighbour (4-connected) that shows another sphere or the background."""
    out = np.zeros(ids.shape, bool)
    for axis in (0, 1):
        for shift in (1, -1):
            out |= np.roll(ids, shift, axis) != ids
    return out & (ids >= 0)


def main():
    exe = sys.argv[1]
    poly = read_il2()
    rng = np.random.default_rng(18)
    views = [("turned", False, random_rotation(rng), None),
             ("actor-rotated-scaled", True, random_rotation(rng),
              dict(orientation=(30, -50, 70), position=(5, -3, 2), scale=1.5))]
    failures = []
    for view, parallel, rotation, actor in views:
        scene = Scene(poly, 6.0)
        scene.window.SetSize(*SIZE)
        scene.set_view(parallel, rotation, actor)
        scene.renderer.GetActiveCamera().Zoom(ZOOM)
        scene.renderer.ResetCameraClippingRange()
        m = scene.mapper
        m.SetAOModeToConeTraced()
        images = {}
        for sparse in (True, False):
            m.SetSurfaceCacheResolution(0)  # the cache has its own test (AO.surface_cache)
            m.SetSparseEstimate(sparse)
            scene.window.Render()
            images[sparse] = ao_image(m)
        spheres, scale = scene.world_spheres()
        ref, _, ids = reference_image(exe, spheres, camera_of(scene.renderer.GetActiveCamera()),
                                        SIZE, 6.0 * scale, REFERENCE_RAYS_SQRT)
        ref = ref.astype(np.float64)
        sp, every = compare(images[True], ref), compare(images[False], ref)
        edge = edges(ids) & np.isfinite(images[True]) & np.isfinite(ref)
        e_sp = float(np.sqrt(np.mean((images[True][edge] - ref[edge]) ** 2)))
        e_every = float(np.sqrt(np.mean((images[False][edge] - ref[edge]) ** 2)))
        both = np.isfinite(images[True]) & np.isfinite(images[False])
        estimated = float(np.mean(images[True][both] == images[False][both]))
        print(f"{view}: sparse RMSE {sp['rmse']:.4f} mean {sp['mean']:+.4f}; every pixel RMSE "
              f"{every['rmse']:.4f} mean {every['mean']:+.4f}; edges ({int(edge.sum())} px) "
              f"{e_sp:.4f} vs {e_every:.4f}; estimated {estimated:.3f} of {int(both.sum())} px",
              flush=True)
        for ok, what in (
                (sp["rmse"] <= every["rmse"] + SPARSE_RMSE,
                 f"sparse RMSE {sp['rmse']:.4f} > every pixel's {every['rmse']:.4f} + {SPARSE_RMSE}"),
                (abs(sp["mean"] - every["mean"]) <= SPARSE_MEAN,
                 f"sparse mean error {sp['mean']:+.4f} vs every pixel's {every['mean']:+.4f}"),
                (e_sp <= e_every + EDGE_RMSE,
                 f"edge RMSE {e_sp:.4f} > every pixel's {e_every:.4f} + {EDGE_RMSE}"),
                (0.25 <= estimated <= MOST_ESTIMATED,
                 f"estimated fraction {estimated:.3f} not in [0.25, {MOST_ESTIMATED}]"),
                (edge.sum() > 1000, f"only {int(edge.sum())} edge pixels")):
            if not ok:
                failures.append(f"{view}: {what}")
        if scene.log["errors"] or scene.log["warnings"]:
            failures.append(f"mapper messages: {scene.log}")
    return report(failures)


if __name__ == "__main__":
    sys.exit(main())
