"""ParticleAO: GPU voxelization of particle data and ambient occlusion for VTK and ParaView.

``import vtk, particleao`` gives ParticleAO's VTK classes, e.g.
``particleao.vtkParticleHashGrid`` and ``particleao.vtkParticleGLContext``. They share ParaView's
VTK (Debian's ``python3-paraview``), so they connect to any VTK pipeline in the same process.
"""
from .particleaoFilters import *  # noqa: F401,F403
from .particleaoFiltersParallel import *  # noqa: F401,F403
from .particleaoRendering import *  # noqa: F401,F403
from .trajectory import TrajectoryReader  # noqa: F401  (MDAnalysis: topology + trajectory files)

__version__ = "0.1.0"
