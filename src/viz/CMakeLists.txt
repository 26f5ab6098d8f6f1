# Owned by the viz layer; see ../../CMakeLists.txt.
