add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(Benchmarks)
add_subdirectory(Reference) # the independent AO reference (Embree) for the AO accuracy suite

# Utilities/ctest-retry-x.sh reruns only X connection failures of tests labelled x (checked on a
# small ctest project of its own).
add_test(NAME Utilities.RetryX COMMAND bash "${CMAKE_SOURCE_DIR}/Utilities/TestCtestRetryX.sh")

# The module graph of the README's ARCHITECTURE section, and its rule: no module includes a header
# in another module's Private/ folder.
add_test(NAME Utilities.ModuleGraph
  COMMAND /usr/bin/python3 "${CMAKE_SOURCE_DIR}/Utilities/module_graph.py" --check)
