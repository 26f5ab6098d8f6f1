# Plot benchmarks: a video inset per frame (full PLplot render vs. the layered reveal), and
# writing a two-panel figure as PNG, PDF and SVG.
toptrace_add_bench(plot_bench SOURCES plot_bench.cpp ${PROJECT_SOURCE_DIR}/tests/plot/sample_figures.cpp
                   LIBS toptrace_plot)
target_include_directories(plot_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/plot)
