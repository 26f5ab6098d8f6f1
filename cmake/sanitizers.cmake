# TOPTRACE_SANITIZE=address,undefined (any -fsanitize= list): every target of ours is compiled and
# linked with the sanitizers through toptrace_sanitize, which toptrace_warnings links, so nothing
# of ours escapes them. UB is fatal (-fno-sanitize-recover=all) so ctest sees a failure, not a
# line in a log. Run-time defaults (leak detection, the leak suppressions of third-party
# libraries, stack traces) are compiled into every program by sanitizer_defaults.cpp; the
# ASAN_OPTIONS/LSAN_OPTIONS/UBSAN_OPTIONS environment variables still override them.
set(TOPTRACE_SANITIZE "" CACHE STRING "Sanitizers for every target of ours, e.g. address,undefined")

add_library(toptrace_sanitize INTERFACE)
if(TOPTRACE_SANITIZE)
  target_compile_options(toptrace_sanitize INTERFACE -fsanitize=${TOPTRACE_SANITIZE}
                         -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(toptrace_sanitize INTERFACE -fsanitize=${TOPTRACE_SANITIZE})
  # GCC's flow analysis misreads sanitizer-instrumented code: at -O1 with -fsanitize=address it
  # reports libstdc++'s own std::regex and std::function as "may be used uninitialized" (GCC
  # bug 105562 and relatives). The normal build keeps the warning, as an error in CI.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(toptrace_sanitize INTERFACE -Wno-maybe-uninitialized)
  endif()
  # The defaults as one object file of their own, linked into every target: never part of a
  # unity batch, where a static library's batch would carry a second copy into the link beside
  # the program's (multiple definition of __asan_default_options); as a lone archive member
  # it is pulled by nothing once the program defines the symbols.
  add_library(toptrace_sanitizer_defaults OBJECT
              ${PROJECT_SOURCE_DIR}/tests/sanitizers/sanitizer_defaults.cpp)
  set_target_properties(toptrace_sanitizer_defaults PROPERTIES UNITY_BUILD OFF
                        POSITION_INDEPENDENT_CODE ON)
  target_compile_definitions(toptrace_sanitizer_defaults PRIVATE
    TOPTRACE_LSAN_SUPPRESSIONS="${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp")
  target_sources(toptrace_sanitize INTERFACE $<TARGET_OBJECTS:toptrace_sanitizer_defaults>)
  message(STATUS "toptrace: sanitizers ${TOPTRACE_SANITIZE}")
endif()
target_link_libraries(toptrace_warnings INTERFACE toptrace_sanitize)
