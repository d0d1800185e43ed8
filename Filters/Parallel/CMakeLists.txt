# The voxelizer (and the VDB writer) over MPI ranks. Only VTK's ParallelCore
# (vtkMultiProcessController): the same library runs serially (no controller, or one process)
# and under pvbatch/pvserver's MPI.
set(classes vtkPParticleVoxelizer)
if (PARTICLEAO_HAVE_OPENVDB)
  list(APPEND classes vtkPParticleVDBWriter)
endif ()
vtk_module_add_module(ParticleAO::FiltersParallel
  CLASSES ${classes}
  SOURCES ParticleAOParticleExchange.cxx
  HEADERS ParticleAOParticleExchange.h)
