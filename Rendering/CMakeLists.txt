set(classes
  vtkParticleAOMapper)

vtk_module_add_module(ParticleAO::Rendering
  CLASSES ${classes})
