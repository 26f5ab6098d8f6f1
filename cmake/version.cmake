# What `toptrace --version` names (src/app/version_text.cpp): the project version, configured
# once, and the git commit, found again at every build by cmake/build_commit.cmake.
configure_file(src/util/version.hpp.in ${CMAKE_BINARY_DIR}/generated/toptrace/version.hpp @ONLY)

set(TOPTRACE_GIT_COMMIT "" CACHE STRING
    "The commit --version names where the source tree is no git checkout (e.g. a tarball)")
set(_build_commit_args -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DOUTPUT=${CMAKE_BINARY_DIR}/generated/toptrace/build_commit.hpp
    -DCOMMIT=${TOPTRACE_GIT_COMMIT} -P ${PROJECT_SOURCE_DIR}/cmake/build_commit.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${_build_commit_args})  # there from the start
add_custom_target(toptrace_build_commit
  COMMAND ${CMAKE_COMMAND} ${_build_commit_args}
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/toptrace/build_commit.hpp
  COMMENT "The git commit of this build"
  VERBATIM)
