# Golden images (README "Golden images"): every scene's pictures against tests/golden/golden.json.
# golden_update is the only program that writes tests/golden/ (scripts/update-golden.sh runs it).
find_package(fmt REQUIRED)

add_library(toptrace_golden STATIC
  golden_library.cpp
  golden_entries.cpp
  golden_render.cpp
  golden_check.cpp
  failure_report.cpp
  golden_reconcile.cpp
  ${PROJECT_SOURCE_DIR}/tests/app/mini_json.cpp  # the strict JSON reader the app tests use
)
target_include_directories(toptrace_golden
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${PROJECT_SOURCE_DIR}/tests/app)
target_link_libraries(toptrace_golden
  PUBLIC toptrace_app toptrace_scene toptrace_physics toptrace_viz toptrace_render toptrace_media toptrace_util fmt::fmt
  PRIVATE toptrace_warnings)
target_compile_definitions(toptrace_golden PUBLIC TOPTRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

toptrace_add_test(golden_tests SOURCES golden_test.cpp LIBS toptrace_golden)
target_compile_definitions(golden_tests PRIVATE
  TOPTRACE_GOLDEN_FAILURES="${CMAKE_BINARY_DIR}/golden-failures")

toptrace_add_test(golden_sensitivity_tests SOURCES golden_sensitivity_test.cpp
                  LIBS toptrace_golden toptrace_media_testing)

add_executable(golden_update golden_update.cpp)
target_link_libraries(golden_update PRIVATE toptrace_golden toptrace_warnings)

toptrace_add_test(golden_library_tests SOURCES golden_library_test.cpp
                  LIBS toptrace_golden toptrace_media_testing)

# Golden renders are the app's pictures (same pixels as app::SceneRenderer writes).
toptrace_add_test(golden_matches_app_tests SOURCES golden_matches_app_test.cpp
                  LIBS toptrace_golden toptrace_media_testing)
