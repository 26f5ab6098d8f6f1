# Options: the one definition of each limit and name list, and the validators both scene files
# and flags pass.
toptrace_add_test(options_tests SOURCES checks_test.cpp names_test.cpp animation_options_test.cpp
                  byte_size_test.cpp image_size_test.cpp
                  LIBS toptrace_options)
