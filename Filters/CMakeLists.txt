# ParticleAO::Filters: the hash grid and the voxelizer. The readers are Filters/IO, the headless GL
# context and loader Filters/GL, the OpenVDB writer Filters/OpenVDB, the MPI classes
# Filters/Parallel (README.md, ARCHITECTURE).
set(classes
  vtkParticleHashGrid
  vtkParticleVoxelizer)

# Headers other modules include (installed, documented in each file): the particles of a point set
# (Filters/Parallel, the representation), the stage clock (Filters/Parallel) and the AO mapper's
# GPU scene (Rendering), the voxel grid and its pyramid (Filters/Parallel). C++ only: not wrapped.
set(headers
  ParticleAOParticles.h
  ParticleAOSceneGPU.h
  ParticleAOTimer.h
  ParticleAOVoxelGrid.h)

# Kernels and helpers behind the classes, in Private/ (on no other module's include path): plain
# C++ on plain arrays (STYLE.md: the algorithm is separate from the pipeline class). Files that
# include the glad loader never include VTK's GL.
set(private_sources
  Private/ParticleAOAutoChoice.cxx
  Private/ParticleAOGLUtilities.cxx
  Private/ParticleAOHashGridCPU.cxx
  Private/ParticleAOHashGridGPU.cxx
  Private/ParticleAOHashGridLayout.cxx
  Private/ParticleAOOctantVolume.cxx
  Private/ParticleAOParticles.cxx
  Private/ParticleAOPrefixSum.cxx
  Private/ParticleAOPyramid.cxx
  Private/ParticleAOPyramidDirectional.cxx
  Private/ParticleAORadiusSplit.cxx
  Private/ParticleAOSceneGPU.cxx
  Private/ParticleAOSoftwareGL.cxx
  Private/ParticleAOTimer.cxx
  Private/ParticleAOVoxelGrid.cxx
  Private/ParticleAOVoxelizeCPU.cxx
  Private/ParticleAOVoxelizeGPU.cxx)
# The octant volume's loops vectorize only without errno (sqrt) and FP traps (selects of
# divisions), which they do not use; no contraction keeps a voxel's bits the same in every lane.
if (CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(Private/ParticleAOOctantVolume.cxx PROPERTIES
    COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
endif ()
set(private_headers
  Private/ParticleAOAutoChoice.h
  Private/ParticleAOGLSLShim.h
  Private/ParticleAOGLUtilities.h
  Private/ParticleAOHashGridKernels.h
  Private/ParticleAOHashGridLayout.h
  Private/ParticleAOOctantVolume.h
  Private/ParticleAORadiusSplit.h
  Private/ParticleAOSoftwareGL.h
  Private/ParticleAOVoxelizerKernels.h)

set(shaders
  glsl/ParticleAOComputeVersion.glsl
  glsl/ParticleAOCoverage.glsl
  glsl/ParticleAOCoverageExact.glsl
  glsl/ParticleAOFixedPoint.glsl
  glsl/ParticleAOHashGridHash.glsl
  glsl/ParticleAOHashGridSort.glsl
  glsl/ParticleAOCommon.glsl
  glsl/ParticleAOPrefixSumAddOffsets.glsl
  glsl/ParticleAOPrefixSumBlocks.glsl
  glsl/ParticleAOPyramidDownsample.glsl
  glsl/ParticleAOPyramidDownsampleDirectional.glsl
  glsl/ParticleAOVoxelizeClamp.glsl
  glsl/ParticleAOVoxelizeGather.glsl
  glsl/ParticleAOVoxelizeScatter.glsl)
particleao_embed_shaders(shader_files ${shaders})

vtk_module_add_module(ParticleAO::Filters
  CLASSES ${classes}
  NOWRAP_HEADERS ${headers}
  SOURCES ${private_sources} ${shader_files}
  PRIVATE_HEADERS ${private_headers})
find_package(glm REQUIRED) # GLSL's types for the CPU side of the shared coverage formula
vtk_module_link(ParticleAO::Filters PRIVATE glm::glm)
# The GL loader's header (its functions are ParticleAO::FiltersGL's).
vtk_module_include(ParticleAO::Filters
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Private" "${CMAKE_CURRENT_BINARY_DIR}"
    "${PARTICLEAO_GLAD_INCLUDE_DIR}")
