"""ParaView (pvbatch/pvpython) as a user walks it: load the ParticleAO plugin, open a real PDB
file, apply "Particle Voxelizer", check the density against the same filter run directly in VTK,
and save the pyramid with File > Save Data as .vdb (read back with pyopenvdb when available)."""
import os
import sys
import tempfile

from paraview import servermanager
from paraview.simple import (LoadPlugin, OutputPort, PDBReader, SaveData, UpdatePipeline)

LoadPlugin(os.environ["PARTICLEAO_PLUGIN"], remote=False, ns=globals())
import particleao  # noqa: E402  before the first GetClientSideObject()
import vtk  # noqa: E402
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402

path = os.path.join(os.environ["PARTICLEAO_DATA"], "il2.pdb")
reader = PDBReader(FileName=path)
vox = ParticleVoxelizer(Input=reader)  # noqa: F821 (defined by LoadPlugin)
vox.Resolution = 32
vox.Method = "Gather"
vox.RadiusArray = ["POINTS", "radius"]
UpdatePipeline(proxy=vox)

density = servermanager.Fetch(vox)
got = vtk_to_numpy(density.GetPointData().GetArray("density"))
print("ParaView: dims", density.GetDimensions(), "method",
      density.GetFieldData().GetAbstractArray("method_used").GetValue(0))

# The same filter, directly in VTK.
direct_reader = vtk.vtkPDBReader()
direct_reader.SetFileName(path)
direct = particleao.vtkParticleVoxelizer()
direct.SetInputConnection(direct_reader.GetOutputPort())
direct.SetResolution(32)
direct.SetMethodToGather()
direct.Update()
want = vtk_to_numpy(direct.GetOutput().GetPointData().GetArray("density"))
assert density.GetDimensions() == direct.GetOutput().GetDimensions()
assert abs(got - want).max() <= 1e-6, abs(got - want).max()

if hasattr(particleao, "vtkParticleVDBWriter"):
    out = os.path.join(tempfile.mkdtemp(), "il2.vdb")
    SaveData(out, proxy=OutputPort(vox, 1))
    assert os.path.getsize(out) > 0
    try:
        import pyopenvdb
        grids = pyopenvdb.readAllGridMetadata(out)
        names = [g.name for g in grids]
        print("saved", out, os.path.getsize(out), "bytes, grids", names)
        assert names[0] == "density" and len(names) == 6, names  # 32^3 .. 1^3
    except ImportError:
        print("saved", out, "(pyopenvdb not importable here: not read back)")
else:
    print("this build has no OpenVDB: .vdb not saved")
print("ok")
sys.exit(0)
