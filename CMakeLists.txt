cmake_minimum_required(VERSION 3.25)
project(toptrace VERSION 0.1.0 DESCRIPTION "Heavy top with a fixed point: simulation and headless rendering"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(TOPTRACE_WERROR "Treat warnings as errors (on in CI)" OFF)
option(TOPTRACE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TOPTRACE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(TOPTRACE_BUILD_PYTHON "Build the Python package toptrace (pybind11; python/, docs/python.md)" OFF)
option(TOPTRACE_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang; scripts/fuzz.sh)" OFF)

# Every target of ours links this for one set of warnings.
add_library(toptrace_warnings INTERFACE)
target_compile_options(toptrace_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${TOPTRACE_WERROR}>:-Werror>)
include(cmake/sanitizers.cmake)  # TOPTRACE_SANITIZE=address,undefined
include(cmake/unity.cmake)  # TOPTRACE_UNITY_BUILD=ON: sources compiled in batches

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(PkgConfig REQUIRED)

include(cmake/version.cmake)  # the version and the git commit, for --version
include(cmake/install.cmake)  # where the program, its module, data, man page and completion go

# Every layer, in dependency order. A developer may build a subset while other layers are in
# flux, e.g. -DTOPTRACE_LAYERS="util;physics"; empty (the default) builds all, so a build folder
# made before a layer was added still builds the new one.
set(TOPTRACE_ALL_LAYERS util options physics plot viz scene render media regression gltf pipeline figures sweep app)
set(TOPTRACE_LAYERS "" CACHE STRING "Layers to build (empty: all), in dependency order")
if(NOT TOPTRACE_LAYERS)
  set(TOPTRACE_LAYERS ${TOPTRACE_ALL_LAYERS})
endif()
# The layers are linked into the `toptrace` executable and into the drawing module
# toptrace-draw.so (src/app/CMakeLists.txt), so they are compiled position-independent, and
# without semantic interposition, so that GCC inlines and calls directly within them as it does in
# an executable. Tests and benchmarks, added below, keep the default flags.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)
foreach(layer IN LISTS TOPTRACE_LAYERS)
  add_subdirectory(src/${layer})
endforeach()
unset(CMAKE_POSITION_INDEPENDENT_CODE)
set_property(DIRECTORY PROPERTY COMPILE_OPTIONS "")
if(TOPTRACE_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(TOPTRACE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TOPTRACE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(TOPTRACE_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
include(cmake/package.cmake)  # cpack -G DEB
