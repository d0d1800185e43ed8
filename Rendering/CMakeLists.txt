set(classes
  vtkParticleAOMapper)

# Private helpers, in Private/ (on no other module's include path): the cones of cone tracing, the
# estimate pass and its two estimators (one interface, ParticleAOEstimator.h: cone tracing, ray
# casting), the off-screen buffers, the surface cache, the additions to VTK's impostor draw. The
# GPU scene (hash grid, pyramid texture) is Filters' ParticleAOSceneGPU, run in the render
# window's context.
set(private_sources
  Private/ParticleAOConeSet.cxx
  Private/ParticleAOConeTracedEstimator.cxx
  Private/ParticleAOEstimatePass.cxx
  Private/ParticleAONearFieldCover.cxx
  Private/ParticleAOFrameBuffers.cxx
  Private/ParticleAOImpostors.cxx
  Private/ParticleAORayCastEstimator.cxx
  Private/ParticleAOSurfaceCache.cxx)
set(private_headers
  Private/ParticleAOConeSet.h
  Private/ParticleAOConeTracedEstimator.h
  Private/ParticleAOEstimatePass.h
  Private/ParticleAOEstimator.h
  Private/ParticleAONearFieldCover.h
  Private/ParticleAOFrameBuffers.h
  Private/ParticleAOImpostors.h
  Private/ParticleAORayCastEstimator.h
  Private/ParticleAOSurfaceCache.h
  Private/ParticleAOViewMatrix.h)

# Each named after the class that uses it (glsl/<Class><Stage>.glsl); embedded as the C string of
# that name.
set(shaders
  glsl/ParticleAOConeTracedEstimatorFS.glsl
  glsl/ParticleAOConeTracedEstimatorNearField.glsl
  glsl/ParticleAOEstimatePassCommon.glsl
  glsl/ParticleAOEstimatePassFS.glsl
  glsl/ParticleAOFrameBuffersCompositeFS.glsl
  glsl/ParticleAOImpostorsShadeDec.glsl
  glsl/ParticleAOImpostorsShadeImpl.glsl
  glsl/ParticleAORayCastEstimatorFS.glsl
  glsl/ParticleAOSceneGPUHashGrid.glsl
  glsl/ParticleAOSurfaceCacheMap.glsl)
particleao_embed_shaders(shader_files ${shaders})

vtk_module_add_module(ParticleAO::Rendering
  CLASSES ${classes}
  SOURCES ${private_sources} ${shader_files}
  PRIVATE_HEADERS ${private_headers})
vtk_module_include(ParticleAO::Rendering
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Private" "${CMAKE_CURRENT_BINARY_DIR}")
