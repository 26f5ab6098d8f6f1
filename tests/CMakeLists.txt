find_package(GTest REQUIRED)
include(GoogleTest)

# Tests mirror src/: tests/<layer>/ holds the tests of src/<layer>/, one GoogleTest binary per
# folder (<layer>_tests), each TEST a ctest test. Test files are <subject>_test.cpp, in namespace
# toptrace::<layer>; their helpers live in toptrace::<layer>::testing, and helpers every layer
# shares in tests/testing/ (toptrace::testing).

# toptrace_add_test(NAME SOURCES... LIBS ... [PROPERTIES ...]): one GoogleTest binary, each TEST
# a ctest test (PROPERTIES are added to every one of them, e.g. FIXTURES_REQUIRED).
# gtest.h costs ~2.8 s of CPU to parse in every test file: each test binary precompiles it once
# (docs/performance.md, "Build time"). Off by default under ccache, which does not cache a compile
# that uses a precompiled header unless its sloppiness allows (pch_defines,time_macros), and in a
# unity build, where a test binary is one batch that parses gtest.h once anyway (a precompile would
# only add its own step).
if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache" OR TOPTRACE_UNITY_BUILD)
  set(_pch_default OFF)
else()
  set(_pch_default ON)
endif()
option(TOPTRACE_TEST_PCH "Precompile gtest.h once per test binary" ${_pch_default})

function(toptrace_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  if(TOPTRACE_TEST_PCH)
    target_precompile_headers(${name} PRIVATE <gtest/gtest.h>)
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main toptrace_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                              ${PROJECT_SOURCE_DIR}/tests/testing)
  target_compile_definitions(${name} PRIVATE TOPTRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ${ARG_PROPERTIES})
endfunction()

# Tools the tests run through node (the glTF Validator), as the fixture gltf_validator.
add_subdirectory(tools)

# A folder is built when every layer it needs is.
set(_needs_util util)
set(_needs_options util options)
set(_needs_physics util physics)
set(_needs_viz util options physics viz)
set(_needs_scene util options physics scene)
set(_needs_render util options physics viz render)
set(_needs_media util media)
set(_needs_regression util options physics viz render media regression)
set(_needs_plot util plot)
set(_needs_gltf util options physics viz scene render gltf)
set(_needs_pipeline util options physics viz scene render media regression gltf pipeline)
set(_needs_figures util options physics viz scene render media plot gltf pipeline figures)
set(_needs_sweep util options physics viz scene render media regression gltf pipeline sweep)
set(_needs_app util options physics viz scene render media regression plot gltf pipeline figures sweep app)
set(_needs_golden util options physics viz scene render media regression plot gltf pipeline figures)
set(_needs_architecture util)
# the fuzzers' inputs replayed (scene loader, PNG reader, what is read back); valgrind runs the binary
set(_needs_fuzz util options physics viz scene render media regression gltf pipeline sweep)
set(_needs_valgrind util options physics viz scene render media regression plot gltf pipeline figures sweep app)
# the install tree, the man page, the completion and the .deb (cmake/install.cmake, package.cmake)
set(_needs_package util options physics viz scene render media regression plot gltf pipeline figures sweep app)
# the Python package (python/), through pytest
set(_needs_python ${_needs_app})
foreach(folder util options physics viz scene render media regression plot gltf figures golden pipeline
               sweep app architecture fuzz valgrind package python)
  set(_have TRUE)
  foreach(_need IN LISTS _needs_${folder})
    if(NOT _need IN_LIST TOPTRACE_LAYERS)
      set(_have FALSE)
    endif()
  endforeach()
  if(_have AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()
