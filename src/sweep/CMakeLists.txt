# Sweep: the jobs of a sweep file (scene/sweep_file.hpp), shards of them (Slurm job arrays), and
# the merge of their folders. No GL of its own: each job runs the render and simulate paths a
# single scene uses (pipeline, physics), so a job and a lone `toptrace render` write the same.
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_library(toptrace_sweep STATIC shard.cpp job_result.cpp sweep_run.cpp sweep_merge.cpp)
target_link_libraries(toptrace_sweep
  PUBLIC toptrace_pipeline toptrace_scene toptrace_media toptrace_physics toptrace_options toptrace_util
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json toptrace_warnings)
