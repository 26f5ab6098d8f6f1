# Render: OpenGL 3.3 core off-screen (OSMesa or display-less EGL), Cairo labels, PLplot charts.
find_package(glm REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# Shaders built into the binary: shaders/*.{vert,frag} → embedded_shaders.cpp at build time.
set(TOPTRACE_SHADER_NAMES mesh.vert mesh.frag line.vert line.frag)
string(REPLACE ";" "," shader_names_csv "${TOPTRACE_SHADER_NAMES}")
set(shader_paths "")
foreach(name IN LISTS TOPTRACE_SHADER_NAMES)
  list(APPEND shader_paths ${PROJECT_SOURCE_DIR}/shaders/${name})
endforeach()
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders
          -DNAMES=${shader_names_csv} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${shader_paths} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)

add_library(toptrace_render STATIC
  vector_page.cpp
  gl_api.cpp
  osmesa_context.cpp
  egl_context.cpp
  gl_program.cpp
  render_targets.cpp
  screen_rects.cpp
  shader_source.cpp
  line_packing.cpp
  mesh_programs.cpp
  cairo_text.cpp
  text_panel.cpp
  label_overlay.cpp
  chart_overlay.cpp
  sector_blur.cpp
  side_by_side_renderer.cpp
  renderer.cpp
  gl_info.cpp
  ${embedded}
)
# OSMesa and EGL each bring their own GL dispatch; libGL is deliberately not linked. Plot draws
# the frames' strip charts (chart_overlay.cpp) and owns the Cairo handles both use.
target_link_libraries(toptrace_render
  PUBLIC toptrace_viz toptrace_plot toptrace_options toptrace_util glm::glm
  PRIVATE PkgConfig::OSMESA PkgConfig::EGL PkgConfig::CAIRO)
