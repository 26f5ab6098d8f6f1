# Scene: TOML scene files (toml++, in .cpp files only) into validated plain structs. The
# rendering sections fill the plain option structs of src/options, through its validators.
find_package(tomlplusplus REQUIRED)
find_package(fmt REQUIRED)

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
  hud_section.cpp
  geometry_section.cpp
  render_section.cpp
  animation_section.cpp
  output_section.cpp
  output_kinds.cpp
  value_readers.cpp
  toml_reader.cpp
  units.cpp
  edit_distance.cpp
  output_path.cpp
  scene_motion.cpp
  work_estimate.cpp
  scene_variant.cpp
  figure_section.cpp
  figure_kinds.cpp
  figure_set_file.cpp
  sweep_file.cpp
)
target_link_libraries(toptrace_scene
  PUBLIC toptrace_options toptrace_physics toptrace_util
  PRIVATE tomlplusplus::tomlplusplus fmt::fmt toptrace_warnings)
