"""vtkParticleAOMapper's ConePyramid kinds against the independent Embree reference on scenes
that did not choose Automatic's rule (the accuracy suite's il2, adk and drum did): random
sequential addition (RSA) packings of disjoint spheres, mono- and polydisperse, and two molecules
(1tii.pdb, rho.pdb). For each scene: the union fraction Automatic measured and the kind it used,
then each kind's worst RMSE, mean error and largest error over the first 6 views of the accuracy
suite (TestAOAccuracy.py: VTK's default, turned perspective and parallel cameras), at R = 6 mean
radii for packings and 10 A for molecules.

    PYTHONPATH=build/lib/python3/dist-packages Utilities/with-xvfb.sh /usr/bin/python3 \\
        Testing/Benchmarks/BenchmarkConePyramid.py [scene ...] [--reference build/bin/ParticleAOReferenceAO]

Scenes: rsa-mono rsa-poly 1tii rho (default: all). Each scene runs in a process of its own (one
render window per process).
"""
import argparse
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(HERE, "..", "Python"))
sys.path.insert(0, os.path.join(HERE, "..", "Reference"))
SCENES = ("rsa-mono", "rsa-poly", "1tii", "rho")
KINDS = ("MeanDensity", "DirectionalOpacity")


def rsa(tries, box, rmin, rmax, seed):
    """Random sequential addition: spheres in a cube, each kept if it overlaps none before it."""
    rng = np.random.default_rng(seed)
    centres, radii = np.zeros((0, 3)), np.zeros(0)
    for _ in range(tries):
        p, r = rng.uniform(0, box, 3), rng.uniform(rmin, rmax)
        if not np.any(np.linalg.norm(centres - p, axis=1) < radii + r):
            centres, radii = np.vstack([centres, p]), np.append(radii, r)
    return centres - box / 2, radii


def scene(name):
    import particleao
    from particleao_testing import spheres
    if name.startswith("rsa"):
        centres, radii = rsa(6000, 20.0, *((1.0, 1.0) if name == "rsa-mono" else (0.5, 1.5)), seed=7)
        phi = float((4 / 3 * np.pi * radii ** 3).sum() / 20.0 ** 3)
        return spheres(centres, radii), 6.0 * float(radii.mean()), f"volume fraction {phi:.2f}"
    reader = particleao.vtkParticlePDBReader()
    reader.SetFileName(os.path.join(HERE, "..", "..", "Data", name + ".pdb"))
    reader.Update()
    return reader.GetOutput(), 10.0, "molecule"


def run_one(name, reference):
    import TestAOAccuracy as T
    from reference_ao import camera_of, reference_image
    poly, R, what = scene(name)
    view = T.Scene(poly, R)
    errors = {k: [] for k in range(len(KINDS))}
    used = union = None
    for _, parallel, rotation, actor in T.views()[:6]:
        view.set_view(parallel, rotation, actor)
        images = {}
        for kind in (0, 1, 2):
            view.mapper.SetConePyramid(kind)
            images[kind] = view.render("ConeTraced")
            if kind == 2:
                used, union = view.mapper.GetConePyramidUsed(), view.mapper.GetSceneUnionFraction()
        world, scale = view.world_spheres()
        ref = reference_image(reference, world, camera_of(view.renderer.GetActiveCamera()), T.SIZE,
                              R * scale, T.REFERENCE_RAYS_SQRT)[0].astype(np.float64)
        for kind in errors:
            c = T.compare(images[kind], ref)
            errors[kind].append((c["rmse"], c["mean"], c["max"]))
    for kind, rows in errors.items():
        a = np.asarray(rows)
        print(f"| {name} | {poly.GetNumberOfPoints()} ({what}) | {R:.3g} | {union:.3f} | "
              f"{KINDS[used]} | {KINDS[kind]} | {a[:, 0].max():.4f} | {a[:, 1].mean():+.4f} | "
              f"{a[:, 2].max():.3f} |", flush=True)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scenes", nargs="*", default=list(SCENES), help="of " + ", ".join(SCENES))
    p.add_argument("--reference", default=os.path.join(HERE, "..", "..", "build", "bin", "ParticleAOReferenceAO"))
    p.add_argument("--one", action="store_true", help=argparse.SUPPRESS)  # the child process
    args = p.parse_args()
    unknown = [s for s in args.scenes if s not in SCENES]
    if unknown:
        p.error(f"unknown scene {unknown[0]!r}: choose from {', '.join(SCENES)}")
    if args.one:
        run_one(args.scenes[0], args.reference)
        return
    print("| scene | spheres | R | union fraction | Automatic used | kind | worst RMSE | mean error | largest error |")
    print("|---|---:|---:|---:|---|---|---:|---:|---:|")
    for name in args.scenes:
        subprocess.run([sys.executable, os.path.abspath(__file__), name, "--one",
                        "--reference", args.reference], check=True)


if __name__ == "__main__":
    main()
