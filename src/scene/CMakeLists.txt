# Owned by the scene layer; see ../../CMakeLists.txt.
