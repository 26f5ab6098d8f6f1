# Scene: TOML scene files (toml++, in .cpp files only) into validated plain structs.
find_package(tomlplusplus REQUIRED)

add_library(toptrace_scene STATIC
  scene.cpp
  body_section.cpp
  gravity_section.cpp
  initial_section.cpp
  simulation_section.cpp
  toml_reader.cpp
  units.cpp
  edit_distance.cpp
  output_path.cpp
)
target_link_libraries(toptrace_scene
  PUBLIC toptrace_physics toptrace_util
  PRIVATE tomlplusplus::tomlplusplus toptrace_warnings)
