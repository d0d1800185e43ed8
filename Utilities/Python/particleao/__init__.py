"""ParticleAO: GPU voxelization of particle data and ambient occlusion for VTK and ParaView.

``import vtk, particleao`` gives ParticleAO's VTK classes, e.g.
``particleao.vtkParticleHashGrid`` and ``particleao.vtkParticleGLContext``. They share ParaView's
VTK (Debian's ``python3-paraview``), so they connect to any VTK pipeline in the same process.
"""
import importlib.util

from .particleaoFiltersGL import *  # noqa: F401,F403
from .particleaoFiltersIO import *  # noqa: F401,F403
from .particleaoFilters import *  # noqa: F401,F403
from .particleaoFiltersParallel import *  # noqa: F401,F403
from .particleaoRendering import *  # noqa: F401,F403
# The OpenVDB writers only where the build found OpenVDB (ParticleAO::FiltersOpenVDB).
if importlib.util.find_spec(".particleaoFiltersOpenVDB", __name__) is not None:
    from .particleaoFiltersOpenVDB import *  # noqa: F401,F403
from .trajectory import TrajectoryReader  # noqa: F401  (MDAnalysis: topology + trajectory files)
from .view import OffscreenView  # noqa: F401  (a mapper in an off-screen render window)

__version__ = "0.1.0"
