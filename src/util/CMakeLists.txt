find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)  # parallel.cpp
add_library(toptrace_util STATIC error.cpp atomic_file.cpp confined_dir.cpp relative_path.cpp
            same_file.cpp json_input.cpp input_file.cpp markup.cpp markup_html.cpp file_record.cpp progress.cpp interrupt.cpp html.cpp
            html_page.cpp parallel.cpp trim.cpp available_memory.cpp huge_pages.cpp)
target_include_directories(toptrace_util PUBLIC ${PROJECT_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(toptrace_util PUBLIC toptrace_warnings nlohmann_json::nlohmann_json
                      PRIVATE Threads::Threads)
