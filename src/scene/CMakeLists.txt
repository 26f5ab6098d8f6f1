# Scene: TOML scene files (toml++, in .cpp files only) into validated plain structs. The
# rendering sections fill viz/render option structs from their headers only (GLM, header-only):
# the scene library does not link the renderer.
find_package(tomlplusplus REQUIRED)
find_package(glm REQUIRED)

add_library(toptrace_scene STATIC
  scene.cpp
  body_section.cpp
  gravity_section.cpp
  initial_section.cpp
  simulation_section.cpp
  view_section.cpp
  camera_section.cpp
  light_section.cpp
  style_section.cpp
  show_section.cpp
  trace_section.cpp
  geometry_section.cpp
  render_section.cpp
  animation_section.cpp
  output_section.cpp
  value_readers.cpp
  toml_reader.cpp
  units.cpp
  edit_distance.cpp
  output_path.cpp
)
target_link_libraries(toptrace_scene
  PUBLIC toptrace_physics toptrace_util glm::glm
  PRIVATE tomlplusplus::tomlplusplus toptrace_warnings)
