#include "figures/scene_caption.hpp"

#include <algorithm>
#include <optional>
#include <string_view>

#include "util/error.hpp"
#include "util/input_file.hpp"
#include "util/trim.hpp"

namespace toptrace::figures {
namespace {

// The caption line, read by hand in one pass (a regex recursed once per character and crashed
// on a 30 000-character line):
//   #\s*Fig\.\s*"LABEL"\s*:\s*"CAPTION"\s*     LABEL: no '"'; CAPTION: no CR or LF
//   #\s*Video\s*:\s*"CAPTION"\s*
// \s is a space, tab, LF, VT, FF or CR; the caption runs to the last '"' before the trailing
// blanks, so it may hold quotes itself.
bool is_caption_blank(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

struct CaptionCursor {
  std::string_view line;
  std::size_t at = 0;
  void skip_blanks() {
    while (at < line.size() && is_caption_blank(line[at])) ++at;
  }
  bool take(std::string_view word) {
    if (line.substr(at, word.size()) != word) return false;
    at += word.size();
    return true;
  }
  // `"CAPTION"` then blanks to the end of the line.
  std::optional<std::string> quoted_to_end() {
    if (!take("\"")) return std::nullopt;
    std::size_t end = line.size();
    while (end > at && is_caption_blank(line[end - 1])) --end;
    if (end < at + 2 || line[end - 1] != '"') return std::nullopt;
    const std::string_view text = line.substr(at, end - 1 - at);
    if (text.find_first_of("\r\n") != std::string_view::npos) return std::nullopt;
    return std::string(text);
  }
};

std::optional<SceneCaption> parse_caption_line(std::string_view line) {
  CaptionCursor c{line};
  if (!c.take("#")) return std::nullopt;
  c.skip_blanks();
  SceneCaption out;
  if (c.take("Fig.")) {
    c.skip_blanks();
    if (!c.take("\"")) return std::nullopt;
    const std::size_t close = line.find('"', c.at);
    if (close == std::string_view::npos || close == c.at) return std::nullopt;
    out.label = std::string(line.substr(c.at, close - c.at));
    c.at = close + 1;
  } else if (!c.take("Video")) {
    return std::nullopt;
  }
  c.skip_blanks();
  if (!c.take(":")) return std::nullopt;
  c.skip_blanks();
  std::optional<std::string> caption = c.quoted_to_end();
  if (!caption) return std::nullopt;
  out.caption = std::move(*caption);
  return out;
}

// The next line of `text` from `at` (without its LF); `at` moves past it.
std::string_view next_caption_line(std::string_view text, std::size_t& at) {
  const std::size_t end = std::min(text.find('\n', at), text.size());
  const std::string_view line = text.substr(at, end - at);
  at = end + 1;
  return line;
}

}  // namespace

SceneCaption parse_scene_caption(std::string_view text, const std::string& name) {
  std::size_t at = 0;
  const std::string_view first = next_caption_line(text, at);
  if (first.size() > kMaxCaptionLineBytes)
    throw InputError(name + ":1:1: the caption line is " + std::to_string(first.size()) +
                     " bytes long, expected at most " + std::to_string(kMaxCaptionLineBytes) +
                     " (# Fig. \"<label>\": \"<the paper's caption>\"; say more in the # Shows: "
                     "lines)");
  std::optional<SceneCaption> parsed = parse_caption_line(first);
  if (!parsed)
    throw InputError(name +
                     ":1:1: expected the figure set's caption line, # Fig. \"<label>\": "
                     "\"<the paper's caption>\" (or # Video: \"<what it shows>\"), found \"" +
                     std::string(first.substr(0, 60)) + "\"");
  SceneCaption c = std::move(*parsed);
  if (c.label.size() > kMaxCaptionLabelBytes)
    throw InputError(name + ":1:1: the label \"" + c.label.substr(0, 40) + "...\" is " +
                     std::to_string(c.label.size()) + " bytes long, expected at most " +
                     std::to_string(kMaxCaptionLabelBytes) + ", e.g. \"Awak_1\"");
  for (std::size_t line_number = 2; at < text.size(); ++line_number) {
    const std::string_view line = next_caption_line(text, at);
    if (line.empty() || line[0] != '#') break;
    std::string shown = trimmed(line.substr(1));
    if (shown.rfind("Shows:", 0) == 0) shown = trimmed(std::string_view(shown).substr(6));
    if (shown.empty()) continue;
    if (!c.shows.empty()) c.shows += ' ';
    c.shows += shown;
    if (c.shows.size() > kMaxCaptionShowsBytes)
      throw InputError(name + ":" + std::to_string(line_number) +
                       ":1: the \"# Shows:\" comment lines hold more than " +
                       std::to_string(kMaxCaptionShowsBytes) +
                       " bytes, expected a paragraph of at most that");
  }
  if (c.shows.empty())
    throw InputError(name +
                     ":2:1: expected a comment line \"# Shows: ...\" after the caption: what the "
                     "figure shows and by which equations");
  return c;
}

SceneCaption read_scene_caption(const std::filesystem::path& scene_file) {
  return parse_scene_caption(read_input_file(scene_file, kMaxTextInputBytes, "scene file"),
                             scene_file.string());
}

}  // namespace toptrace::figures
