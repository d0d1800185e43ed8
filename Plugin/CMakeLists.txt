# The ParaView plugin `ParticleAO`: the module libraries that Python uses too (no second copy),
# the "Particle AO" representation (Representation/, a module for the plugin only), plus the
# server-manager XML. Added by paraview_plugin_build() in the top-level CMakeLists.txt.
set(xml ParticleAO.xml ParticleAORepresentation.xml)
if (PARTICLEAO_HAVE_OPENVDB)
  list(APPEND xml ParticleAOWriters.xml)
endif ()
paraview_add_plugin(ParticleAO
  VERSION "${PROJECT_VERSION}"
  MODULES ${particleao_library_modules} ParticleAO::Representation
  SERVER_MANAGER_XML ${xml}
  XML_DOCUMENTATION OFF)
