set(classes
  vtkParticleFileReader
  vtkParticleGLContext
  vtkParticleGROReader
  vtkParticleHashGrid
  vtkParticleLAMMPSDataReader
  vtkParticleLAMMPSDumpReader
  vtkParticleMMCIFReader
  vtkParticlePDBReader
  vtkParticlePQRReader
  vtkParticleVoxelizer
  vtkParticleXYZReader)

# Kernels and helpers behind the classes: plain C++ on plain arrays (STYLE.md: the algorithm is
# separate from the pipeline class). Files that include the glad loader never include VTK's GL.
set(private_sources
  ParticleAOElementRadii.cxx
  ParticleAOGLUtilities.cxx
  ParticleAOHashGridCPU.cxx
  ParticleAOHashGridGPU.cxx
  ParticleAOHashGridLayout.cxx
  ParticleAOHeadlessGL.cxx
  ParticleAOLineReader.cxx
  ParticleAOOctantVolume.cxx
  ParticleAOParticles.cxx
  ParticleAOPrefixSum.cxx
  ParticleAOPyramid.cxx
  ParticleAORadiusSplit.cxx
  ParticleAOSceneGPU.cxx
  ParticleAOTimer.cxx
  ParticleAOVoxelGrid.cxx
  ParticleAOVoxelizeCPU.cxx
  ParticleAOVoxelizeGPU.cxx)
set(private_headers
  ParticleAOElementRadii.h
  ParticleAOGLUtilities.h
  ParticleAOHashGridKernels.h
  ParticleAOHashGridLayout.h
  ParticleAOHeadlessGL.h
  ParticleAOLineReader.h
  ParticleAOOctantVolume.h
  ParticleAOParticles.h
  ParticleAOGLSLShim.h
  ParticleAORadiusSplit.h
  ParticleAOSceneGPU.h
  ParticleAOTimer.h
  ParticleAOVoxelizerKernels.h)

set(shaders
  glsl/ComputeVersion.glsl
  glsl/Coverage.glsl
  glsl/CoverageExact.glsl
  glsl/FixedPoint.glsl
  glsl/HashGridHash.glsl
  glsl/HashGridSort.glsl
  glsl/ParticleAOCommon.glsl
  glsl/PrefixSumAddOffsets.glsl
  glsl/PrefixSumBlocks.glsl
  glsl/PyramidDownsample.glsl
  glsl/VoxelizeClamp.glsl
  glsl/VoxelizeGather.glsl
  glsl/VoxelizeScatter.glsl)
particleao_embed_shaders(shader_files ${shaders})

# OpenVDB export (vtkParticleVDBWriter), only where OpenVDB is found; the module builds without
# it. OpenVDB stays private to one source file: each file that includes it takes ~30 s to build.
# Debian ships FindOpenVDB.cmake but no config file (libopenvdb-dev, libboost-iostreams-dev, libtbb-dev).
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(OpenVDB QUIET)
if (OpenVDB_FOUND AND TARGET OpenVDB::openvdb)
  message(STATUS "ParticleAO: OpenVDB ${OpenVDB_VERSION} found: building vtkParticleVDBWriter")
  list(APPEND classes vtkParticleVDBWriter)
  list(APPEND private_sources ParticleAOVDBFile.cxx)
  list(APPEND private_headers ParticleAOVDBFile.h)
  # Default visibility for this file: built with -fvisibility=hidden, code using OpenVDB 10.0.1
  # segfaults in openvdb::initialize() (grid-type registration; also seen by OpenVDBRasterize).
  set_source_files_properties(ParticleAOVDBFile.cxx PROPERTIES
    COMPILE_OPTIONS "-fvisibility=default;-fno-visibility-inlines-hidden")
  set(particleao_openvdb OpenVDB::openvdb)
  set(PARTICLEAO_HAVE_OPENVDB ON CACHE INTERNAL "vtkParticleVDBWriter is built")
else ()
  set(PARTICLEAO_HAVE_OPENVDB OFF CACHE INTERNAL "vtkParticleVDBWriter is built")
  message(STATUS "ParticleAO: OpenVDB not found: vtkParticleVDBWriter is not built")
  set(particleao_openvdb)
endif ()

# PDBx/mmCIF through gemmi (vtkParticleMMCIFReader): Debian's gemmi-dev is header-only; its CIF
# parser needs PEGTL's headers (tao-pegtl-dev, not a dependency of gemmi-dev) and zlib for .gz.
find_path(PARTICLEAO_GEMMI_INCLUDE_DIR gemmi/mmread.hpp)
find_path(PARTICLEAO_PEGTL_INCLUDE_DIR tao/pegtl.hpp)
find_package(ZLIB REQUIRED)
if (NOT PARTICLEAO_GEMMI_INCLUDE_DIR OR NOT PARTICLEAO_PEGTL_INCLUDE_DIR)
  message(FATAL_ERROR "ParticleAO: gemmi's headers (gemmi-dev) and PEGTL's (tao-pegtl-dev) are "
    "needed for vtkParticleMMCIFReader; Utilities/setup.sh installs them")
endif ()

vtk_module_add_module(ParticleAO::Filters
  CLASSES ${classes}
  SOURCES ${private_sources} ${shader_files} "${PARTICLEAO_GLAD_SOURCE}"
  PRIVATE_HEADERS ${private_headers})
# Kernel headers (private) are used by Rendering and the tests from the build tree.
vtk_module_include(ParticleAO::Filters
  INTERFACE "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
find_package(glm REQUIRED) # GLSL's types for the CPU side of the shared coverage formula
vtk_module_link(ParticleAO::Filters PRIVATE ${CMAKE_DL_LIBS} glm::glm ${particleao_openvdb} ZLIB::ZLIB)
vtk_module_include(ParticleAO::Filters
  PRIVATE "${CMAKE_CURRENT_BINARY_DIR}" "${PARTICLEAO_GLAD_INCLUDE_DIR}"
    "${PARTICLEAO_GEMMI_INCLUDE_DIR}" "${PARTICLEAO_PEGTL_INCLUDE_DIR}")
