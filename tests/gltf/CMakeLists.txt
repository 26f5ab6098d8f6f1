# glTF: the motion file's content, in-process — the rotation keys against the dense output, the
# meshes and colours against the renderer's and the style's, the file read back by tinygltf.
find_package(TinyGLTF REQUIRED)
toptrace_add_test(gltf_tests
  SOURCES rotation_keys_test.cpp motion_glb_test.cpp
  LIBS toptrace_gltf toptrace_scene toptrace_physics toptrace_viz TinyGLTF::TinyGLTF
       Eigen3::Eigen)
