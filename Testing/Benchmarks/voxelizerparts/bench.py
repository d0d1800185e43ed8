"""The state the parts of BenchmarkVoxelizer.py share: the GL context, the water scenes, the
predicted cost of a configuration (to skip what would take too long), the report, the density
comparisons made and the problems found, and the OpenVDB program."""

import sys
import tempfile
import time

import numpy as np

import particleao

from benchlib import scenes
from benchlib.peers import OpenVDB
from benchlib.report import Report
from benchlib.voxelizer import WarmUp


def Scene(kind, n, tiled, tiledR, density, rng):
    """(xyz, radii) of n particles of a scene kind: water (compact subset of the tiled box), sparse
    (the same, coordinates x2) or random (uniform at the water's density)."""
    if kind == "water":
        return scenes.SubsetCube(tiled, tiledR, n)
    if kind == "sparse":
        xyz, r = scenes.SubsetCube(tiled, tiledR, n)
        corner = xyz.min(axis=0)
        return corner + 2.0 * (xyz - corner), r
    if kind == "random":
        return scenes.RandomSpheres(n, density, rng)
    raise ValueError(kind)


class Bench(Report):
    def __init__(self, args):
        Report.__init__(self)
        self.args = args
        self.problems = []
        self.checks = 0  # density comparisons made
        self.context = particleao.vtkParticleGLContext.GetGlobal()
        if not self.context.Initialize():
            sys.exit("no headless GL 4.3 context: " + self.context.GetFailureReason())
        self.xyz0, self.box, self.tiled, self.tiledR = scenes.WaterScenes(args.gro)
        self.density = len(self.xyz0) / float(np.prod(self.box))
        self.rng = np.random.default_rng(args.seed)
        self.scenes = {}
        self.rates = {}  # (scene, method) -> seconds per box voxel of the latest measurement
        self.matrix = []  # the matrix's water rows, for the peers
        self.tmp = tempfile.mkdtemp(prefix="voxbench")
        self.openvdb = None

    def GetScene(self, kind, n):
        key = (kind, n)
        if key not in self.scenes:
            xyz, r = Scene(kind, n, self.tiled, self.tiledR, self.density, self.rng)
            self.scenes[key] = (xyz, r, scenes.MakePolyData(xyz, r))
        return self.scenes[key]

    def GetOpenVDB(self):
        if self.openvdb is None:
            self.openvdb = OpenVDB(self.args.build, self.tmp, self.Log)
        return self.openvdb

    def WarmUpShaders(self):
        """Compile every GL program once (first use in the context) on a small scene."""
        t = time.perf_counter()
        WarmUp(scenes.MakePolyData(*scenes.SubsetCube(self.tiled, self.tiledR, 2000)))
        self.Log("shader warm-up: %.1f s" % (time.perf_counter() - t))

    def Predict(self, kind, method, boxVoxels):
        """Predicted seconds of a run: box voxels x the latest rate of (scene, method), else the
        slowest rate of the method on another scene; None before any."""
        rate = self.rates.get((kind, method))
        if rate is None:
            others = [v for (k, m), v in self.rates.items() if m == method]
            rate = max(others) if others else None
        return None if rate is None else rate * boxVoxels

    def Record(self, kind, method, boxVoxels, seconds):
        # The latest rate (the nearest configuration): a slow outlier run early on (the machine is
        # shared) would otherwise rule out everything after it.
        self.rates[(kind, method)] = seconds / max(boxVoxels, 1.0)

    def Runs(self, predicted):
        """At least 5 timed runs where a run is predicted under 1 s."""
        return max(self.args.runs, 5) if predicted is not None and predicted < 1.0 else self.args.runs
