# Generates one OpenGL 4.5 core loader with the PyPI package glad2. The same loader works under EGL,
# OSMesa and (through glvnd's single dispatch layer) VTK's GLX context, unlike libepoxy (aborts under
# OSMesa) or linking libOSMesa directly (lacks newer entry points). See ../shared/STACK.md.
#
# Sets PARTICLEAO_GLAD_SOURCE (gl.c) and PARTICLEAO_GLAD_INCLUDE_DIR.
set(PARTICLEAO_VENV_PYTHON "${CMAKE_SOURCE_DIR}/.venv/bin/python" CACHE FILEPATH
  "The venv Python with the PyPI packages glad2 (GL loader generator) and overlap (tests); Utilities/setup.sh makes it")
set(_glad_dir "${CMAKE_BINARY_DIR}/glad")
if (NOT EXISTS "${_glad_dir}/src/gl.c")
  execute_process(
    COMMAND "${PARTICLEAO_VENV_PYTHON}" -m glad --api "gl:core=4.5" --out-path "${_glad_dir}"
            --reproducible --quiet
            --extensions "GL_NV_shader_atomic_float,GL_ARB_gpu_shader_int64,GL_KHR_debug" c
    RESULT_VARIABLE _glad_result
    OUTPUT_VARIABLE _glad_output ERROR_VARIABLE _glad_output)
  if (NOT _glad_result EQUAL 0 OR NOT EXISTS "${_glad_dir}/src/gl.c")
    message(FATAL_ERROR
      "Could not generate the GL loader with glad2 using ${PARTICLEAO_VENV_PYTHON}:\n"
      "${_glad_output}\n"
      "Run Utilities/setup.sh (it makes .venv with glad2), or pass "
      "-DPARTICLEAO_VENV_PYTHON=<a python with `pip install glad2`>.")
  endif ()
endif ()
# The loader is compiled into ParticleAO::Filters itself (not a separate library, which would
# have to be exported and installed); its symbols stay hidden there.
set(PARTICLEAO_GLAD_SOURCE "${_glad_dir}/src/gl.c")
set(PARTICLEAO_GLAD_INCLUDE_DIR "${_glad_dir}/include")
