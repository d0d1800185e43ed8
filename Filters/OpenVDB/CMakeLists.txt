# ParticleAO::FiltersOpenVDB: OpenVDB export, serial and over MPI ranks. Scanned only where
# OpenVDB is found (CONDITION in vtk.module; the top-level CMakeLists.txt looks for it).
# OpenVDB stays private to one source file: each file that includes it takes ~30 s to build.
set(classes
  vtkParticleVDBWriter
  vtkPParticleVDBWriter)
set(private_sources
  Private/ParticleAOVDBFile.cxx)
set(private_headers
  Private/ParticleAOVDBFile.h)

vtk_module_add_module(ParticleAO::FiltersOpenVDB
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
# Default visibility for this file: built with -fvisibility=hidden, code using OpenVDB 10.0.1
# segfaults in openvdb::initialize() (grid-type registration; also seen by OpenVDBRasterize).
set_source_files_properties(Private/ParticleAOVDBFile.cxx PROPERTIES
  COMPILE_OPTIONS "-fvisibility=default;-fno-visibility-inlines-hidden")
vtk_module_link(ParticleAO::FiltersOpenVDB PRIVATE OpenVDB::openvdb)
vtk_module_include(ParticleAO::FiltersOpenVDB PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Private")
