# Python tests: Debian's /usr/bin/python3 (import vtk, particleao), and ParaView's pvbatch and
# pvpython loading the plugin. The build tree's package comes first on PYTHONPATH.
# Label "x": the test opens an X connection (a VTK render window); only such a test is run again,
# and only when its X connection failed (Utilities/ctest-retry-x.sh). Label every new one that does.
set(python_env
  "PYTHONPATH=${PARTICLEAO_PYTHONPATH}"
  "PARTICLEAO_DATA=${CMAKE_SOURCE_DIR}/Data"
  "PARTICLEAO_PLUGIN=$<TARGET_FILE:ParticleAO>")
set(fail_on_vtk_messages "ERR\\|;WARN\\|;Traceback")
# pvbatch and pvpython: off screen, and without ParaView's own X display test. That test opens an
# X connection of its own and, when it fails (as about one in a dozen does here, see
# shared/STACK.md), does not abort: the process goes on believing it cannot render. Under MPI that
# rank then takes another delivery path than the others (it gathers data to rank 0 while they
# composite), and the run hangs instead of failing. Without the test, a rank's only X connection
# is its render window's, whose failure aborts with "bad X server connection", which
# Utilities/ctest-retry-x.sh recognises.
set(paraview_flags --force-offscreen-rendering --disable-xdisplay-test)

# particleao_python_cases(<prefix> <script> CASES <case>... LABELS <label>... FAIL <regex>...):
# one entry <prefix><case> a case, `/usr/bin/python3 <script> <case>` with python_env, its
# labels, failed by any output line that matches a FAIL regular expression.
function (particleao_python_cases prefix script)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "CASES;LABELS;FAIL")
  foreach (case IN LISTS arg_CASES)
    add_test(NAME ${prefix}${case}
      COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/${script}" ${case})
    set_tests_properties(${prefix}${case} PROPERTIES ENVIRONMENT "${python_env}"
      LABELS "${arg_LABELS}" FAIL_REGULAR_EXPRESSION "${arg_FAIL}")
  endforeach ()
endfunction ()

# particleao_paraview_script(<name> <script> [LABELS <label>...]): <script> under pvbatch and
# under pvpython (entries <name>.pvbatch, <name>.pvpython), off screen, with python_env, failed by
# any VTK error or warning.
function (particleao_paraview_script name script)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "LABELS")
  foreach (exe IN ITEMS pvbatch pvpython)
    string(TOUPPER "${exe}" exe_var)
    add_test(NAME ${name}.${exe}
      COMMAND "${${exe_var}}" ${paraview_flags} "${CMAKE_CURRENT_SOURCE_DIR}/${script}")
    set_tests_properties(${name}.${exe} PROPERTIES ENVIRONMENT "${python_env}"
      FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}")
    if (arg_LABELS)
      set_tests_properties(${name}.${exe} PROPERTIES LABELS "${arg_LABELS}")
    endif ()
  endforeach ()
endfunction ()

