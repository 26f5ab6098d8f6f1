# Replays every input the fuzzers (fuzz/, scripts/fuzz.sh) ever found and their minimised corpora
# through the real readers (scene loader, PNG reader, hash library, result.json, sweep file,
# segment tag, a plot's ticks, figures.toml, a figure set's scene), in the normal build: no clang
# needed.
toptrace_add_test(fuzz_replay_tests SOURCES fuzz_replay_test.cpp
                  LIBS toptrace_figures toptrace_sweep toptrace_scene toptrace_physics
                       toptrace_regression toptrace_media toptrace_plot)
# The plot_ticks target's input format and checks (fuzz/plot_ticks_check.hpp), shared.
target_include_directories(fuzz_replay_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
