# Sweep: shards of a sweep's jobs (flags and Slurm array variables), jobs run in-process against
# a lone render of the same scene and against (an16, an19), resume, and the merge.
toptrace_add_test(sweep_tests
  SOURCES shard_test.cpp sweep_run_test.cpp
  LIBS toptrace_sweep toptrace_media_testing)
