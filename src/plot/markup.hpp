#pragma once
// The text markup of plot labels (see figure.hpp), parsed into runs (util/markup.hpp: the one
// parser, which the scene's checks use too) and turned into PLplot's escape sequences (#u, #d,
// #<bold/>, …; a literal '#' becomes "##").
#include <string>
#include <string_view>
#include <vector>

#include "util/markup.hpp"

namespace toptrace::plot {

using ::toptrace::parse_markup;
using ::toptrace::TextRun;

// The runs as one PLplot string.
std::string to_plplot(const std::vector<TextRun>& runs);
inline std::string to_plplot(std::string_view text, const std::string& where) {
  return to_plplot(parse_markup(text, where));
}

// The font-size factor of a run at `level` (PLplot shrinks each script level by 0.75).
double script_scale(int level);

}  // namespace toptrace::plot
