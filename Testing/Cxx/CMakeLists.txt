# C++ tests: one executable per topic, one ctest entry per case (STYLE.md). GL compute tests run
# under EGL and under OSMesa (PARTICLEAO_GL); a test that cannot run here returns 125 (skipped).
set(test_env
  "PARTICLEAO_DATA=${CMAKE_SOURCE_DIR}/Data")
# Any VTK error or warning that a test did not observe itself fails it (vtkLogger's "ERR|").
set(fail_on_vtk_messages "ERR\\|;WARN\\|")

function (particleao_add_test_executable name)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE ${ARGN})
  set_property(GLOBAL APPEND PROPERTY particleao_cxx_tests ${name})
endfunction ()

# particleao_add_test(<test name> <executable> [args...]) under both headless APIs.
function (particleao_add_gl_test test exe)
  foreach (api IN ITEMS egl osmesa)
    add_test(NAME "${test}.${api}" COMMAND ${exe} ${ARGN})
    set_tests_properties("${test}.${api}" PROPERTIES
      ENVIRONMENT "${test_env};PARTICLEAO_GL=${api}" SKIP_RETURN_CODE 125 LABELS "gl"
      FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}")
  endforeach ()
endfunction ()

set(filters_deps ParticleAO::Filters ParticleAO::FiltersGL ParticleAO::FiltersIO VTK::IOChemistry VTK::CommonCore VTK::CommonDataModel)
foreach (exe IN ITEMS TestHashGridBackends TestHashGridScan TestHashGridSizes
                      TestHashGridInvalidInput TestHashGridOutlier TestGLContextFallback
                      TestVoxelizerMethods TestVoxelizerHandCases TestDirectionalPyramid)
  particleao_add_test_executable(${exe} ${filters_deps})
endforeach ()
particleao_add_test_executable(TestGLContextInsideVTK ${filters_deps}
  VTK::RenderingOpenGL2 VTK::RenderingUI VTK::RenderingCore)
vtk_module_autoinit(TARGETS TestGLContextInsideVTK MODULES VTK::RenderingOpenGL2 VTK::RenderingUI)

foreach (data IN ITEMS random il2.pdb 1tii.pdb rho.pdb)
  particleao_add_gl_test(HashGrid.Backends.${data} TestHashGridBackends ${data})
endforeach ()
foreach (cells IN ITEMS 1 2 1023 1024 1025 1000001)
  particleao_add_gl_test(HashGrid.Scan.${cells} TestHashGridScan ${cells})
endforeach ()
foreach (n IN ITEMS 0 1 1000000)
  particleao_add_gl_test(HashGrid.Particles.${n} TestHashGridSizes ${n})
endforeach ()
particleao_add_gl_test(HashGrid.InvalidInput TestHashGridInvalidInput)
particleao_add_gl_test(HashGrid.Outlier TestHashGridOutlier)
particleao_add_gl_test(GLContext.InsideVTKRenderWindow TestGLContextInsideVTK)
# Under the sanitizer stage: Mesa's GLX driver is unloaded at exit with allocations that
# LeakSanitizer then cannot attribute (an "<unknown module>"), so leak checking is off for this
# one test; address and undefined-behaviour checks stay on.
# Label x: it opens an X connection (Utilities/ctest-retry-x.sh may retry an X connection failure).
foreach (api IN ITEMS egl osmesa)
  set_property(TEST GLContext.InsideVTKRenderWindow.${api} APPEND PROPERTY ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  set_property(TEST GLContext.InsideVTKRenderWindow.${api} APPEND PROPERTY LABELS x)
endforeach ()

foreach (data IN ITEMS drum.lammpstrj rho.pdb data.powerlaw)
  particleao_add_gl_test(Voxelizer.Methods.${data} TestVoxelizerMethods ${data} 64)
endforeach ()
foreach (case IN ITEMS centre corner face empty large)
  particleao_add_gl_test(Voxelizer.HandCase.${case} TestVoxelizerHandCases ${case})
endforeach ()

# No GL (the CPU pyramid); labelled gl so that the sanitizer stage runs it too.
foreach (case IN ITEMS slab odd clamp random)
  add_test(NAME Pyramid.Directional.${case} COMMAND TestDirectionalPyramid ${case})
  set_tests_properties(Pyramid.Directional.${case} PROPERTIES LABELS "gl")
endforeach ()

add_test(NAME GLContext.FallbackToCPU COMMAND TestGLContextFallback)
set_tests_properties(GLContext.FallbackToCPU PROPERTIES
  ENVIRONMENT "${test_env};PARTICLEAO_GL=egl;__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json"
  FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}")


# vtkParticleAOMapper regression images (plain PNG baselines in Testing/Data/Baseline/; a failed
# comparison leaves the rendered image and the difference in Testing/Temporary/).
particleao_add_test_executable(TestParticleAOMapper ParticleAO::Rendering ${filters_deps}
  VTK::RenderingOpenGL2 VTK::RenderingUI VTK::RenderingCore VTK::TestingRendering
  VTK::FiltersSources VTK::IOXML)
vtk_module_autoinit(TARGETS TestParticleAOMapper MODULES VTK::RenderingOpenGL2 VTK::RenderingUI)
# cone and ray also compare the float A with TestParticleAOMapper_<mode>_A.vti (see the test;
# --write-a <file> writes a new one).
foreach (mode IN ITEMS none cone ray)
  set(a_baseline)
  if (NOT mode STREQUAL "none")
    set(a_baseline --a-baseline
      "${CMAKE_SOURCE_DIR}/Testing/Data/Baseline/TestParticleAOMapper_${mode}_A.vti")
  endif ()
  add_test(NAME AO.Image.${mode}
    COMMAND TestParticleAOMapper ${mode}
      -V "${CMAKE_SOURCE_DIR}/Testing/Data/Baseline/TestParticleAOMapper_${mode}.png"
      -T "${CMAKE_BINARY_DIR}/Testing/Temporary" ${a_baseline})
  # Label gl too: the sanitizer stage runs them (leak checks off, as for the other test in
  # VTK's GLX window: Mesa's driver leaves allocations LeakSanitizer cannot attribute).
  set_tests_properties(AO.Image.${mode} PROPERTIES
    ENVIRONMENT "${test_env};ASAN_OPTIONS=detect_leaks=0:abort_on_error=1"
    SKIP_RETURN_CODE 125 LABELS "ao;gl;x"
    FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}")
endforeach ()

# The near field's cover table (a private helper of Rendering, compiled in: not exported) against
# its thick-ray cover computed from the 3D construction. No GL; labelled gl so that the sanitizer
# stage runs it too.
add_executable(TestNearFieldCover TestNearFieldCover.cxx
  "${CMAKE_SOURCE_DIR}/Rendering/Private/ParticleAONearFieldCover.cxx")
target_include_directories(TestNearFieldCover PRIVATE "${CMAKE_SOURCE_DIR}/Rendering/Private")
set_property(GLOBAL APPEND PROPERTY particleao_cxx_tests TestNearFieldCover)
add_test(NAME AO.NearFieldCover COMMAND TestNearFieldCover)
set_tests_properties(AO.NearFieldCover PROPERTIES LABELS "ao;gl")

# All C++ test programs: what the sanitizer stage (Utilities/sanitize.sh) builds.
get_property(cxx_tests GLOBAL PROPERTY particleao_cxx_tests)
add_custom_target(particleao_cxx_tests DEPENDS ${cxx_tests})

