# The git commit toptrace is built from, for `toptrace --version`: run at every build
# (cmake -P, from the toptrace_build_commit target) so that a build after a new commit names it.
# Writes OUTPUT only when its text changes, so that an unchanged commit recompiles nothing.
#   -DSOURCE_DIR=... -DOUTPUT=.../build_commit.hpp [-DCOMMIT=...]
# COMMIT (the cache variable TOPTRACE_GIT_COMMIT) names it where there is no git checkout, e.g.
# a packager's source tarball; else it is "unknown" there.
set(commit "${COMMIT}")
set(modified "false")
if(NOT commit)
  set(commit "unknown")
  find_program(GIT git)
  if(GIT AND EXISTS "${SOURCE_DIR}/.git")
    execute_process(COMMAND "${GIT}" -C "${SOURCE_DIR}" rev-parse --short=12 HEAD
                    OUTPUT_VARIABLE head RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE
                    ERROR_QUIET)
    if(rc EQUAL 0 AND head)
      set(commit "${head}")
      # Tracked files that differ from the commit: the build is not exactly that commit.
      execute_process(COMMAND "${GIT}" -C "${SOURCE_DIR}" --no-optional-locks status
                              --porcelain --untracked-files=no
                      OUTPUT_VARIABLE changes RESULT_VARIABLE rc ERROR_QUIET)
      if(rc EQUAL 0 AND NOT changes STREQUAL "")
        set(modified "true")
      endif()
    endif()
  endif()
endif()
set(text "#pragma once
// Generated at build time by cmake/build_commit.cmake: the commit of this build.
namespace toptrace {
inline constexpr const char* kBuildCommit = \"${commit}\";
inline constexpr bool kBuildModified = ${modified};  // tracked files differed from the commit
}  // namespace toptrace
")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUTPUT}" "${text}")
endif()
