find_package(GTest REQUIRED)
include(GoogleTest)

# toptrace_add_test(NAME SOURCES... LIBS ...): one GoogleTest binary, each TEST a ctest test.
function(toptrace_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main toptrace_warnings)
  target_compile_definitions(${name} PRIVATE TOPTRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

foreach(layer physics scene render media app)
  if(layer IN_LIST TOPTRACE_LAYERS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
