# End to end: simulate + render + encode of a 10 s, 60 fps animation (issue 5's speed goal).
add_executable(bench_animation bench_animation.cpp)
target_link_libraries(bench_animation PRIVATE toptrace_app toptrace_warnings)
target_compile_definitions(bench_animation PRIVATE TOPTRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
