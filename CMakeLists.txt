# ParticleAO: GPU particle voxelization and ambient occlusion for VTK and ParaView.
#
# Out-of-tree VTK modules (Filters, Filters/IO, Filters/GL, Filters/OpenVDB, Filters/Parallel,
# Rendering; README.md, ARCHITECTURE) built against ParaView 5.11's VTK, wrapped into the
# Python package `particleao`, and packaged as the ParaView plugin `ParticleAO` from the same
# libraries (one copy of each). See README.md for the two set-up commands.
cmake_minimum_required(VERSION 3.16)
project(ParticleAO VERSION 0.1.0 LANGUAGES C CXX) # C: VTK's MPI target needs MPI_C

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Shared modules: otherwise vtk_module_build makes static ones and every consumer gets a copy.
set(BUILD_SHARED_LIBS ON)
# Hidden by default: our GL loader's symbols must not clash with other loaders in the process.
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

# `cmake --install` puts ParticleAO beside Debian's ParaView (as a Debian package would), where
# /usr/bin/python3 (/usr/lib/python3/dist-packages) and ParaView
# (/usr/lib/x86_64-linux-gnu/paraview-5.11/plugins) find it. -DCMAKE_INSTALL_PREFIX=... for
# elsewhere (then set PYTHONPATH and PV_PLUGIN_PATH).
if (CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT)
  set(CMAKE_INSTALL_PREFIX "/usr" CACHE PATH "Install prefix" FORCE)
endif ()
include(GNUInstallDirs)
include(CTest)

# Components only: without them find_package(ParaView) wants Qt5's development files.
find_package(ParaView 5.11 REQUIRED
  COMPONENTS RemotingCore RemotingServerManager RemotingViews)
# Debian's /usr/bin/python3 is the interpreter ParaView's VTK is built for.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python used for wrapping and tests")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/Utilities/CMake")
include(ParticleAOGlad)      # generates the GL 4.5 core loader (PyPI glad2)
include(ParticleAOShaders)   # particleao_embed_shaders(): .glsl -> C strings

# Debian's /usr/bin/python3 searches /usr/lib/python3/dist-packages.
set(particleao_python_destination "lib/python3/dist-packages" CACHE STRING
  "Where the `particleao` package is installed, relative to the install prefix")

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

# OpenVDB export (ParticleAO::FiltersOpenVDB) only where OpenVDB is found: its vtk.module's
# CONDITION reads this. Debian ships FindOpenVDB.cmake but no config file (libopenvdb-dev,
# libboost-iostreams-dev, libtbb-dev).
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(OpenVDB QUIET)

# The modules of the Python package and the plugin; FiltersOpenVDB where OpenVDB is found.
set(particleao_library_modules ParticleAO::FiltersGL ParticleAO::FiltersIO ParticleAO::Filters
  ParticleAO::FiltersParallel ParticleAO::Rendering)
if (TARGET OpenVDB::openvdb)
  message(STATUS "ParticleAO: OpenVDB ${OpenVDB_VERSION} found: building ParticleAO::FiltersOpenVDB")
  list(APPEND particleao_library_modules ParticleAO::FiltersOpenVDB)
  set(PARTICLEAO_HAVE_OPENVDB ON CACHE INTERNAL "vtkParticleVDBWriter is built")
else ()
  message(STATUS "ParticleAO: OpenVDB not found: ParticleAO::FiltersOpenVDB is not built")
  set(PARTICLEAO_HAVE_OPENVDB OFF CACHE INTERNAL "vtkParticleVDBWriter is built")
endif ()

vtk_module_find_modules(particleao_module_files "${CMAKE_CURRENT_SOURCE_DIR}")
vtk_module_scan(
  MODULE_FILES     ${particleao_module_files}
  REQUEST_MODULES  ${particleao_library_modules} ParticleAO::Representation
  PROVIDES_MODULES particleao_modules
  ENABLE_TESTS     OFF) # tests live in Testing/ at the top level (DESIGN.md layout)
vtk_module_build(
  MODULES             ${particleao_modules}
  INSTALL_EXPORT      ParticleAO
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/particleao"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/particleao"
  VERSION             "${PROJECT_VERSION}")

# Python: `import particleao` (the package's __init__.py is ours, the extension modules VTK's).
# Not the plugin's ParticleAO::Representation (Plugin/Representation): it needs ParaView's
# RemotingViews, which `import particleao` must not.
set(particleao_python_build_dir "${CMAKE_BINARY_DIR}/python")
vtk_module_wrap_python(
  MODULES           ${particleao_library_modules}
  TARGET            ParticleAO::Python
  PYTHON_PACKAGE    particleao
  MODULE_DESTINATION "${particleao_python_destination}"
  BUILD_STATIC      OFF
  INSTALL_HEADERS   OFF
  INSTALL_EXPORT    ParticleAOPython
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/particleao"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}")
add_subdirectory(Utilities/Python)

# ParaView plugin (Plugin/CMakeLists.txt calls paraview_add_plugin).
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  particleao_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS              ${particleao_plugins}
  LIBRARY_SUBDIRECTORY "paraview-5.11/plugins"
  TARGET               ParticleAO_plugins
  INSTALL_HEADERS      OFF
  INSTALL_EXPORT       ParticleAOPlugins
  CMAKE_DESTINATION    "${CMAKE_INSTALL_LIBDIR}/cmake/particleao"
  ADD_INSTALL_RPATHS   ON)

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
