# Pipeline: a scene's stills and animations written to files — scene → trajectory → frames (viz)
# → renderer → PNG / MP4, and the motion as glTF — what `toptrace render`, the figure set and
# sweeps all run.
find_package(fmt REQUIRED)
add_library(toptrace_pipeline STATIC render_job.cpp gltf_job.cpp render_plan.cpp memory_estimate.cpp
                                     output_writers.cpp
                                     scene_axis.cpp)
target_link_libraries(toptrace_pipeline
  PUBLIC toptrace_scene toptrace_render toptrace_media toptrace_gltf toptrace_viz toptrace_options toptrace_physics toptrace_util
  PRIVATE fmt::fmt toptrace_warnings)
