# The voxelizer over MPI ranks. Only VTK's ParallelCore (vtkMultiProcessController): the same
# library runs serially (no controller, or one process) and under pvbatch/pvserver's MPI.
vtk_module_add_module(ParticleAO::FiltersParallel
  CLASSES vtkPParticleVoxelizer
  SOURCES ParticleAOGatherPieces.cxx ParticleAOParticleExchange.cxx
  NOWRAP_HEADERS ParticleAOGatherPieces.h ParticleAOParticleExchange.h) # C++ only
