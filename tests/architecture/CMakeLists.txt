# Architecture: the layering drawn in docs/style.md, checked on the sources and the CMake files.
toptrace_add_test(architecture_tests SOURCES layering_test.cpp LIBS toptrace_util)
# The unity-build rule (docs/style.md, "Unity builds"): no file-local name defined twice in a
# target, checked on the compile database of this build folder, unity or not.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME Architecture.NoFileLocalNameTwiceInATarget
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_unity_names.py ${CMAKE_BINARY_DIR})
