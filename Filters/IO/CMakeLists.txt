# ParticleAO::FiltersIO: the particle readers. No GL and no other ParticleAO module: the fuzz build
# (Testing/Fuzz) builds this module alone.
set(classes
  vtkParticleFileReader
  vtkParticleGROReader
  vtkParticleLAMMPSDataReader
  vtkParticleLAMMPSDumpReader
  vtkParticleMMCIFReader
  vtkParticlePDBReader
  vtkParticlePQRReader
  vtkParticleXYZReader)
set(private_sources
  Private/ParticleAOAtomArrays.cxx
  Private/ParticleAOElementRadii.cxx
  Private/ParticleAOLineReader.cxx)
set(private_headers
  Private/ParticleAOAtomArrays.h
  Private/ParticleAOElementRadii.h
  Private/ParticleAOLineReader.h)

# PDBx/mmCIF through gemmi (vtkParticleMMCIFReader): Debian's gemmi-dev is header-only; its CIF
# parser needs PEGTL's headers (tao-pegtl-dev, not a dependency of gemmi-dev) and zlib for .gz.
find_path(PARTICLEAO_GEMMI_INCLUDE_DIR gemmi/mmread.hpp)
find_path(PARTICLEAO_PEGTL_INCLUDE_DIR tao/pegtl.hpp)
find_package(ZLIB REQUIRED)
if (NOT PARTICLEAO_GEMMI_INCLUDE_DIR OR NOT PARTICLEAO_PEGTL_INCLUDE_DIR)
  message(FATAL_ERROR "ParticleAO: gemmi's headers (gemmi-dev) and PEGTL's (tao-pegtl-dev) are "
    "needed for vtkParticleMMCIFReader; Utilities/setup.sh installs them")
endif ()

vtk_module_add_module(ParticleAO::FiltersIO
  CLASSES ${classes}
  SOURCES ${private_sources}
  PRIVATE_HEADERS ${private_headers})
vtk_module_link(ParticleAO::FiltersIO PRIVATE ZLIB::ZLIB)
vtk_module_include(ParticleAO::FiltersIO
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Private"
    "${PARTICLEAO_GEMMI_INCLUDE_DIR}" "${PARTICLEAO_PEGTL_INCLUDE_DIR}")
