"""ParaView loads the ParticleAO plugin (pvbatch and pvpython run this), and the same process
can use particleao's classes on data from a ParaView reader."""
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, PDBReader

plugin = os.environ["PARTICLEAO_PLUGIN"]
LoadPlugin(plugin, remote=False, ns=globals())

tracker = servermanager.vtkPVPluginTracker.GetInstance()
names = {tracker.GetPluginName(i): tracker.GetPluginLoaded(i)
         for i in range(tracker.GetNumberOfPlugins())}
assert names.get("ParticleAO"), "ParticleAO not loaded: %s" % names

import particleao  # noqa: E402  (after LoadPlugin: one copy of the libraries)

reader = PDBReader(FileName=os.path.join(os.environ["PARTICLEAO_DATA"], "il2.pdb"))
reader.UpdatePipeline()
atoms = servermanager.Fetch(reader)
grid = particleao.vtkParticleHashGrid()
grid.SetDataSet(atoms)
assert grid.Build()
assert grid.GetCellStarts().GetValue(grid.GetNumberOfCells()) == atoms.GetNumberOfPoints()
print("plugin", plugin, "loaded; grid of", atoms.GetNumberOfPoints(), "atoms on",
      grid.GetBackendUsed())
sys.exit(0)
