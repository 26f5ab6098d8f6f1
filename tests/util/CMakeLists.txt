# Util: progress reporting and the interrupt flag.
toptrace_add_test(util_tests SOURCES progress_test.cpp interrupt_test.cpp confined_dir_test.cpp LIBS toptrace_util)
