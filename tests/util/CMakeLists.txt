find_package(nlohmann_json 3 REQUIRED)
# Util: progress reporting, the interrupt flag, confined output folders, the memory available,
# huge-page pixel buffers, the thread pool, the HTML page skeleton, trimming.
toptrace_add_test(util_tests SOURCES progress_test.cpp interrupt_test.cpp confined_dir_test.cpp
                  read_back_test.cpp available_memory_test.cpp huge_pages_test.cpp
                  parallel_test.cpp html_page_test.cpp trim_test.cpp input_file_test.cpp
                  LIBS toptrace_util nlohmann_json::nlohmann_json)
