toptrace_add_bench(bench_physics SOURCES bench_physics.cpp LIBS toptrace_physics)

# Work–precision as JSON, with the problem, for bench/run's comparison with SciPy (docs/performance.md).
find_package(nlohmann_json REQUIRED)
add_executable(work_precision work_precision.cpp)
target_link_libraries(work_precision PRIVATE toptrace_physics nlohmann_json::nlohmann_json toptrace_warnings)
