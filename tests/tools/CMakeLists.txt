# Tools the tests run through node, pinned: the Khronos glTF Validator (npm gltf-validator,
# package.json + package-lock.json). The fixture `gltf_validator.install` installs them with
# `npm ci` into <build>/test-tools once per lockfile (again only when it changes); tests that
# validate glTF files require it and skip, saying why, only where node or npm cannot run.
set(TOPTRACE_TEST_TOOLS_DIR ${CMAKE_BINARY_DIR}/test-tools CACHE INTERNAL "")
configure_file(package.json ${TOPTRACE_TEST_TOOLS_DIR}/package.json COPYONLY)
configure_file(package-lock.json ${TOPTRACE_TEST_TOOLS_DIR}/package-lock.json COPYONLY)
configure_file(validate_gltf.js ${TOPTRACE_TEST_TOOLS_DIR}/validate_gltf.js COPYONLY)
add_test(NAME gltf_validator.install
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install_tools.sh ${TOPTRACE_TEST_TOOLS_DIR})
set_tests_properties(gltf_validator.install PROPERTIES FIXTURES_SETUP gltf_validator
                     SKIP_RETURN_CODE 77 TIMEOUT 300)
