# ParaView's "Particle AO" representation: vtkParticleAOMapper behind ParaView's render view
# (Plugin/ParticleAORepresentation.xml). Client-server wrapped by the plugin; not Python wrapped
# (`import particleao` must not need ParaView's RemotingViews).
vtk_module_add_module(ParticleAO::Representation
  CLASSES vtkParticleAORepresentation)
