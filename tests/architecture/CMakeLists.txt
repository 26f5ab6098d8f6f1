# Architecture: the layering drawn in DESIGN.md, checked on the sources and the CMake files.
toptrace_add_test(architecture_tests SOURCES layering_test.cpp LIBS toptrace_util)
