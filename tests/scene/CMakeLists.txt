toptrace_add_test(scene_tests
  SOURCES
    test_units.cpp
    test_edit_distance.cpp
    test_output_path.cpp
    test_scene_accept.cpp
    test_scene_refuse.cpp
    test_shipped_scenes.cpp
    test_render_accept.cpp
    test_render_refuse.cpp
    test_scene_physics_limits.cpp
  LIBS toptrace_scene)
