# Sweep: shards of a sweep's jobs (flags and Slurm array variables), jobs run in-process against
# a lone render of the same scene and against (an16, an19), resume, and the merge.
find_package(nlohmann_json 3 REQUIRED)
toptrace_add_test(sweep_tests
  SOURCES shard_test.cpp sweep_run_test.cpp
  LIBS toptrace_sweep toptrace_regression toptrace_media_testing nlohmann_json::nlohmann_json)
