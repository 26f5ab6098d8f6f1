# valgrind memcheck on a short render through the built `toptrace` (tests/valgrind/README in
# docs/robustness.md). Not in a sanitizer build: ASan and valgrind cannot run together.
if(TOPTRACE_SANITIZE)
  return()
endif()

# See hwy_timer_shim.cpp: lets valgrind start a program that loads libhwy on a CPU without RDTSCP.
add_library(valgrind_hwy_shim SHARED hwy_timer_shim.cpp)

toptrace_add_test(valgrind_tests SOURCES valgrind_render_test.cpp LIBS toptrace_media_testing)
target_compile_definitions(valgrind_tests PRIVATE TOPTRACE_BIN="$<TARGET_FILE:toptrace>"
                           TOPTRACE_HWY_SHIM="$<TARGET_FILE:valgrind_hwy_shim>")
add_dependencies(valgrind_tests toptrace valgrind_hwy_shim)
