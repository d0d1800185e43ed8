# particleao_embed_shaders(<out_var> <file.glsl>...)
#
# Embeds each GLSL file as a C string at build time (VTK's vtk_encode_string): the shader
# `glsl/Foo.glsl` becomes `const char* Foo` declared in the generated header `Foo.h`. Appends the
# generated sources and headers to <out_var>. Shaders stay .glsl files, never C++ literals.
include("${ParaView_DIR}/vtk/vtkEncodeString.cmake")
function (particleao_embed_shaders out_var)
  set(_generated)
  foreach (_shader IN LISTS ARGN)
    get_filename_component(_name "${_shader}" NAME_WE)
    vtk_encode_string(
      INPUT         "${_shader}"
      NAME          "${_name}"
      HEADER_OUTPUT _header
      SOURCE_OUTPUT _source)
    list(APPEND _generated "${_header}" "${_source}")
  endforeach ()
  set("${out_var}" ${${out_var}} ${_generated} PARENT_SCOPE)
endfunction ()
