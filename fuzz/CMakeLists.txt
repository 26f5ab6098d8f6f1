# libFuzzer targets (clang only; scripts/fuzz.sh configures build-fuzz/ with clang++-14 and
# TOPTRACE_SANITIZE=fuzzer-no-link,address,undefined so every library of ours is instrumented).
# Regression inputs live in tests/fuzz/ and are replayed by tests/fuzz/ in the normal build.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TOPTRACE_BUILD_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14")
endif()

function(toptrace_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

if(TARGET toptrace_scene)
  toptrace_fuzz_target(scene_fuzz scene_fuzz.cpp)
  target_link_libraries(scene_fuzz PRIVATE toptrace_scene toptrace_physics toptrace_warnings)
  # The sweep file, its jobs' scenes the small top of tests/sweep/data/.
  toptrace_fuzz_target(sweep_fuzz sweep_fuzz.cpp)
  target_link_libraries(sweep_fuzz PRIVATE toptrace_scene toptrace_physics toptrace_warnings)
  target_compile_definitions(sweep_fuzz PRIVATE
                             TOPTRACE_FUZZ_SWEEP_DIR="${PROJECT_SOURCE_DIR}/tests/sweep/data")
  # A job's result.json: its reader alone (the sweep layer needs the drawing layers).
  find_package(fmt REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  toptrace_fuzz_target(result_fuzz result_fuzz.cpp ${PROJECT_SOURCE_DIR}/src/sweep/job_result.cpp)
  target_link_libraries(result_fuzz PRIVATE toptrace_scene toptrace_physics toptrace_util fmt::fmt
                        nlohmann_json::nlohmann_json toptrace_warnings)
  # figures.toml, and one scene of a figure set read as `check` and `figures` read it: the figures
  # layer's reader of it alone (figure_input.cpp, scene_caption.cpp; the layer's drawers need GL).
  toptrace_fuzz_target(figures_toml_fuzz figures_toml_fuzz.cpp)
  target_link_libraries(figures_toml_fuzz PRIVATE toptrace_scene toptrace_warnings)
  toptrace_fuzz_target(figure_scene_fuzz figure_scene_fuzz.cpp
                       ${PROJECT_SOURCE_DIR}/src/figures/figure_input.cpp
                       ${PROJECT_SOURCE_DIR}/src/figures/scene_caption.cpp)
  target_link_libraries(figure_scene_fuzz PRIVATE toptrace_scene toptrace_physics toptrace_util
                        toptrace_warnings)
endif()
if(TARGET toptrace_media)
  toptrace_fuzz_target(png_fuzz png_fuzz.cpp)
  target_link_libraries(png_fuzz PRIVATE toptrace_media toptrace_warnings)
  toptrace_fuzz_target(segment_tag_fuzz segment_tag_fuzz.cpp)
  target_link_libraries(segment_tag_fuzz PRIVATE toptrace_media toptrace_warnings)
endif()
if(TARGET toptrace_plot)
  # A plot's axis ranges and ticks: the plot layer, PLplot and Cairo (its text measure).
  toptrace_fuzz_target(plot_ticks_fuzz plot_ticks_fuzz.cpp)
  target_link_libraries(plot_ticks_fuzz PRIVATE toptrace_plot toptrace_warnings)
endif()
if(TARGET toptrace_regression)
  toptrace_fuzz_target(library_fuzz library_fuzz.cpp)
  target_link_libraries(library_fuzz PRIVATE toptrace_regression toptrace_warnings)
endif()
