# Viz: from a state and a trace to an abstract frame (decoration list, camera). GLM only, no GL.
find_package(glm REQUIRED)
add_library(toptrace_viz STATIC
  camera.cpp
  placement.cpp
  sphere_grid.cpp
  build_frame.cpp
  build_frame_state.cpp
  trajectory_trace.cpp
  hud.cpp
)
# Physics only for the State/Trajectory adapters (build_frame_state.cpp, trajectory_trace.cpp).
target_link_libraries(toptrace_viz PUBLIC toptrace_util glm::glm PRIVATE toptrace_physics Eigen3::Eigen)
