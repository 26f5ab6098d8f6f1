#pragma once
// The text markup of plot labels, legends and titles (plot/figure.hpp): _x and ^x (or _{…}, ^{…})
// for sub- and superscripts, \it{…}, \bf{…}, \dot{…}, and \_ \^ \{ \} \\ for the characters
// themselves; UTF-8. Parsed into runs here, in util, so that the scene's checks (what `check`
// refuses) and the plot (what draws) use the one parser and cannot disagree; plot/markup.hpp
// turns the runs into PLplot's escapes. No Cairo, no PLplot. The parser recurses once per group
// or script level: texts are bounded by kMaxMarkupTextBytes before they are parsed.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace toptrace {

// The longest text a plot draws on one line (PLplot's cairo driver takes < 500 characters).
inline constexpr std::size_t kMaxMarkupTextBytes = 300;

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

// "<what is wrong> in "<text>"", or nullopt when `text` is valid markup.
std::optional<std::string> markup_problem(std::string_view text);

}  // namespace toptrace
