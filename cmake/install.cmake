# The install tree, `cmake --install build --prefix P` (and the .deb, cmake/package.cmake):
#   P/bin/toptrace                               the program
#   P/lib/toptrace/toptrace-draw.so              its drawing module (src/app/CMakeLists.txt)
#   P/share/toptrace/scenes/, scenes/paper/      the example scenes and the paper's figure set's,
#                                                which the installed `toptrace figures` reads
#   P/share/toptrace/sweeps/                     the example sweep file
#   P/share/man/man1/toptrace.1.gz               toptrace(1), made from the commands' --help
#   P/share/bash-completion/completions/toptrace the bash completion, made from the same
#   P/share/doc/toptrace/                        README, docs/*.md, copyright, changelog
# The program finds its module and its scenes relative to its own place (data_dir.hpp), so the
# tree may be moved whole.
include(GNUInstallDirs)
set(TOPTRACE_DRAW_MODULE_DIR ${CMAKE_INSTALL_LIBDIR}/toptrace)
set(TOPTRACE_DATA_DIR ${CMAKE_INSTALL_DATADIR}/toptrace)

install(DIRECTORY scenes/ DESTINATION ${TOPTRACE_DATA_DIR}/scenes FILES_MATCHING PATTERN "*.toml")
install(FILES sweeps/awakened_spins.toml DESTINATION ${TOPTRACE_DATA_DIR}/sweeps)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

# toptrace_add_help_files(EXE_TARGET): toptrace(1) and the bash completion, made by
# cmake/help_files.sh from EXE_TARGET's --help whenever it is rebuilt (help2man; without it,
# configure says so and there is no man page), and the target `toptrace_program` that builds the
# program and both: what scripts/build.sh builds and the install rules need.
function(toptrace_add_help_files exe)
  set(out ${CMAKE_BINARY_DIR}/help)
  set(files ${out}/toptrace.bash)
  find_program(HELP2MAN help2man)
  if(HELP2MAN)
    list(APPEND files ${out}/toptrace.1 ${out}/toptrace.1.gz)
  else()
    message(WARNING "toptrace: help2man not found (apt-get install help2man): no man page")
  endif()
  add_custom_command(
    OUTPUT ${files}
    COMMAND bash ${PROJECT_SOURCE_DIR}/cmake/help_files.sh $<TARGET_FILE:${exe}> ${PROJECT_VERSION}
            ${PROJECT_SOURCE_DIR}/cmake/toptrace.h2m ${out}
    DEPENDS ${exe} ${PROJECT_SOURCE_DIR}/cmake/help_files.sh
            ${PROJECT_SOURCE_DIR}/cmake/completion.bash ${PROJECT_SOURCE_DIR}/cmake/toptrace.h2m
    COMMENT "toptrace(1) and the bash completion, from toptrace --help"
    VERBATIM)
  add_custom_target(toptrace_help_files ALL DEPENDS ${files})
  add_custom_target(toptrace_program)
  add_dependencies(toptrace_program ${exe} toptrace_help_files)
  install(FILES ${out}/toptrace.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
          RENAME toptrace)
  if(HELP2MAN)
    install(FILES ${out}/toptrace.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  endif()
endfunction()
