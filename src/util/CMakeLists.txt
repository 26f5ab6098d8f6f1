add_library(toptrace_util STATIC error.cpp atomic_file.cpp confined_dir.cpp progress.cpp interrupt.cpp html.cpp available_memory.cpp
            huge_pages.cpp)
target_include_directories(toptrace_util PUBLIC ${PROJECT_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(toptrace_util PUBLIC toptrace_warnings)
