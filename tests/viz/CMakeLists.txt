# Viz: cameras, the decoration list of a frame, the HUD, traces and animation frames (no GL).
toptrace_add_test(viz_tests
  SOURCES camera_test.cpp build_frame_test.cpp hud_test.cpp trajectory_trace_test.cpp
          animation_frames_test.cpp teaching_frames_test.cpp traced_axis_test.cpp
  LIBS toptrace_viz toptrace_physics)
