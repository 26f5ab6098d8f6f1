# Render-layer tests (viz and render). The helper renders one still per process, for the
# determinism test and for looking at pictures.
add_executable(render_still render_still.cpp)
target_link_libraries(render_still PRIVATE toptrace_render toptrace_warnings)
