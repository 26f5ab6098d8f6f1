#include "figures/scene_caption.hpp"

#include <fstream>
#include <regex>

#include "util/error.hpp"
#include "util/trim.hpp"

namespace toptrace::figures {
SceneCaption read_scene_caption(const std::filesystem::path& scene_file) {
  std::ifstream in(scene_file);
  if (!in) throw InputError(scene_file.string() + ": cannot open the scene file");
  std::string first;
  std::getline(in, first);
  static const std::regex figure(R"re(^#\s*Fig\.\s*"([^"]+)"\s*:\s*"(.+)"\s*$)re");
  static const std::regex video(R"re(^#\s*Video\s*:\s*"(.+)"\s*$)re");
  std::smatch m;
  SceneCaption c;
  if (std::regex_match(first, m, figure)) {
    c.label = m[1];
    c.caption = m[2];
  } else if (std::regex_match(first, m, video)) {
    c.caption = m[1];
  } else {
    throw InputError(scene_file.string() +
                     ":1:1: expected the figure set's caption line, # Fig. \"<label>\": "
                     "\"<the paper's caption>\" (or # Video: \"<what it shows>\"), found \"" +
                     first.substr(0, 60) + "\"");
  }
  for (std::string line; std::getline(in, line) && !line.empty() && line[0] == '#';) {
    std::string text = trimmed(line.substr(1));
    if (text.rfind("Shows:", 0) == 0) text = trimmed(text.substr(6));
    if (text.empty()) continue;
    if (!c.shows.empty()) c.shows += ' ';
    c.shows += text;
  }
  if (c.shows.empty())
    throw InputError(scene_file.string() +
                     ":2:1: expected a comment line \"# Shows: ...\" after the caption: what the "
                     "figure shows and by which equations");
  return c;
}

}  // namespace toptrace::figures
