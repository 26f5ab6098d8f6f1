#pragma once
// A strict little JSON reader for tests (RFC 8259 grammar; numbers as double).
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace toptrace::test {

struct Json {
  enum class Type { Null, Bool, Number, String, Array, Object } type = Type::Null;
  bool boolean = false;
  double number = 0;
  std::string string;
  std::vector<Json> array;
  std::map<std::string, Json> object;

  const Json& at(const std::string& key) const { return object.at(key); }
};

// Throws std::runtime_error with the offset on any syntax error or trailing text.
Json parse_json(const std::string& text);

}  // namespace toptrace::test
