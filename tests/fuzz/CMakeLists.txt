# Replays every input the fuzzers (fuzz/, scripts/fuzz.sh) ever found and their minimised corpora
# through the real readers (scene loader, PNG reader, hash library, result.json, sweep file,
# segment tag, figures.toml, a figure set's scene), in the normal build: no clang needed.
toptrace_add_test(fuzz_replay_tests SOURCES fuzz_replay_test.cpp
                  LIBS toptrace_figures toptrace_sweep toptrace_scene toptrace_physics toptrace_regression toptrace_media)
