# Owned by the app layer; see ../../CMakeLists.txt.
