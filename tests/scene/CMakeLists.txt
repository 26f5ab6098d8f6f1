# Scene: every key read, every refusal located, every shipped scene loads.
toptrace_add_test(scene_tests
  SOURCES
    units_test.cpp
    edit_distance_test.cpp
    output_path_test.cpp
    scene_accept_test.cpp
    scene_refuse_test.cpp
    shipped_scenes_test.cpp
    render_accept_test.cpp
    render_refuse_test.cpp
    scene_variant_test.cpp
    sweep_file_test.cpp
    scene_physics_limits_test.cpp
    euler_start_test.cpp
    figure_set_file_test.cpp
  LIBS toptrace_scene)
