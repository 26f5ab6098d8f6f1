#pragma once
// The text markup of plot labels (see figure.hpp), parsed into runs and turned into PLplot's
// escape sequences (#u, #d, #<bold/>, …; a literal '#' becomes "##").
#include <string>
#include <string_view>
#include <vector>

namespace toptrace::plot {

struct TextRun {
  std::string text;  // UTF-8, markup removed
  int level = 0;     // +1 per superscript, −1 per subscript
  bool bold = false;
  bool italic = false;
  friend bool operator==(const TextRun&, const TextRun&) = default;
};

// Throws InputError "<where>: <what is wrong> in "<text>"" for unbalanced braces, a dangling
// '_' or '^', an unknown \command or invalid UTF-8.
std::vector<TextRun> parse_markup(std::string_view text, const std::string& where);

// The runs as one PLplot string.
std::string to_plplot(const std::vector<TextRun>& runs);
inline std::string to_plplot(std::string_view text, const std::string& where) {
  return to_plplot(parse_markup(text, where));
}

// The font-size factor of a run at `level` (PLplot shrinks each script level by 0.75).
double script_scale(int level);

}  // namespace toptrace::plot
