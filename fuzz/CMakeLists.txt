# libFuzzer targets (clang only; scripts/fuzz.sh configures build-fuzz/ with clang++-14 and
# TOPTRACE_SANITIZE=fuzzer-no-link,address,undefined so every library of ours is instrumented).
# Regression inputs live in tests/fuzz/ and are replayed by tests/fuzz/ in the normal build.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TOPTRACE_BUILD_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14")
endif()

if(TARGET toptrace_scene)
  add_executable(scene_fuzz scene_fuzz.cpp)
  target_link_libraries(scene_fuzz PRIVATE toptrace_scene toptrace_physics toptrace_warnings)
  target_link_options(scene_fuzz PRIVATE -fsanitize=fuzzer)
endif()
if(TARGET toptrace_media)
  add_executable(png_fuzz png_fuzz.cpp)
  target_link_libraries(png_fuzz PRIVATE toptrace_media toptrace_warnings)
  target_link_options(png_fuzz PRIVATE -fsanitize=fuzzer)
endif()
