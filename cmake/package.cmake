# `cpack -G DEB` (in the build folder): toptrace_VERSION_ARCH.deb of the install tree
# (cmake/install.cmake) under /usr, whose Depends dpkg-shlibdeps finds from the ELF files, with
# a copyright file and a Debian changelog so that lintian finds no error (tests/package).
set(TOPTRACE_PACKAGE_MAINTAINER "toptrace developers <toptrace@example.org>" CACHE STRING
    "The Maintainer field of the .deb (name <address>)")

# The changelog names the version, the commit and the commit's date (or SOURCE_DATE_EPOCH).
set(_epoch "$ENV{SOURCE_DATE_EPOCH}")
set(TOPTRACE_CHANGELOG_COMMIT "${TOPTRACE_GIT_COMMIT}")
find_program(GIT git)
if(GIT AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  if(NOT _epoch)
    execute_process(COMMAND ${GIT} -C ${PROJECT_SOURCE_DIR} log -1 --format=%ct
                    OUTPUT_VARIABLE _epoch OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  endif()
  if(NOT TOPTRACE_CHANGELOG_COMMIT)
    execute_process(COMMAND ${GIT} -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD
                    OUTPUT_VARIABLE TOPTRACE_CHANGELOG_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                    ERROR_QUIET)
  endif()
endif()
if(NOT TOPTRACE_CHANGELOG_COMMIT)
  set(TOPTRACE_CHANGELOG_COMMIT "unknown")
endif()
if(_epoch)
  set(ENV{SOURCE_DATE_EPOCH} "${_epoch}")  # string(TIMESTAMP) reads it
endif()
string(TIMESTAMP TOPTRACE_CHANGELOG_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)
configure_file(cmake/debian/changelog.in ${CMAKE_BINARY_DIR}/debian/changelog @ONLY)
execute_process(COMMAND gzip -9n -c ${CMAKE_BINARY_DIR}/debian/changelog
                OUTPUT_FILE ${CMAKE_BINARY_DIR}/debian/changelog.gz)
install(FILES cmake/debian/copyright ${CMAKE_BINARY_DIR}/debian/changelog.gz
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME toptrace)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "the toptrace developers")
set(CPACK_PACKAGE_CONTACT "${TOPTRACE_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "simulate and render the heavy top with a fixed point")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # toptrace_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${TOPTRACE_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# The extended description (CPack indents it and writes a blank line as " ."; the summary line
# is CPACK_PACKAGE_DESCRIPTION_SUMMARY).
set(CPACK_PACKAGE_DESCRIPTION "toptrace simulates a heavy rigid body with one fixed point, above
all the symmetric Lagrange top, from TOML scene files, and renders it without
a display: PNG stills, H.264 MP4 animations and 2D plots (PNG, PDF, SVG).

It reproduces the figure set of A. A. Deriglazov's paper on the Lagrange top
(toptrace figures), runs parameter sweeps and segmented renders on Slurm
clusters, and records and checks hash libraries of pictures.")
# Depends: what dpkg-shlibdeps finds the ELF files need, and the things they load by name
# instead of linking: the DejaVu fonts (fontconfig), PLplot's cairo driver (a plugin) and
# three.js, which `toptrace figures` copies beside the page for its 3D views.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core, plplot-driver-cairo, libjs-three")
# The Python package (python/CMakeLists.txt), where it is built: its Python and NumPy.
if(TOPTRACE_BUILD_PYTHON)
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", ${TOPTRACE_PYTHON_DEPENDS}")
endif()
# --backend egl: Mesa's EGL vendor library and its software drivers, loaded by libglvnd.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libegl-mesa0, libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
