# Benchmarks are programs, not tests: nothing here is added to ctest, and nothing here is built by
# default. They are run by hand against the build tree, with the exact commands recorded in
# RESULTS.md next to their results, e.g.
#   PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \
#       Testing/Benchmarks/BenchmarkHashGrid.py --runs 9 --markdown /tmp/hashgrid.md

# The OpenVDB peer of BenchmarkVoxelizer.py and BenchmarkTimeVsError.py, only where OpenVDB is
# found, and only on request:
#   cmake --build build --target OpenVDBRasterize
# (the benchmarks build it when it is missing, benchlib/peers.py). Without OpenVDB nothing changes
# for the project.
if (NOT OpenVDB_FOUND)
  list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
  find_package(OpenVDB QUIET)
endif ()
if (OpenVDB_FOUND AND TARGET OpenVDB::openvdb)
  add_executable(OpenVDBRasterize EXCLUDE_FROM_ALL OpenVDBRasterize.cxx)
  target_link_libraries(OpenVDBRasterize PRIVATE OpenVDB::openvdb)
  target_compile_features(OpenVDBRasterize PRIVATE cxx_std_17)
  # Default visibility: with the project's hidden visibility, openvdb::initialize() crashes
  # (segfault registering the grid types, OpenVDB 10.0.1).
  set_target_properties(OpenVDBRasterize PROPERTIES
    CXX_VISIBILITY_PRESET default
    VISIBILITY_INLINES_HIDDEN OFF
    RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
endif ()
