# The Python package `toptrace` (docs/python.md): python/toptrace/*.py and the pybind11 extension
# toptrace._toptrace (_toptrace.cpp), linked from the same static libraries as toptrace-draw.so,
# so that every number, pixel, file and message is the program's. The build tree holds the
# package in build/python/toptrace/ (PYTHONPATH=build/python imports it); `cmake --install` puts
# it in Debian's layout for Python 3 modules, P/lib/python3/dist-packages/toptrace/, and the .deb
# ships it there (cmake/package.cmake). Built with -DTOPTRACE_BUILD_PYTHON=ON (scripts/test.sh,
# the .deb and pip turn it on; scripts/build.sh leaves it off, to stay quick).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's, not a pyenv or conda one on PATH
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "TOPTRACE_BUILD_PYTHON=ON needs Python 3's headers and pybind11: "
                      "apt-get install python3-dev pybind11-dev python3-numpy "
                      "(or scripts/install-deps.sh build)")
endif()

set(package_dir ${CMAKE_BINARY_DIR}/python/toptrace)
# NO_EXTRAS: no LTO of the one file (its link stays quick and quiet); cpack strips the module.
pybind11_add_module(toptrace_python MODULE NO_EXTRAS _toptrace.cpp)
target_link_libraries(toptrace_python PRIVATE toptrace_app toptrace_warnings)
# The layers' symbols stay inside the module (as in toptrace-draw.so).
target_link_options(toptrace_python PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(toptrace_python PROPERTIES OUTPUT_NAME _toptrace
                      LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The pure-Python files beside it, copied whenever one changes.
file(GLOB python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/toptrace/*.py)
set(copies)
foreach(f IN LISTS python_files)
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${package_dir}/${name}
                     DEPENDS ${f} VERBATIM)
  list(APPEND copies ${package_dir}/${name})
endforeach()
add_custom_target(toptrace_python_files ALL DEPENDS ${copies})
add_custom_target(toptrace_python_package)
add_dependencies(toptrace_python_package toptrace_python toptrace_python_files)

# Its distribution's metadata, so that importlib.metadata finds it and pytest loads its plugin
# (the entry point pytest11: toptrace.pytest_plugin) wherever the package is.
set(dist_info ${CMAKE_BINARY_DIR}/python/toptrace-${PROJECT_VERSION}.dist-info)
file(WRITE ${dist_info}/METADATA "Metadata-Version: 2.1\nName: toptrace\nVersion: ${PROJECT_VERSION}\n"
     "Summary: ${PROJECT_DESCRIPTION}\nRequires-Dist: numpy\n")
file(WRITE ${dist_info}/entry_points.txt "[pytest11]\ntoptrace = toptrace.pytest_plugin\n")
file(WRITE ${dist_info}/top_level.txt "toptrace\n")
file(WRITE ${dist_info}/INSTALLER "cmake\n")

set(TOPTRACE_PYTHON_DIR lib/python3/dist-packages CACHE STRING
    "Where `cmake --install` puts the package toptrace, relative to the prefix (Debian's layout)")
install(TARGETS toptrace_python LIBRARY DESTINATION ${TOPTRACE_PYTHON_DIR}/toptrace)
install(FILES ${python_files} DESTINATION ${TOPTRACE_PYTHON_DIR}/toptrace)
install(DIRECTORY ${dist_info} DESTINATION ${TOPTRACE_PYTHON_DIR})
set(TOPTRACE_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
# The .deb's Depends for it (cmake/package.cmake): this Python's minor version, and NumPy.
math(EXPR next_minor "${Python3_VERSION_MINOR} + 1")
set(TOPTRACE_PYTHON_DEPENDS
    "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}~), python3 (<< ${Python3_VERSION_MAJOR}.${next_minor}), python3-numpy"
    PARENT_SCOPE)
