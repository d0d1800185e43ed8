# Independent ambient-occlusion reference (ground truth): Embree 3 ray tracing of the spheres,
# sharing no code with the ParticleAO mapper. Debian: libembree-dev.
# Required: the AO accuracy suite (ctest -L ao) has no ground truth without it.
find_package(embree 3 REQUIRED CONFIG)
find_package(Threads REQUIRED)

add_executable(ParticleAOReferenceAO ParticleAOReferenceAO.cxx)
target_compile_features(ParticleAOReferenceAO PRIVATE cxx_std_17)
target_link_libraries(ParticleAOReferenceAO PRIVATE embree Threads::Threads)

# The reference checked on its own against analytic results.
add_test(NAME Reference.Analytic
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/TestReferenceAO.py"
          $<TARGET_FILE:ParticleAOReferenceAO>)
set_tests_properties(Reference.Analytic PROPERTIES
  LABELS "ao" FAIL_REGULAR_EXPRESSION "Traceback")
