#include "gltf_validator.hpp"

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "temp_dir.hpp"

namespace toptrace::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kTools = TOPTRACE_TEST_TOOLS_DIR;

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string why_no_gltf_validator() {
  if (std::system("node --version >/dev/null 2>&1") != 0)
    return "node cannot run here (Debian: nodejs), so the Khronos glTF Validator (npm "
           "gltf-validator) cannot";
  if (std::system("npm --version >/dev/null 2>&1") != 0)
    return "npm cannot run here (Debian: npm), so the Khronos glTF Validator (npm "
           "gltf-validator) was not installed";
  return "";
}

std::vector<GltfReport> validate_gltf(const std::vector<fs::path>& files) {
  if (!fs::exists(kTools / "node_modules" / "gltf-validator" / "package.json"))
    throw std::runtime_error("the glTF Validator is not installed in " + kTools.string() +
                             "/node_modules: the fixture test gltf_validator.install (npm ci) "
                             "did not run or failed; see its output");
  const TempDir scratch("gltf-validator");
  std::string command = "node " + quoted((kTools / "validate_gltf.js").string());
  for (const fs::path& f : files) command += " " + quoted(fs::absolute(f).string());
  command += " 2>" + quoted((scratch.path() / "stderr").string());
  std::unique_ptr<FILE, decltype(&pclose)> pipe(popen(command.c_str(), "r"), &pclose);
  if (!pipe) throw std::runtime_error("cannot run " + command);
  std::string out;
  char chunk[4096];
  for (std::size_t n; (n = std::fread(chunk, 1, sizeof chunk, pipe.get())) > 0;)
    out.append(chunk, n);
  const int status = pclose(pipe.release());
  if (status != 0)
    throw std::runtime_error("the glTF Validator failed (" + command +
                             "): " + read_file(scratch.path() / "stderr"));
  std::vector<GltfReport> reports;
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    const nlohmann::json j = nlohmann::json::parse(line);
    GltfReport r;
    r.file = j.at("file");
    r.errors = j.at("errors");
    r.warnings = j.at("warnings");
    r.info = j.at("info");
    for (const auto& m : j.at("messages"))
      r.messages += std::to_string(m.at("severity").get<int>()) + " " +
                    m.at("code").get<std::string>() + " " + m.value("pointer", "") + ": " +
                    m.at("message").get<std::string>() + "\n";
    reports.push_back(std::move(r));
  }
  if (reports.size() != files.size())
    throw std::runtime_error("the glTF Validator reported on " + std::to_string(reports.size()) +
                             " of " + std::to_string(files.size()) + " files: " + out);
  return reports;
}

}  // namespace toptrace::testing
