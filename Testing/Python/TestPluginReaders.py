"""ParaView opens particle files by extension with ParticleAO's readers once the plugin is
loaded (File > Open, OpenDataFile), including LAMMPS dump time steps."""
import os
import sys

from paraview.simple import LoadPlugin, OpenDataFile

LoadPlugin(os.environ["PARTICLEAO_PLUGIN"], remote=False, ns=globals())
import particleao  # noqa: E402,F401

data = os.environ["PARTICLEAO_DATA"]
expected = {  # file: (proxy, points) -- counts of ATOM/HETATM records or the files' headers
    "il2.pdb": ("ParticlePDBReader", 2084),
    "adk_open.pqr": ("ParticlePQRReader", 3341),
    "data.powerlaw": ("ParticleLAMMPSDataReader", 10000),
    "drum.lammpstrj": ("ParticleLAMMPSDumpReader", 4000),
}
for name, (proxy, points) in expected.items():
    reader = OpenDataFile(os.path.join(data, name))
    assert reader is not None and reader.GetXMLName() == proxy, (name, reader and reader.GetXMLName())
    times = list(getattr(reader, "TimestepValues", []) or [])
    reader.UpdatePipeline(times[-1] if times else 0.0)
    got = reader.GetDataInformation().GetNumberOfPoints()
    print("%-15s -> %-26s %6d points, time steps %s" % (name, proxy, got, times))
    assert got == points, (name, got, points)
assert list(OpenDataFile(os.path.join(data, "drum.lammpstrj")).TimestepValues) == [0.0, 2500.0, 5000.0]
print("ok")
sys.exit(0)
