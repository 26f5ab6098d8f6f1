# The Python package (python/, docs/python.md) through pytest: one ctest test running every test
# in this folder (run_pytest.py: any failure fails it; it skips, exit 77, saying what to install,
# only where pytest or NumPy is missing). Without -DTOPTRACE_BUILD_PYTHON=ON the test skips,
# saying so (scripts/test.sh turns it on).
if(TOPTRACE_BUILD_PYTHON)
  add_test(NAME Python.Pytest
    COMMAND ${TOPTRACE_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_pytest.py
            ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(Python.Pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;TOPTRACE_EXE=$<TARGET_FILE:toptrace>;TOPTRACE_SOURCE_DIR=${PROJECT_SOURCE_DIR};TOPTRACE_BUILD_DIR=${CMAKE_BINARY_DIR}"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    SKIP_RETURN_CODE 77 TIMEOUT 1200)
else()
  add_test(NAME Python.Pytest
    COMMAND bash -c "echo 'skipped: the Python package is not built here: configure with -DTOPTRACE_BUILD_PYTHON=ON (scripts/test.sh does)'; exit 77")
  set_tests_properties(Python.Pytest PROPERTIES SKIP_RETURN_CODE 77)
endif()
