# Replays every input the fuzzers (fuzz/, scripts/fuzz.sh) ever found and their minimised corpora
# through the real scene loader and PNG reader, in the normal build: no clang needed.
toptrace_add_test(fuzz_replay_tests SOURCES fuzz_replay_test.cpp
                  LIBS toptrace_scene toptrace_physics toptrace_media)
