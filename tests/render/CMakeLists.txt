# Render-layer tests (viz and render). The helper renders one still per process, for the
# determinism test and for looking at pictures.
add_executable(render_still render_still.cpp)
target_link_libraries(render_still PRIVATE toptrace_render toptrace_physics toptrace_warnings)

toptrace_add_test(viz_test
  SOURCES viz_camera_test.cpp viz_frame_test.cpp viz_trajectory_test.cpp viz_hud_test.cpp
  LIBS toptrace_viz toptrace_physics)
target_include_directories(viz_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

toptrace_add_test(render_test
  SOURCES line_packing_test.cpp screen_rects_test.cpp render_content_test.cpp render_backends_test.cpp
          render_trajectory_test.cpp render_hud_test.cpp render_tiles_test.cpp
  LIBS toptrace_render toptrace_physics)
target_include_directories(render_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(render_test PRIVATE RENDER_STILL_PATH="$<TARGET_FILE:render_still>")
add_dependencies(render_test render_still)
