#pragma once
// A scene text that must be refused, and the check that the refusal names the file, the line,
// the key path, what was found and what was expected. Shared by the refusal test files.
#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "util/error.hpp"

namespace toptrace::scene {

struct Refusal {
  std::string name;
  std::string text;
  std::string at;                 // text on the line the error must name ("" = line 1)
  std::string key;                // key path the error must name ("" = none, e.g. syntax errors)
  std::vector<std::string> says;  // further pieces of the message
};

inline void PrintTo(const Refusal& r, std::ostream* os) {
  *os << r.name;
}

// The 1-based line of the first occurrence of `at` in `text`; 1 for "", -1 when absent.
inline int line_of(const std::string& text, const std::string& at) {
  if (at.empty()) return 1;
  const std::size_t pos = text.find(at);
  if (pos == std::string::npos) return -1;
  int line = 1;
  for (std::size_t i = 0; i < pos; ++i) line += text[i] == '\n';
  return line;
}

inline void expect_refused(const Refusal& c) {
  const int line = line_of(c.text, c.at);
  ASSERT_GT(line, 0) << "marker not in the test text: " << c.at;
  std::string message;
  try {
    parse_scene(c.text, "bad.toml");
    FAIL() << "accepted:\n" << c.text;
  } catch (const InputError& e) {
    message = e.what();
  }
  const std::string head = "bad.toml:" + std::to_string(line) + ":";
  EXPECT_EQ(message.rfind(head, 0), 0u) << "expected it to start with " << head << "\n" << message;
  if (!c.key.empty()) {
    EXPECT_NE(message.find(": " + c.key + ": "), std::string::npos)
        << "key path " << c.key << " missing:\n"
        << message;
  }
  for (const std::string& piece : c.says)
    EXPECT_NE(message.find(piece), std::string::npos) << "'" << piece << "' missing:\n" << message;
}

}  // namespace toptrace::scene
