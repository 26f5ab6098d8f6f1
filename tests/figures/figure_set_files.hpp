#pragma once
// The figure set the fixture test `figure_set.generate` wrote with the real binary
// (`toptrace figures -o <build>/figure-set-test`), read by the tests that check it.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace toptrace::figures::testing {

inline std::filesystem::path set_dir() {
  return TOPTRACE_FIGURE_SET_DIR;
}

// A CSV file as a header line and rows of fields (text).
struct CsvFile {
  std::string header;
  std::vector<std::vector<std::string>> rows;
};
CsvFile read_csv(const std::filesystem::path& file);

nlohmann::json read_json(const std::filesystem::path& file);

// figures.json's entry for `name`, and its mark `mark` of `panel`.
const nlohmann::json& figure_entry(const nlohmann::json& manifest, const std::string& name);
double mark(const nlohmann::json& figure, const std::string& panel, const std::string& name);

// The bytes `base64` encodes (OpenSSL's decoder): the page's 3D models, a canvas's data URL.
std::string base64_decode(const std::string& base64);

}  // namespace toptrace::figures::testing
