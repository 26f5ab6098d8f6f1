#include "plot/markup.hpp"

#include <cctype>
#include <cmath>

#include "util/error.hpp"

namespace toptrace::plot {

std::string to_plplot(const std::vector<TextRun>& runs) {
  std::string out;
  int level = 0;
  bool bold = false, italic = false;
  for (const TextRun& run : runs) {
    for (; level < run.level; ++level) out += "#u";
    for (; level > run.level; --level) out += "#d";
    if (run.bold != bold) out += run.bold ? "#<bold/>" : "#<medium/>";
    if (run.italic != italic) out += run.italic ? "#<italic/>" : "#<upright/>";
    bold = run.bold;
    italic = run.italic;
    for (const char c : run.text) {
      if (c == '#') out += '#';
      out += c;
    }
  }
  // PLplot keeps no state between strings, but return to the base level for tidiness.
  for (; level > 0; --level) out += "#d";
  for (; level < 0; ++level) out += "#u";
  return out;
}

double script_scale(int level) {
  return std::pow(0.75, std::abs(level));
}

}  // namespace toptrace::plot
