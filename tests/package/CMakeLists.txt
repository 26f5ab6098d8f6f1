# Install and package (shell tests, tests/package/*.sh): the install tree run from outside the
# repository, the man page and the bash completion made from --help, and, as root, the .deb
# built, installed with apt-get, run and removed. A test that skips exits 77 and says why.
set(dir ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME Install.TreeRunsFromAnywhere
  COMMAND bash ${dir}/install_tree_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${PROJECT_VERSION} ${CMAKE_INSTALL_BINDIR} ${TOPTRACE_DRAW_MODULE_DIR}
          ${TOPTRACE_DATA_DIR} ${CMAKE_INSTALL_MANDIR} ${CMAKE_INSTALL_DOCDIR})
add_test(NAME Install.ManPageHasEveryCommandAndFlag
  COMMAND bash ${dir}/man_page_test.sh $<TARGET_FILE:toptrace> ${CMAKE_BINARY_DIR}/help/toptrace.1)
add_test(NAME Install.CompletionOffersCommandsFlagsValuesAndFiles
  COMMAND bash ${dir}/completion_test.sh $<TARGET_FILE:toptrace> ${CMAKE_BINARY_DIR}/help/toptrace.bash)
set(tests Install.TreeRunsFromAnywhere Install.ManPageHasEveryCommandAndFlag
    Install.CompletionOffersCommandsFlagsValuesAndFiles)
# A sanitized build makes no package of its own: the test runs in the normal build (CI's first pass).
if(NOT TOPTRACE_SANITIZE)
  add_test(NAME Package.DebInstallsRunsAndRemoves
    COMMAND bash ${dir}/deb_package_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_VERSION}
            $<BOOL:${TOPTRACE_BUILD_PYTHON}>)
  set_tests_properties(Package.DebInstallsRunsAndRemoves PROPERTIES TIMEOUT 1800)
  list(APPEND tests Package.DebInstallsRunsAndRemoves)
endif()
set_tests_properties(${tests} PROPERTIES SKIP_RETURN_CODE 77)
