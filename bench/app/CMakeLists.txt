# End to end: simulate + render + encode of a 10 s, 60 fps animation (issue 5's speed goal).
add_executable(bench_animation bench_animation.cpp)
target_link_libraries(bench_animation PRIVATE toptrace_app toptrace_warnings)
target_compile_definitions(bench_animation PRIVATE TOPTRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Stage by stage at one size, as JSON for bench/run (docs/performance.md).
find_package(nlohmann_json REQUIRED)
add_executable(bench_stages bench_stages.cpp)
target_link_libraries(bench_stages PRIVATE toptrace_app nlohmann_json::nlohmann_json toptrace_warnings)
target_compile_definitions(bench_stages PRIVATE TOPTRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Issue 11's teaching features per 720p frame: shutter, inset chart, side by side.
add_executable(bench_teaching bench_teaching.cpp)
target_link_libraries(bench_teaching PRIVATE toptrace_render toptrace_viz toptrace_scene toptrace_physics toptrace_warnings)
target_compile_definitions(bench_teaching PRIVATE TOPTRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
