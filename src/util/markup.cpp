#include "util/markup.hpp"

#include <cctype>

#include "util/error.hpp"

namespace toptrace {
namespace {

constexpr std::string_view kCombiningDotAbove = "\xCC\x87";  // U+0307

// What is wrong, thrown inside the parser and said by its callers.
struct MarkupProblem {
  std::string what;
};

constexpr int kMaxMarkupDepth = 32;

struct Style {
  int level = 0;
  bool bold = false;
  bool italic = false;
};

class MarkupParser {
 public:
  explicit MarkupParser(std::string_view text) : text_(text) {}

  std::vector<TextRun> parse() {
    parse_sequence(Style{}, /*in_group=*/false);
    return std::move(runs_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw MarkupProblem{what + " in \"" + std::string(text_) + "\""};
  }

  // Length of the UTF-8 character starting at pos_.
  std::size_t char_length() const {
    const auto lead = static_cast<unsigned char>(text_[pos_]);
    const std::size_t n = lead < 0x80           ? 1
                          : (lead >> 5) == 0x6  ? 2
                          : (lead >> 4) == 0xE  ? 3
                          : (lead >> 3) == 0x1E ? 4
                                                : 0;
    if (n == 0 || pos_ + n > text_.size()) fail("invalid UTF-8");
    for (std::size_t i = 1; i < n; ++i)
      if ((static_cast<unsigned char>(text_[pos_ + i]) & 0xC0) != 0x80) fail("invalid UTF-8");
    return n;
  }

  void emit(std::string_view s, const Style& style) {
    if (s.empty()) return;
    if (!runs_.empty()) {
      TextRun& last = runs_.back();
      if (last.level == style.level && last.bold == style.bold && last.italic == style.italic) {
        last.text += s;
        return;
      }
    }
    runs_.push_back({std::string(s), style.level, style.bold, style.italic});
  }

  // Text up to the end (or the '}' closing the current group).
  void parse_sequence(const Style& style, bool in_group) {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '}') {
        if (!in_group) fail("unmatched '}'");
        ++pos_;
        return;
      }
      parse_item(style);
    }
    if (in_group) fail("missing '}'");
  }

  // One character, group, script or command.
  void parse_item(const Style& style) {
    // Each group, script and command recurses once: bounded, whatever the text's length.
    if (++depth_ > kMaxMarkupDepth) fail("groups and scripts nested deeper than 32");
    parse_one_item(style);
    --depth_;
  }

  void parse_one_item(const Style& style) {
    const char c = text_[pos_];
    if (c == '{') {
      ++pos_;
      parse_sequence(style, true);
    } else if (c == '_' || c == '^') {
      ++pos_;
      if (pos_ >= text_.size() || text_[pos_] == '}')
        fail(std::string("nothing after '") + c + "'");
      Style script = style;
      script.level += c == '^' ? 1 : -1;
      parse_item(script);
    } else if (c == '\\') {
      parse_command(style);
    } else {
      const std::size_t n = char_length();
      emit(text_.substr(pos_, n), style);
      pos_ += n;
    }
  }

  void parse_command(const Style& style) {
    ++pos_;  // the backslash
    if (pos_ >= text_.size()) fail("a lone '\\' at the end");
    const char c = text_[pos_];
    if (c == '_' || c == '^' || c == '{' || c == '}' || c == '\\') {
      emit(text_.substr(pos_, 1), style);
      ++pos_;
      return;
    }
    std::size_t end = pos_;
    while (end < text_.size() && std::isalpha(static_cast<unsigned char>(text_[end]))) ++end;
    const std::string name(text_.substr(pos_, end - pos_));
    if (name != "dot" && name != "it" && name != "bf")
      fail("unknown command '\\" + name +
           "' (known: \\dot{}, \\it{}, \\bf{}, \\_ \\^ \\{ \\} \\\\)");
    pos_ = end;
    if (pos_ >= text_.size() || text_[pos_] != '{') fail("'\\" + name + "' needs a {group}");
    ++pos_;
    Style inner = style;
    if (name == "it") inner.italic = true;
    if (name == "bf") inner.bold = true;
    parse_sequence(inner, true);
    if (name == "dot") emit(kCombiningDotAbove, style);
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  int depth_ = 0;
  std::vector<TextRun> runs_;
};

}  // namespace

std::vector<TextRun> parse_markup(std::string_view text, const std::string& where) {
  try {
    return MarkupParser(text).parse();
  } catch (const MarkupProblem& p) {
    throw InputError(where + ": " + p.what);
  }
}

std::optional<std::string> markup_problem(std::string_view text) {
  try {
    MarkupParser(text).parse();
    return std::nullopt;
  } catch (const MarkupProblem& p) {
    return p.what;
  }
}

}  // namespace toptrace
