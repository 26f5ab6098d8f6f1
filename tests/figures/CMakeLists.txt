# Figures: the paper's figure set. `figure_set.generate` runs the real binary once into
# <build>/figure-set-test (a ctest fixture); figure_set_tests check what it wrote: the files, the
# numbers behind each figure against the paper's formulas, the page in headless Chromium.
find_package(nlohmann_json 3 REQUIRED)
set(figure_set_dir ${CMAKE_BINARY_DIR}/figure-set-test)
add_test(NAME figure_set.generate
         COMMAND sh -c "rm -rf '${figure_set_dir}' && '$<TARGET_FILE:toptrace>' figures -o '${figure_set_dir}' --quiet"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# The set's glTF files are validated too: the fixture that writes it needs the validator's.
# normal_pass_only: scripts/sanitize.sh does not run the full-size figure set again (its code runs
# under the sanitizers in the golden and app tests; CI's first pass has just run it).
set_tests_properties(figure_set.generate PROPERTIES FIXTURES_SETUP figure_set TIMEOUT 1200
                     FIXTURES_REQUIRED gltf_validator LABELS normal_pass_only)

find_package(TinyGLTF REQUIRED)  # motion_viewer_test.cpp reads the .glb back
find_package(OpenSSL REQUIRED)  # base64 of the 3D models and of the views' pictures
toptrace_add_test(figure_set_tests
  SOURCES figure_set_test.cpp figure_page_browser_test.cpp figure_viewer_browser_test.cpp
          figure_set_files.cpp ${PROJECT_SOURCE_DIR}/tests/testing/headless_chromium.cpp
          ${PROJECT_SOURCE_DIR}/tests/testing/gltf_validator.cpp
  LIBS toptrace_media_testing toptrace_scene nlohmann_json::nlohmann_json OpenSSL::Crypto
       Eigen3::Eigen
  PROPERTIES FIXTURES_REQUIRED figure_set LABELS normal_pass_only)
target_compile_definitions(figure_set_tests PRIVATE
  TOPTRACE_FIGURE_SET_DIR="${figure_set_dir}" TOPTRACE_BIN="$<TARGET_FILE:toptrace>"
  TOPTRACE_BINARY_DIR="${CMAKE_BINARY_DIR}" TOPTRACE_TEST_TOOLS_DIR="${TOPTRACE_TEST_TOOLS_DIR}")
add_dependencies(figure_set_tests toptrace)

toptrace_add_test(figures_tests
  SOURCES scene_caption_test.cpp image_sheet_test.cpp figure_input_test.cpp trace_figure_test.cpp
          observable_figure_test.cpp figure_kinds_test.cpp title_band_test.cpp
          textbook_set_test.cpp motion_viewer_test.cpp set_folder_test.cpp figure_texts_test.cpp
          plot_keys_test.cpp vector_3d_test.cpp
  LIBS toptrace_figures nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF Eigen3::Eigen)
