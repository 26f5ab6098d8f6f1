# Render: pixels of real GL frames. The helper renders one still per process, for the
# determinism test and for looking at pictures.
add_executable(render_still render_still.cpp)
target_include_directories(render_still PRIVATE ${PROJECT_SOURCE_DIR}/tests/testing)
target_link_libraries(render_still PRIVATE toptrace_render toptrace_physics toptrace_warnings)

toptrace_add_test(render_tests
  SOURCES line_packing_test.cpp screen_rects_test.cpp render_content_test.cpp render_backends_test.cpp
          render_trajectory_test.cpp render_hud_test.cpp render_tiles_test.cpp gl_info_test.cpp
          render_shutter_test.cpp sector_blur_test.cpp render_chart_test.cpp
  LIBS toptrace_render toptrace_physics)
target_compile_definitions(render_tests PRIVATE RENDER_STILL_PATH="$<TARGET_FILE:render_still>")
add_dependencies(render_tests render_still)
