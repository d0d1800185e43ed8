add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(Benchmarks)
add_subdirectory(Reference) # the independent AO reference (Embree) for the AO accuracy suite
