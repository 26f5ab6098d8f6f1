# Runs the built `toptrace` as a subprocess: exit codes, output formats, and the samples against an
# independent integration of (hb8, hb9).
toptrace_add_test(app_tests
  SOURCES
    test_cli.cpp
    test_simulate_output.cpp
    test_simulate_independent.cpp
    test_sample_writer.cpp
    test_render_command.cpp
    test_render_job.cpp
    test_faults.cpp
    subprocess.cpp
    mini_json.cpp
  LIBS toptrace_app toptrace_util toptrace_media_testing Eigen3::Eigen)
target_compile_definitions(app_tests PRIVATE TOPTRACE_BIN="$<TARGET_FILE:toptrace>")
add_dependencies(app_tests toptrace)
