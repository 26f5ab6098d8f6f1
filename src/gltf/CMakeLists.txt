# glTF: a scene's motion as a binary glTF 2.0 file — the frame content viz builds, on the unit
# meshes the renderer draws (viz/unit_meshes.hpp: no GL here), and R(t) as an animation — written by tinygltf (Debian's
# libtinygltf-dev, a shared library). tinygltf stays in this layer's .cpp files and document.hpp.
find_package(glm REQUIRED)
find_package(fmt REQUIRED)
find_package(TinyGLTF REQUIRED)
add_library(toptrace_gltf STATIC
  rotation_keys.cpp
  frame_parts.cpp
  document.cpp
  frame_nodes.cpp
  motion_glb.cpp
)
target_link_libraries(toptrace_gltf
  PUBLIC toptrace_options toptrace_util glm::glm
  PRIVATE toptrace_viz toptrace_physics TinyGLTF::TinyGLTF Eigen3::Eigen fmt::fmt
          toptrace_warnings)
