# Viz: from a state and a trace to an abstract frame (decoration list, camera). GLM only, no GL.
find_package(glm REQUIRED)
find_package(fmt REQUIRED)
add_library(toptrace_viz STATIC
  camera.cpp
  shape_transforms.cpp
  sphere_grid.cpp
  build_frame.cpp
  build_frame_state.cpp
  trajectory_trace.cpp
  text_box.cpp
  hud.cpp
  image_scale.cpp
  shutter.cpp
  traced_axis.cpp
  unit_meshes.cpp
  inset_chart.cpp
  animation_frames.cpp
  side_by_side.cpp
)
# Physics for the State/Trajectory adapters, the HUD's observables, the inset chart's data and the
# animation's frames; Eigen stays in those .cpp files. Nothing here draws: a frame is a
# description (frame_scene.hpp), the renderer draws it (tests/architecture enforces both).
target_link_libraries(toptrace_viz PUBLIC toptrace_options toptrace_util glm::glm PRIVATE toptrace_physics Eigen3::Eigen fmt::fmt toptrace_warnings)
