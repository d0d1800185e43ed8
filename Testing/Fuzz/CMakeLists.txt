# libFuzzer targets for ParticleAO's particle readers, built by Utilities/fuzz.sh (a standalone
# project: it is not part of the main build). The reader sources of Filters/ are compiled here
# once more, with clang, ASan + UBSan and -fsanitize=fuzzer-no-link (coverage instrumentation),
# against ParaView 5.11's VTK (only the four modules the readers use); ParaView's own libraries
# are not instrumented. One executable per format: fuzz_<format>.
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

find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel IOCore)

get_filename_component(particleao_filters_default "${CMAKE_CURRENT_SOURCE_DIR}/../../Filters"
  ABSOLUTE)
set(PARTICLEAO_FUZZ_FILTERS_DIR "${particleao_filters_default}" CACHE PATH
  "The reader sources to fuzz (another checkout's Filters/, e.g. to replay a finding on an old version)")
set(particleao_filters "${PARTICLEAO_FUZZ_FILTERS_DIR}")
set(sanitizers "-fsanitize=address,undefined" "-fno-sanitize-recover=all"
  "-fno-omit-frame-pointer" "-g")

# The export header that vtk_module_add_module generates for the real module: a static library
# here, so the macro is empty.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/particleaoFiltersModule.h"
  "#ifndef particleaoFiltersModule_h\n#define particleaoFiltersModule_h\n"
  "#define PARTICLEAOFILTERS_EXPORT\n#define PARTICLEAOFILTERS_NO_EXPORT\n"
  "#include \"vtkABINamespace.h\"\n#endif\n")

add_library(particleao_fuzz_readers STATIC
  "${particleao_filters}/ParticleAOElementRadii.cxx"
  "${particleao_filters}/ParticleAOLineReader.cxx"
  "${particleao_filters}/vtkParticleFileReader.cxx"
  "${particleao_filters}/vtkParticleGROReader.cxx"
  "${particleao_filters}/vtkParticleLAMMPSDataReader.cxx"
  "${particleao_filters}/vtkParticleLAMMPSDumpReader.cxx"
  "${particleao_filters}/vtkParticlePDBReader.cxx"
  "${particleao_filters}/vtkParticlePQRReader.cxx"
  "${particleao_filters}/vtkParticleXYZReader.cxx")
target_include_directories(particleao_fuzz_readers
  PUBLIC "${particleao_filters}" "${CMAKE_CURRENT_BINARY_DIR}")
target_compile_options(particleao_fuzz_readers PRIVATE ${sanitizers} -fsanitize=fuzzer-no-link)
target_link_libraries(particleao_fuzz_readers
  PUBLIC VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOCore)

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
  target_compile_options(fuzz_${format} PRIVATE ${sanitizers} -fsanitize=fuzzer)
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${format} PRIVATE particleao_fuzz_readers)
endforeach ()
