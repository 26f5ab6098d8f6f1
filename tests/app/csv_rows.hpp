#pragma once
// Splits `toptrace simulate` CSV output into a header and numeric rows (test helper).
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace toptrace::app::testing {

struct Csv {
  std::string header;
  std::vector<std::vector<double>> rows;
};

inline Csv parse_csv(const std::string& text) {
  Csv csv;
  std::istringstream in(text);
  std::getline(in, csv.header);
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');)
      row.push_back(std::strtod(f.c_str(), nullptr));
    csv.rows.push_back(row);
  }
  return csv;
}

}  // namespace toptrace::app::testing

namespace toptrace::app {
using testing::Csv;
using testing::parse_csv;
}  // namespace toptrace::app
