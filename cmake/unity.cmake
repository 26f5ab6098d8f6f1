# TOPTRACE_UNITY_BUILD=ON: every target of ours compiles its .cpp files in batches (CMake's
# UNITY_BUILD), so the headers they share (CLI11, nlohmann/json, Eigen, fmt, <filesystem>, gtest)
# are parsed once a batch instead of once a file (docs/performance.md, "Build time"). Off by
# default so that an edit rebuilds one file; scripts/build.sh, test.sh and sanitize.sh (and so CI)
# turn it on. A batch is one translation unit: a name in an anonymous namespace, a `static`
# function or a `using namespace` at namespace scope in one .cpp is seen by the files after it in
# its batch, so no two .cpp files of a target may define the same such name (docs/style.md,
# "Unity builds"; checked by the test Architecture.NoFileLocalNameTwiceInATarget).
option(TOPTRACE_UNITY_BUILD "Compile each target's sources in batches (CMake UNITY_BUILD)" OFF)
set(TOPTRACE_UNITY_BATCH_SIZE 0 CACHE STRING
    "Files per unity batch (0: a target's files in one batch); used with TOPTRACE_UNITY_BUILD")
if(TOPTRACE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE ${TOPTRACE_UNITY_BATCH_SIZE})
  message(STATUS "toptrace: unity build, batches of ${TOPTRACE_UNITY_BATCH_SIZE} files (0: whole targets)")
endif()