add_test(NAME Python.HashGrid
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/TestHashGrid.py")
add_test(NAME Python.VoxelizerDensity
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/TestVoxelizerDensity.py")
# The compare-and-swap scatter (no GL_NV_shader_atomic_float: PARTICLEAO_NO_ATOMIC_FLOAT=1)
# against the CPU reference and the atomic-float path; 125 = no EGL context (skipped).
add_test(NAME Python.VoxelizerCAS
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/TestVoxelizerCAS.py" egl)
set_tests_properties(Python.VoxelizerCAS PROPERTIES ENVIRONMENT "${python_env}"
  SKIP_RETURN_CODE 125 FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}")
# The GPU gather's skips (issue 16): repeated candidates and full voxels, through its passes.
# Not labelled "gl": the sanitizer build (Utilities/sanitize.sh runs -L gl) has no Python package.
add_test(NAME Python.VoxelizerGPUSkips
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/TestVoxelizerGPUSkips.py" egl)
set_tests_properties(Python.VoxelizerGPUSkips PROPERTIES ENVIRONMENT "${python_env}" LABELS "voxel"
  SKIP_RETURN_CODE 125 FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}")
add_test(NAME Python.VoxelizerErrors
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/TestVoxelizerErrors.py")
# Backend Auto: the CPU on a GL that runs on the CPU (llvmpipe...), with backend_reason.
add_test(NAME Python.VoxelizerBackendAuto
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/TestVoxelizerBackendAuto.py")
set_tests_properties(Python.VoxelizerBackendAuto PROPERTIES ENVIRONMENT "${python_env}"
  SKIP_RETURN_CODE 125 FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}")
# `overlap` is PyPI-only: the venv made by Utilities/setup.sh (it sees Debian's vtk).
add_test(NAME Python.CoverageExactVsOverlap
  COMMAND "${PARTICLEAO_VENV_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestCoverageExact.py")
# The CPU backend's Exact path (issue 16): the octant volume W against `overlap`, the tiles'
# determinism, saturation and duplicates, and memory limits as errors.
add_test(NAME Python.CoverageOctantVolume
  COMMAND "${PARTICLEAO_VENV_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestOctantVolume.py")
add_test(NAME Python.VoxelizerCPUExact
  COMMAND "${PARTICLEAO_VENV_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestVoxelizerCPUExact.py")
add_test(NAME Python.VoxelizerMemory
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/TestVoxelizerMemory.py")
set_tests_properties(Python.CoverageOctantVolume Python.VoxelizerCPUExact PROPERTIES
  ENVIRONMENT "${python_env}" FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}")
set_tests_properties(Python.VoxelizerMemory PROPERTIES ENVIRONMENT "${python_env}"
  FAIL_REGULAR_EXPRESSION "Traceback")
# OpenVDB export, read back with pyopenvdb (python3-openvdb); 125 = skipped where particleao was
# built without OpenVDB or pyopenvdb is missing.
add_test(NAME Python.VDBWriter
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/TestVDBWriter.py")
set_tests_properties(Python.VDBWriter PROPERTIES ENVIRONMENT "${python_env}"
  FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}" SKIP_RETURN_CODE 125)
find_program(PVBATCH pvbatch REQUIRED)
find_program(PVPYTHON pvpython REQUIRED)
add_test(NAME ParaView.PluginLoad.pvbatch
  COMMAND "${PVBATCH}" ${paraview_flags} "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginLoad.py")
add_test(NAME ParaView.PluginLoad.pvpython
  COMMAND "${PVPYTHON}" ${paraview_flags} "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginLoad.py")
set_tests_properties(Python.VoxelizerErrors PROPERTIES ENVIRONMENT "${python_env}"
  FAIL_REGULAR_EXPRESSION "Traceback")
set_tests_properties(Python.HashGrid Python.VoxelizerDensity Python.CoverageExactVsOverlap ParaView.PluginLoad.pvbatch ParaView.PluginLoad.pvpython
  PROPERTIES ENVIRONMENT "${python_env}" FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}")

# Stress cases (ctest -L stress): each its own entry, checked against the CPU reference or an
# exact value (TestStress.py lists them).
particleao_python_cases(Stress. TestStress.py
  CASES offset flat line radii_span resolution_1 bounds_smaller boundaries coincident zero_radius
        repeated polydisperse
  LABELS stress FAIL ${fail_on_vtk_messages})

# The plugin as a ParaView user walks it (pvbatch and pvpython).
particleao_paraview_script(ParaView.Voxelizer TestPluginVoxelizer.py)

# Particle readers (ctest -R Reader): each reader on the bundled real files, checked against the
# files' own counts and columns, and on broken copies (each error, with its line number, caught
# by an observer so nothing prints; a failed check or a Python exception fails the entry).
# TestReaders.py lists the cases.
particleao_python_cases(Reader. TestReaders.py
  CASES pdb_il2 pdb_rho pdb_1tii pdb_models vtk_pdb_reader pqr_adk gro_bigbox gro_frames xyz
        xyz_frames lammps_dump lammps_dump_columns lammps_data crlf broken_pdb broken_pqr
        broken_gro broken_xyz broken_dump broken_data broken_files fuzz_findings voxelizer
  LABELS reader FAIL Traceback)

# The "Particle AO" representation (pvbatch and pvpython): properties, screenshots checked
# numerically against the mapper's AO image and against a baseline, composite and radius-less
# input, Save Data as .vdb. Rendering: run under Xvfb.
particleao_paraview_script(ParaView.AORepresentation TestPluginAORepresentation.py LABELS x)

add_test(NAME ParaView.Readers.pvbatch
  COMMAND "${PVBATCH}" ${paraview_flags} "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginReaders.py")
set_tests_properties(ParaView.Readers.pvbatch PROPERTIES ENVIRONMENT "${python_env}"
  FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}")

add_test(NAME Python.CommandLine
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/TestCommandLine.py")
set_tests_properties(Python.CommandLine PROPERTIES ENVIRONMENT "${python_env}" LABELS "x"
  FAIL_REGULAR_EXPRESSION "Traceback")

# vtkParticleAOMapper (ctest -L ao): A of both modes on scenes with known values (open, closed
# shell, sphere above a plane), against a CPU ray caster on real data, 1/sqrt(rays), rebuild
# counts. Rendering: run under Xvfb (Utilities/test.sh does).
particleao_python_cases(AO. TestAOMapper.py
  CASES open closed analytic cpu_reference convergence rebuilds scene_cpu_gpu pyramid_automatic
        cone_vs_ray compose
  LABELS ao x FAIL ${fail_on_vtk_messages})

# The mapper under stress (label stress as well): repeated renders with changing data (no GPU or
# memory growth), invalid and degenerate particles, coordinates offset by 1e7.
particleao_python_cases(Stress.ao_ TestAOMapper.py
  CASES stress_repeated stress_invalid stress_offset
  LABELS stress ao x FAIL Traceback)

# The AO accuracy suite (ctest -L ao): the mapper's A, pixel by pixel, against the independent
# Embree reference (Testing/Reference) from 14 views (random rotations with roll, perspective and
# parallel, a rotated/moved/scaled actor) per data set and AO radius. TestAOAccuracy.py states the
# bars; every view's row is printed.
foreach (data IN ITEMS il2 adk drum)
  foreach (radius IN ITEMS 0 1)
    add_test(NAME AOAccuracy.${data}.${radius}
      COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/TestAOAccuracy.py"
              $<TARGET_FILE:ParticleAOReferenceAO> ${data} ${radius})
    set_tests_properties(AOAccuracy.${data}.${radius} PROPERTIES ENVIRONMENT "${python_env}"
      LABELS "ao;x" FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}")
  endforeach ()
endforeach ()

# The sparse estimate (vtkParticleAOMapper::SparseEstimate) against every pixel's and the Embree
# reference, from turned views with spheres large on screen. TestAOSparse.py states the bars.
add_test(NAME AO.sparse
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/TestAOSparse.py"
          $<TARGET_FILE:ParticleAOReferenceAO>)
set_tests_properties(AO.sparse PROPERTIES ENVIRONMENT "${python_env}"
  LABELS "ao;x" FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}")

# The surface cache (vtkParticleAOMapper::SurfaceCacheResolution) as a user turning the camera uses
# it: warm frames against cold ones bit for bit and against the Embree reference, a screenshot,
# a changed setting and changed data, a scene too large for it.
add_test(NAME AO.surface_cache
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/TestAOSurfaceCache.py"
          $<TARGET_FILE:ParticleAOReferenceAO>)
set_tests_properties(AO.surface_cache PROPERTIES ENVIRONMENT "${python_env}"
  LABELS "ao;x" FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}")

# ParaView over MPI (ctest -L mpi): TestParallel.py under `mpiexec -n 2` and `-n 3`
# `pvbatch --symmetric`, against one process: the voxelizer's pieces bit for bit (Gather), the
# .vdb and .pvti written from the distributed image, collective errors, and IceT-composited
# screenshots of the "Particle AO" representation and of a Volume against the serial run's
# (Parallel.render.1, a fixture; it checks its AO screenshots against the serial
# vtkParticleAOMapper's A), and Automatic's pyramid kind on ranks whose pieces differ. Every
# rank's output is checked; any VTK error fails the entry.
find_program(MPIEXEC mpiexec REQUIRED)
set(parallel_tmp "${CMAKE_CURRENT_BINARY_DIR}/parallel")
file(MAKE_DIRECTORY "${parallel_tmp}")
set(parallel_env ${python_env} "PARTICLEAO_TEST_TMP=${parallel_tmp}")
add_test(NAME Parallel.render.1
  COMMAND "${PVBATCH}" ${paraview_flags}
          "${CMAKE_CURRENT_SOURCE_DIR}/TestParallel.py" render "${parallel_tmp}")
set_tests_properties(Parallel.render.1 PROPERTIES ENVIRONMENT "${parallel_env}" LABELS "mpi;x"
  FIXTURES_SETUP parallel_render_reference FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}")
foreach (ranks IN ITEMS 2 3)
  foreach (case IN ITEMS voxels vdb pvti errors render pyramid)
    add_test(NAME Parallel.${case}.${ranks}
      COMMAND "${MPIEXEC}" --allow-run-as-root --oversubscribe -n ${ranks}
              "${PVBATCH}" --symmetric ${paraview_flags}
              "${CMAKE_CURRENT_SOURCE_DIR}/TestParallel.py" ${case} "${parallel_tmp}")
    set_tests_properties(Parallel.${case}.${ranks} PROPERTIES ENVIRONMENT "${parallel_env}"
      LABELS "mpi" PROCESSORS ${ranks} TIMEOUT 300 FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}")
  endforeach ()
  set_tests_properties(Parallel.render.${ranks} PROPERTIES FIXTURES_REQUIRED parallel_render_reference
    LABELS "mpi;x")
  set_tests_properties(Parallel.pyramid.${ranks} PROPERTIES LABELS "mpi;x") # it renders too
endforeach ()

# A failed X connection in ParaView's own X display test (see paraview_flags) on one of 3 ranks:
# the run must pass (with --disable-xdisplay-test that connection is not opened), not hang.
add_library(ParticleAOFailXDisplayTest MODULE FailXDisplayTest.c)
target_link_libraries(ParticleAOFailXDisplayTest PRIVATE ${CMAKE_DL_LIBS})
add_test(NAME Parallel.xdisplay_test.3
  COMMAND "${MPIEXEC}" --allow-run-as-root --oversubscribe -n 3
          -x "LD_PRELOAD=$<TARGET_FILE:ParticleAOFailXDisplayTest>"
          -x PARTICLEAO_FAIL_XDISPLAY_TEST_RANK=1
          "${PVBATCH}" --symmetric ${paraview_flags}
          "${CMAKE_CURRENT_SOURCE_DIR}/TestParallel.py" xdisplay_test)
set_tests_properties(Parallel.xdisplay_test.3 PROPERTIES ENVIRONMENT "${parallel_env}"
  LABELS "mpi;x" PROCESSORS 3 TIMEOUT 120 FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}")

# The voxelizer as a user's script runs it (issue 14): OpenDataFile, the proxy's defaults plus
# Resolution, SaveData to .vdb and .pvti; plain pvbatch writes the one-process files (a fixture),
# `mpiexec -n 2`/`-n 3 pvbatch --symmetric` compare theirs with them (PDB, GRO, LAMMPS dump).
set(parallel_script_tmp "${CMAKE_CURRENT_BINARY_DIR}/parallel-script")
add_test(NAME ParallelScript.1
  COMMAND "${PVBATCH}" ${paraview_flags}
          "${CMAKE_CURRENT_SOURCE_DIR}/TestParallelScript.py" "${parallel_script_tmp}")
set_tests_properties(ParallelScript.1 PROPERTIES FIXTURES_SETUP parallel_script_reference)
foreach (ranks IN ITEMS 2 3)
  add_test(NAME ParallelScript.${ranks}
    COMMAND "${MPIEXEC}" --allow-run-as-root --oversubscribe -n ${ranks}
            "${PVBATCH}" --symmetric ${paraview_flags}
            "${CMAKE_CURRENT_SOURCE_DIR}/TestParallelScript.py" "${parallel_script_tmp}")
  set_tests_properties(ParallelScript.${ranks} PROPERTIES PROCESSORS ${ranks}
    FIXTURES_REQUIRED parallel_script_reference)
endforeach ()
set_tests_properties(ParallelScript.1 ParallelScript.2 ParallelScript.3 PROPERTIES
  ENVIRONMENT "${python_env}" LABELS "mpi" FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}"
  TIMEOUT 300)

# Saved images keep what converged (ctest -L ao; x: needs an X display): a converged Ray Cast
# estimate saved through vtkWindowToImageFilter, the CLI's PNG and ParaView's SaveScreenshot; and
# the "Particle AO" representation's AO after interactive rotation, then still, against the serial
# mapper and the Embree reference (TestPluginAOCamera.py).
foreach (case IN ITEMS window_to_image cli)
  add_test(NAME SavedImages.${case}
    COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/TestSavedImages.py" ${case})
endforeach ()
add_test(NAME SavedImages.screenshot
  COMMAND "${PVPYTHON}" ${paraview_flags} "${CMAKE_CURRENT_SOURCE_DIR}/TestSavedImages.py" screenshot)
add_test(NAME ParaView.AOCamera.pvbatch
  COMMAND "${PVBATCH}" ${paraview_flags} "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginAOCamera.py")
# Inside a closed shell one sphere thick (issue 18): "Particle AO" from a camera inside, turned as
# a user drags it, A at the central sphere and in the saved screenshot (TestPluginAOShell.py).
particleao_paraview_script(ParaView.AOShell TestPluginAOShell.py LABELS "ao;x")
set_tests_properties(SavedImages.window_to_image SavedImages.cli SavedImages.screenshot
  ParaView.AOCamera.pvbatch PROPERTIES
  ENVIRONMENT "${python_env};PARTICLEAO_REFERENCE_AO=$<TARGET_FILE:ParticleAOReferenceAO>"
  LABELS "ao;x" FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}")

# Formats through libraries (issue 17): PDBx/mmCIF through gemmi (vtkParticleMMCIFReader) and
# models as time steps (mmCIF and PDB), checked against the file's text and python3-gemmi.
particleao_python_cases(MMCIF. TestMMCIF.py
  CASES 4x8u gzip_and_extensions models altloc_hetatm pdb_models errors
  LABELS reader FAIL Traceback)
# Trajectories through MDAnalysis (particleao.TrajectoryReader) on Data/adk_oplsaa.gro + .xtc,
# against MDAnalysis's own Universe; ParaView: File > Open of .pdbx and .xtc, two animation steps.
particleao_python_cases(Trajectory. TestTrajectory.py
  CASES frames radii arrays_units errors sibling pieces
  LABELS reader FAIL Traceback)
add_test(NAME ParaView.Trajectory.pvbatch
  COMMAND "${PVBATCH}" ${paraview_flags} "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginTrajectory.py")
set_tests_properties(ParaView.Trajectory.pvbatch PROPERTIES ENVIRONMENT "${python_env}"
  LABELS "reader;x" FAIL_REGULAR_EXPRESSION "${fail_on_vtk_messages}")
# The command line over frames: render|voxelize FILE [TRAJECTORY] --frames a:b[:step] / --time,
# -o out_%04d.png, a LAMMPS pour's first non-empty step, errors that list the times.
add_test(NAME Python.CommandLineFrames
  COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/TestCommandLineFrames.py")
set_tests_properties(Python.CommandLineFrames PROPERTIES ENVIRONMENT "${python_env}" LABELS "x"
  FAIL_REGULAR_EXPRESSION "Traceback")
