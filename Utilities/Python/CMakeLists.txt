# The pure-Python part of the `particleao` package, next to the wrapped extension modules.
set(python_files
  particleao/__init__.py
  particleao/__main__.py
  particleao/trajectory.py
  particleao/view.py)
set(python_build_dir "${CMAKE_BINARY_DIR}/${particleao_python_destination}")
foreach (file IN LISTS python_files)
  configure_file("${file}" "${python_build_dir}/${file}" COPYONLY)
  get_filename_component(dir "${file}" DIRECTORY)
  install(FILES "${file}" DESTINATION "${particleao_python_destination}/${dir}")
endforeach ()
# Tests and scripts find the build tree's package through this variable.
set(PARTICLEAO_PYTHONPATH "${python_build_dir}" CACHE INTERNAL "")
