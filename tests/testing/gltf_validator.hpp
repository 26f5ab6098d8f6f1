#pragma once
// The Khronos glTF Validator for tests: node runs tests/tools/validate_gltf.js with the npm
// package gltf-validator that the ctest fixture gltf_validator.install put into
// TOPTRACE_TEST_TOOLS_DIR (<build>/test-tools). Tests using it require that fixture.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace toptrace::testing {

struct GltfReport {
  std::string file;
  int errors = -1;
  int warnings = -1;
  std::string messages;  // every issue, one per line: severity code pointer: message
  nlohmann::json info;   // the validator's summary (counts of nodes, animations, ...)
};

// Why the validator cannot run on this machine, or "" when it can. Only a machine where node or
// npm cannot run gives a reason (the test then skips, saying it); with both there, a validator
// that is not installed is a failure of the fixture, which validate_gltf reports.
std::string why_no_gltf_validator();

// The validator's report on each file (throws std::runtime_error when it cannot run).
std::vector<GltfReport> validate_gltf(const std::vector<std::filesystem::path>& files);

}  // namespace toptrace::testing
