set(classes
  vtkParticleGLContext
  vtkParticleHashGrid)

# Kernels and helpers behind the classes: plain C++ on plain arrays (STYLE.md: the algorithm is
# separate from the pipeline class). Files that include the glad loader never include VTK's GL.
set(private_sources
  ParticleAOGLUtilities.cxx
  ParticleAOHashGridCPU.cxx
  ParticleAOHashGridGPU.cxx
  ParticleAOHashGridLayout.cxx
  ParticleAOHeadlessGL.cxx
  ParticleAOParticles.cxx
  ParticleAOPrefixSum.cxx
  ParticleAOTimer.cxx)
set(private_headers
  ParticleAOGLUtilities.h
  ParticleAOHashGridKernels.h
  ParticleAOHashGridLayout.h
  ParticleAOHeadlessGL.h
  ParticleAOParticles.h
  ParticleAOTimer.h)

set(shaders
  glsl/HashGridHash.glsl
  glsl/HashGridSort.glsl
  glsl/ParticleAOCommon.glsl
  glsl/PrefixSumAddOffsets.glsl
  glsl/PrefixSumBlocks.glsl)
particleao_embed_shaders(shader_files ${shaders})

vtk_module_add_module(ParticleAO::Filters
  CLASSES ${classes}
  SOURCES ${private_sources} ${shader_files} "${PARTICLEAO_GLAD_SOURCE}"
  PRIVATE_HEADERS ${private_headers})
# Kernel headers (private) are used by Rendering and the tests from the build tree.
vtk_module_include(ParticleAO::Filters
  INTERFACE "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
vtk_module_link(ParticleAO::Filters PRIVATE ${CMAKE_DL_LIBS})
vtk_module_include(ParticleAO::Filters
  PRIVATE "${CMAKE_CURRENT_BINARY_DIR}" "${PARTICLEAO_GLAD_INCLUDE_DIR}")
