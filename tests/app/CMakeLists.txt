# App: the `toptrace` commands, run as a subprocess (exit codes, output formats, the samples
# against an independent integration of (hb8, hb9)) and in-process (render jobs, hash command).
find_package(nlohmann_json 3 REQUIRED)
toptrace_add_test(app_tests
  SOURCES
    cli_test.cpp
    simulate_output_test.cpp
    simulate_independent_test.cpp
    sample_writer_test.cpp
    render_command_test.cpp
    hash_command_test.cpp
    figures_command_test.cpp
    figures_folder_safety_test.cpp
    hash_library_command_test.cpp
    sweep_command_test.cpp
    sweep_slurm_test.cpp
    startup_test.cpp
    local_slurm.cpp
    faults_test.cpp
    segment_command_test.cpp
    output_confinement_test.cpp
    output_kinds_test.cpp
    write_faults_test.cpp
    read_back_test.cpp
    memory_limit_test.cpp
    command_registry_test.cpp
    unreachable_path_test.cpp
    bounded_work_test.cpp
    input_files_test.cpp
    subprocess.cpp
    ${PROJECT_SOURCE_DIR}/tests/testing/headless_chromium.cpp
  LIBS toptrace_app toptrace_golden toptrace_util toptrace_media_testing Eigen3::Eigen
       nlohmann_json::nlohmann_json)
# Fails the n-th write under a folder, for write_faults_test.cpp (LD_PRELOAD; built without the
# sanitizers, like every library a preload shim loads beside).
add_library(toptrace_write_fault_shim SHARED write_fault_shim.cpp)
target_link_libraries(toptrace_write_fault_shim PRIVATE ${CMAKE_DL_LIBS})
target_compile_options(toptrace_write_fault_shim PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(app_tests PRIVATE TOPTRACE_BIN="$<TARGET_FILE:toptrace>"
  TOPTRACE_BINARY_DIR="${CMAKE_BINARY_DIR}" CMAKE_COMMAND="${CMAKE_COMMAND}"
  WRITE_FAULT_SHIM="$<TARGET_FILE:toptrace_write_fault_shim>")
add_dependencies(app_tests toptrace toptrace_draw_module toptrace_write_fault_shim
  toptrace_help_files)  # command_registry_test.cpp reads the man page and the completion
if(TOPTRACE_SANITIZE)
  target_compile_definitions(app_tests PRIVATE TOPTRACE_SANITIZED=1)
endif()

# glTF files through the binary, checked by the Khronos glTF Validator (the fixture
# gltf_validator, tests/tools) and read back by tinygltf.
find_package(TinyGLTF REQUIRED)
toptrace_add_test(gltf_command_tests
  SOURCES gltf_command_test.cpp subprocess.cpp ${PROJECT_SOURCE_DIR}/tests/testing/gltf_validator.cpp
  LIBS toptrace_util TinyGLTF::TinyGLTF Eigen3::Eigen nlohmann_json::nlohmann_json
  PROPERTIES FIXTURES_REQUIRED gltf_validator)
target_compile_definitions(gltf_command_tests PRIVATE TOPTRACE_BIN="$<TARGET_FILE:toptrace>"
  TOPTRACE_TEST_TOOLS_DIR="${TOPTRACE_TEST_TOOLS_DIR}")
add_dependencies(gltf_command_tests toptrace toptrace_draw_module)
