# App: the `toptrace` command line (CLI11). A command is <name>_command.hpp (its flags and help,
# as data: command_spec.hpp), <name>_command.cpp (its work) and one entry in commands.hpp, the
# list both parts below make their subcommands from (command_cli.hpp; docs/adding-a-command.md):
#  - toptrace_app_core: the root of the command line, and the work of the commands that draw
#    nothing (check, simulate, table1): the `toptrace` executable links only this, the layers
#    below it that draw nothing, fmt and CLI11;
#  - toptrace_app: the work of the drawing commands (render, figures, sweep, merge, hash: GL,
#    Cairo, PLplot, libav, OpenSSL), linked into the module toptrace-draw.so, which the executable
#    dlopen()s beside itself (or from the install tree) when such a command runs.
# Tests link toptrace_app, which has both. A command's .cpp goes into the part its kRunsIn names.
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
include(GNUInstallDirs)

# The module's and the data's places in the install tree (cmake/install.cmake), relative to the
# executable's.
file(RELATIVE_PATH draw_module_reldir ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${TOPTRACE_DRAW_MODULE_DIR})
file(RELATIVE_PATH data_reldir ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${TOPTRACE_DATA_DIR})

add_library(toptrace_app_core STATIC
  cli.cpp
  check_command.cpp
  simulate_command.cpp
  sample_writer.cpp
  table1_command.cpp
  draw_module.cpp
  version_text.cpp
  data_dir.cpp
)
target_compile_definitions(toptrace_app_core PRIVATE
  TOPTRACE_DRAW_MODULE_RELDIR="${draw_module_reldir}" TOPTRACE_DATA_RELDIR="${data_reldir}")
add_dependencies(toptrace_app_core toptrace_build_commit)  # version_text.cpp: the commit
target_link_libraries(toptrace_app_core
  PUBLIC toptrace_scene toptrace_figures_text toptrace_physics toptrace_options toptrace_util CLI11::CLI11
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} toptrace_warnings)

add_library(toptrace_app STATIC
  render_command.cpp
  figures_command.cpp
  sweep_command.cpp
  merge_command.cpp
  hash_command.cpp
  hash_library_command.cpp
  library_versions.cpp
)
target_link_libraries(toptrace_app
  PUBLIC toptrace_app_core toptrace_sweep toptrace_figures toptrace_pipeline toptrace_scene toptrace_physics toptrace_render toptrace_viz toptrace_regression toptrace_media toptrace_options toptrace_util CLI11::CLI11
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json toptrace_warnings)

# toptrace-draw.so: only toptrace_draw_main is exported (the layers' symbols stay inside), and
# every symbol must resolve when it is linked, not when a user first renders.
add_library(toptrace_draw_module MODULE draw_module_main.cpp)
target_link_libraries(toptrace_draw_module PRIVATE toptrace_app toptrace_warnings)
target_link_options(toptrace_draw_module PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/draw_module.map)
set_property(TARGET toptrace_draw_module APPEND PROPERTY LINK_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/draw_module.map)
set_target_properties(toptrace_draw_module PROPERTIES
  OUTPUT_NAME toptrace-draw PREFIX "" CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

add_executable(toptrace main.cpp)
target_link_libraries(toptrace PRIVATE toptrace_app_core toptrace_warnings)
set_target_properties(toptrace PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(toptrace toptrace_draw_module)  # building toptrace builds the whole program

install(TARGETS toptrace RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS toptrace_draw_module LIBRARY DESTINATION ${TOPTRACE_DRAW_MODULE_DIR})
# The man page and the bash completion, made from the commands' --help (cmake/install.cmake).
toptrace_add_help_files(toptrace)
