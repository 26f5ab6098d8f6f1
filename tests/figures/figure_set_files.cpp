#include "figure_set_files.hpp"

#include <openssl/evp.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace toptrace::figures::testing {

CsvFile read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  CsvFile csv;
  std::getline(in, csv.header);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    csv.rows.push_back(std::move(fields));
  }
  return csv;
}

nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  return nlohmann::json::parse(in);
}

const nlohmann::json& figure_entry(const nlohmann::json& manifest, const std::string& name) {
  for (const nlohmann::json& f : manifest.at("figures"))
    if (f.at("name") == name) return f;
  throw std::runtime_error("figures.json has no figure " + name);
}

double mark(const nlohmann::json& figure, const std::string& panel, const std::string& name) {
  for (const nlohmann::json& m : figure.at("marks"))
    if (m.at("panel") == panel && m.at("name") == name) return m.at("value").get<double>();
  throw std::runtime_error("no mark " + name + " of panel '" + panel + "'");
}

std::string base64_decode(const std::string& base64) {
  std::string bytes(base64.size(), '\0');
  const int n = EVP_DecodeBlock(reinterpret_cast<unsigned char*>(bytes.data()),
                                reinterpret_cast<const unsigned char*>(base64.data()),
                                static_cast<int>(base64.size()));
  if (n < 0) throw std::runtime_error("not base64: " + base64.substr(0, 40));
  // EVP_DecodeBlock counts each '=' of padding as a zero byte.
  const std::size_t padding = base64.size() - base64.find_last_not_of('=') - 1;
  bytes.resize(static_cast<std::size_t>(n) - padding);
  return bytes;
}

}  // namespace toptrace::figures::testing
