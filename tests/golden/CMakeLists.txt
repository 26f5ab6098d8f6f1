# Golden images (README "Golden images"): every scene's pictures against tests/golden/golden.json.
# golden_update is the only program that writes tests/golden/ (scripts/update-golden.sh runs it).
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(toptrace_golden STATIC
  golden_library.cpp
  golden_entries.cpp
  golden_render.cpp
  golden_reconcile.cpp
)
target_include_directories(toptrace_golden PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                                  ${PROJECT_SOURCE_DIR}/tests/testing)
# Below the app: golden pictures come from the layers that make them (scene, viz, render, media),
# checked by the regression layer.
target_link_libraries(toptrace_golden
  PUBLIC toptrace_figures toptrace_pipeline toptrace_scene toptrace_physics toptrace_viz toptrace_render toptrace_regression toptrace_media toptrace_util fmt::fmt
  PRIVATE nlohmann_json::nlohmann_json toptrace_warnings)
target_compile_definitions(toptrace_golden PUBLIC TOPTRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

toptrace_add_test(golden_tests
  SOURCES golden_test.cpp golden_sensitivity_test.cpp golden_library_test.cpp
  LIBS toptrace_golden toptrace_media_testing)
target_compile_definitions(golden_tests PRIVATE
  TOPTRACE_GOLDEN_FAILURES="${CMAKE_BINARY_DIR}/golden-failures")

add_executable(golden_update golden_update.cpp)
target_link_libraries(golden_update PRIVATE toptrace_golden toptrace_warnings)
