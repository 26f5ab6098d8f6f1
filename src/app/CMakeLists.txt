# App: the `toptrace` command line (CLI11). Commands live in toptrace_app so tests can link them;
# main.cpp only registers them. A new command: add_<name>_command(CLI::App&) in <name>_command.cpp,
# listed here and called from main.cpp.
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(toptrace_app STATIC
  cli.cpp
  check_command.cpp
  simulate_command.cpp
  sample_writer.cpp
  table1_command.cpp
  hash_command.cpp
  hash_library_command.cpp
  render_command.cpp
  figures_command.cpp
  sweep_command.cpp
)
target_link_libraries(toptrace_app
  PUBLIC toptrace_sweep toptrace_figures toptrace_pipeline toptrace_scene toptrace_physics toptrace_render toptrace_viz toptrace_media toptrace_options toptrace_util CLI11::CLI11
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json toptrace_warnings)

add_executable(toptrace main.cpp)
target_link_libraries(toptrace PRIVATE toptrace_app toptrace_warnings)
set_target_properties(toptrace PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
