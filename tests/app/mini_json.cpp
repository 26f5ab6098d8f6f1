#include "mini_json.hpp"

#include <cctype>
#include <cstdlib>

namespace toptrace::test {
namespace {

class Parser {
 public:
  explicit Parser(const std::string& t) : t_(t) {}

  Json document() {
    Json v = value();
    space();
    if (i_ != t_.size()) fail("trailing text");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    throw std::runtime_error("JSON: " + what + " at offset " + std::to_string(i_));
  }
  void space() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\n' || t_[i_] == '\t' || t_[i_] == '\r'))
      ++i_;
  }
  void expect(char c) {
    space();
    if (i_ >= t_.size() || t_[i_] != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  bool literal(const char* word) {
    const std::string w = word;
    if (t_.compare(i_, w.size(), w) != 0) return false;
    i_ += w.size();
    return true;
  }
  std::string string() {
    expect('"');
    std::string s;
    while (i_ < t_.size() && t_[i_] != '"') {
      if (static_cast<unsigned char>(t_[i_]) < 0x20) fail("control character in string");
      if (t_[i_] == '\\') {
        ++i_;
        if (i_ >= t_.size()) fail("bad escape");
        const char e = t_[i_];
        if (e == 'u') {
          i_ += 4;
          s += '?';
        } else if (std::string("\"\\/bfnrt").find(e) != std::string::npos) {
          s += e == 'n' ? '\n' : e == 't' ? '\t' : e;
        } else {
          fail("bad escape");
        }
        ++i_;
        continue;
      }
      s += t_[i_++];
    }
    if (i_ >= t_.size()) fail("unterminated string");
    ++i_;
    return s;
  }
  double number() {
    const std::size_t start = i_;
    if (t_[i_] == '-') ++i_;
    if (i_ >= t_.size() || !std::isdigit(static_cast<unsigned char>(t_[i_]))) fail("bad number");
    if (t_[i_] == '0' && i_ + 1 < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i_ + 1])))
      fail("leading zero");
    while (i_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i_]))) ++i_;
    if (i_ < t_.size() && t_[i_] == '.') {
      ++i_;
      if (i_ >= t_.size() || !std::isdigit(static_cast<unsigned char>(t_[i_])))
        fail("bad fraction");
      while (i_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i_]))) ++i_;
    }
    if (i_ < t_.size() && (t_[i_] == 'e' || t_[i_] == 'E')) {
      ++i_;
      if (i_ < t_.size() && (t_[i_] == '+' || t_[i_] == '-')) ++i_;
      if (i_ >= t_.size() || !std::isdigit(static_cast<unsigned char>(t_[i_])))
        fail("bad exponent");
      while (i_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i_]))) ++i_;
    }
    return std::strtod(t_.substr(start, i_ - start).c_str(), nullptr);
  }
  Json value() {
    space();
    if (i_ >= t_.size()) fail("unexpected end");
    Json v;
    const char c = t_[i_];
    if (c == '{') {
      v.type = Json::Type::Object;
      ++i_;
      space();
      if (t_[i_] == '}') {
        ++i_;
        return v;
      }
      while (true) {
        space();
        const std::string key = string();
        expect(':');
        v.object[key] = value();
        space();
        if (t_[i_] == ',') {
          ++i_;
          continue;
        }
        expect('}');
        return v;
      }
    }
    if (c == '[') {
      v.type = Json::Type::Array;
      ++i_;
      space();
      if (t_[i_] == ']') {
        ++i_;
        return v;
      }
      while (true) {
        v.array.push_back(value());
        space();
        if (t_[i_] == ',') {
          ++i_;
          continue;
        }
        expect(']');
        return v;
      }
    }
    if (c == '"') {
      v.type = Json::Type::String;
      v.string = string();
      return v;
    }
    if (literal("true") || literal("false")) {
      v.type = Json::Type::Bool;
      v.boolean = t_[i_ - 1] == 'e' && t_[i_ - 2] == 'u';
      return v;
    }
    if (literal("null")) return v;
    v.type = Json::Type::Number;
    v.number = number();
    return v;
  }

  const std::string& t_;
  std::size_t i_ = 0;
};

}  // namespace

Json parse_json(const std::string& text) {
  return Parser(text).document();
}

}  // namespace toptrace::test
