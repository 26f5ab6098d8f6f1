# Plot tests: pixels where the data→pixel mapping says, files that are what they claim, bytes
# that repeat across runs, processes and threads.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(Threads REQUIRED)

add_library(toptrace_plot_samples STATIC sample_figures.cpp)
target_include_directories(toptrace_plot_samples PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(toptrace_plot_samples PUBLIC toptrace_plot toptrace_warnings)

# Not a test: writes the sample figures to look at (build/tests/plot/plot_demo OUTDIR).
add_executable(plot_demo plot_demo.cpp)
target_link_libraries(plot_demo PRIVATE toptrace_plot_samples PkgConfig::CAIRO toptrace_warnings)

toptrace_add_test(plot_tests
  SOURCES markup_test.cpp tick_format_test.cpp ranges_test.cpp render_pixels_test.cpp
          layout_test.cpp reveal_test.cpp output_files_test.cpp reproducible_test.cpp
          readme_example_test.cpp legend_free_test.cpp
  LIBS toptrace_plot_samples PkgConfig::CAIRO Threads::Threads)
# Runs plot_demo twice: the bytes must not depend on the process.
target_compile_definitions(plot_tests PRIVATE TOPTRACE_PLOT_DEMO="$<TARGET_FILE:plot_demo>")
add_dependencies(plot_tests plot_demo)
