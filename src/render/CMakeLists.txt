# Owned by the render layer; see ../../CMakeLists.txt.
