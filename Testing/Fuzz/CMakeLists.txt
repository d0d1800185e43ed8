# libFuzzer targets for ParticleAO's particle readers, built by Utilities/fuzz.sh (a standalone
# project: it is not part of the main build). It builds the readers' module ParticleAO::FiltersIO
# (Filters/IO/vtk.module, the module of the main build) once more, with clang, ASan + UBSan and
# -fsanitize=fuzzer-no-link (coverage instrumentation), as a static library, against ParaView
# 5.11's VTK (only the modules the readers use); ParaView's own libraries are not instrumented.
# One executable per format: fuzz_<format>.
#
#   cmake -S Testing/Fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 \
#     -DCMAKE_C_COMPILER=clang-14 -DVTK_DIR=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk
cmake_minimum_required(VERSION 3.16)
project(ParticleAOFuzz LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer); found ${CMAKE_CXX_COMPILER_ID}")
endif ()

find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel CommonMisc)

get_filename_component(particleao_io_default "${CMAKE_CURRENT_SOURCE_DIR}/../../Filters/IO"
  ABSOLUTE)
set(PARTICLEAO_FUZZ_IO_DIR "${particleao_io_default}" CACHE PATH
  "The reader module to fuzz (another checkout's Filters/IO, e.g. to replay a finding on an old version)")
set(sanitizers "-fsanitize=address,undefined" "-fno-sanitize-recover=all"
  "-fno-omit-frame-pointer" "-g")

# Everything built here is instrumented: the module's sources with the coverage that guides the
# fuzzer, the fuzz targets with libFuzzer's main (below).
add_compile_options(${sanitizers} -fsanitize=fuzzer-no-link)
set(BUILD_SHARED_LIBS OFF)
vtk_module_scan(
  MODULE_FILES     "${PARTICLEAO_FUZZ_IO_DIR}/vtk.module"
  REQUEST_MODULES  ParticleAO::FiltersIO
  PROVIDES_MODULES particleao_modules
  ENABLE_TESTS     OFF)
vtk_module_build(
  MODULES             ${particleao_modules}
  INSTALL_HEADERS     OFF
  ARCHIVE_DESTINATION lib
  LIBRARY_DESTINATION lib
  RUNTIME_DESTINATION bin
  HEADERS_DESTINATION include
  CMAKE_DESTINATION   lib/cmake/particleao-fuzz
  LICENSE_DESTINATION share/licenses/particleao-fuzz) # nothing here is installed

# format:reader class:file extension
set(formats
  pdb:vtkParticlePDBReader:.pdb
  pqr:vtkParticlePQRReader:.pqr
  gro:vtkParticleGROReader:.gro
  xyz:vtkParticleXYZReader:.xyz
  lammpsdump:vtkParticleLAMMPSDumpReader:.lammpstrj
  lammpsdata:vtkParticleLAMMPSDataReader:.data)
foreach (spec IN LISTS formats)
  string(REPLACE ":" ";" entry "${spec}")
  list(GET entry 0 format)
  list(GET entry 1 class)
  list(GET entry 2 extension)
  add_executable(fuzz_${format} FuzzParticleReaders.cxx)
  target_compile_definitions(fuzz_${format} PRIVATE
    "PARTICLEAO_FUZZ_READER=${class}" "PARTICLEAO_FUZZ_HEADER=\"${class}.h\""
    "PARTICLEAO_FUZZ_EXTENSION=\"${extension}\"")
  target_compile_options(fuzz_${format} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${format} PRIVATE ParticleAO::FiltersIO)
endforeach ()
