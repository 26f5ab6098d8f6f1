# Options: plain data saying how to draw and write (view, render, animation), with the one
# definition of every name list and limit, and the validators scene files and flags both pass.
# No GL, no Cairo, no toml++: the scene reader, viz and the renderer all see it.
find_package(glm REQUIRED)
add_library(toptrace_options STATIC
  animation_options.cpp
  checks.cpp
  names.cpp
  part.cpp
  image_size.cpp
  byte_size.cpp
)
target_link_libraries(toptrace_options PUBLIC toptrace_util glm::glm PRIVATE toptrace_warnings)
