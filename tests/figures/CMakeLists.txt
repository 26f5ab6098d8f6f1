# Figures: the paper's figure set. `figure_set.generate` runs the real binary once into
# <build>/figure-set-test (a ctest fixture); figure_set_tests check what it wrote: the files, the
# numbers behind each figure against the paper's formulas, the page in headless Chromium.
find_package(nlohmann_json 3 REQUIRED)
set(figure_set_dir ${CMAKE_BINARY_DIR}/figure-set-test)
add_test(NAME figure_set.generate
         COMMAND sh -c "rm -rf '${figure_set_dir}' && '$<TARGET_FILE:toptrace>' figures -o '${figure_set_dir}' --quiet"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(figure_set.generate PROPERTIES FIXTURES_SETUP figure_set TIMEOUT 1200)

toptrace_add_test(figure_set_tests
  SOURCES figure_set_test.cpp figure_page_browser_test.cpp figure_set_files.cpp
          ${PROJECT_SOURCE_DIR}/tests/testing/headless_chromium.cpp
  LIBS toptrace_media_testing nlohmann_json::nlohmann_json
  PROPERTIES FIXTURES_REQUIRED figure_set)
target_compile_definitions(figure_set_tests PRIVATE
  TOPTRACE_FIGURE_SET_DIR="${figure_set_dir}" TOPTRACE_BIN="$<TARGET_FILE:toptrace>")
add_dependencies(figure_set_tests toptrace)

toptrace_add_test(figures_tests
  SOURCES scene_caption_test.cpp image_sheet_test.cpp figure_input_test.cpp trace_figure_test.cpp
          observable_figure_test.cpp figure_kinds_test.cpp title_band_test.cpp
          textbook_set_test.cpp
  LIBS toptrace_figures nlohmann_json::nlohmann_json)
