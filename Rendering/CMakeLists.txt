set(classes
  vtkParticleAOMapper)

# Private helpers: the cones of cone tracing, the estimate pass, the off-screen buffers. The GPU scene (hash grid,
# pyramid texture) is Filters' ParticleAOSceneGPU, run in the render window's context.
set(private_sources
  ParticleAOConeSet.cxx
  ParticleAOEstimatePass.cxx
  ParticleAOFrameBuffers.cxx)
set(private_headers
  ParticleAOConeSet.h
  ParticleAOEstimatePass.h
  ParticleAOFrameBuffers.h)

set(shaders
  glsl/AOCommon.glsl
  glsl/AOComposite.glsl
  glsl/AOConeTrace.glsl
  glsl/AOHashGrid.glsl
  glsl/AONearField.glsl
  glsl/AOPass.glsl
  glsl/AORayCast.glsl
  glsl/AOShadeDec.glsl
  glsl/AOShadeImpl.glsl)
particleao_embed_shaders(shader_files ${shaders})

vtk_module_add_module(ParticleAO::Rendering
  CLASSES ${classes}
  SOURCES ${private_sources} ${shader_files}
  PRIVATE_HEADERS ${private_headers})
vtk_module_include(ParticleAO::Rendering PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
