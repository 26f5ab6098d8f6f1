#include "util/markup_html.hpp"

#include <cstdlib>

#include "util/html.hpp"
#include "util/markup.hpp"

namespace toptrace {

std::string markup_to_html(std::string_view text) {
  if (text.size() > kMaxMarkupTextBytes || markup_problem(text))
    return html_escape(std::string(text));
  std::string out;
  for (const TextRun& run : parse_markup(text, "text")) {
    std::string open, close;
    const char* script = run.level > 0 ? "sup" : "sub";
    for (int i = 0; i < std::abs(run.level); ++i) {
      open += std::string("<") + script + ">";
      close += std::string("</") + script + ">";
    }
    if (run.bold) {
      open += "<b>";
      close = "</b>" + close;
    }
    if (run.italic) {
      open += "<i>";
      close = "</i>" + close;
    }
    out += open + html_escape(run.text) + close;
  }
  return out;
}

std::string escape_markup(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '\\' || c == '_' || c == '^' || c == '{' || c == '}') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace toptrace
