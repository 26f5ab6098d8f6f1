#include "util/json_input.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "util/error.hpp"
#include "util/input_file.hpp"
#include "util/relative_path.hpp"

namespace toptrace {

JsonInput::JsonInput(std::string_view text, std::string name)
    : name_(std::move(name)), root_(std::make_unique<Json>()) {
  try {
    // Depth is bounded by the parser's own recursion; the size by the callers' limit.
    *root_ = Json::parse(text.begin(), text.end());
  } catch (const Json::exception& e) {
    fail("", std::string("not valid JSON: ") + e.what());
  }
  if (!root_->is_object()) fail("", "expected a JSON object");
}

JsonInput JsonInput::read(const std::filesystem::path& file, std::size_t max_bytes,
                          std::string_view what) {
  return JsonInput(read_input_file(file, max_bytes, what), file.string());
}

JsonInput::~JsonInput() = default;
JsonInput::JsonInput(JsonInput&&) noexcept = default;
JsonInput& JsonInput::operator=(JsonInput&&) noexcept = default;

std::string JsonInput::at(const std::string& where, std::string_view key) {
  return where.empty() ? std::string(key) : where + "." + std::string(key);
}

std::string JsonInput::at(const std::string& where, std::size_t index) {
  return where + "[" + std::to_string(index) + "]";
}

void JsonInput::fail(const std::string& where, const std::string& what) const {
  throw InputError(name_ + ": " + (where.empty() ? "" : where + ": ") + what);
}

const JsonInput::Json& JsonInput::member(const Json& parent, std::string_view key,
                                         const std::string& where) const {
  if (const Json* v = optional_member(parent, key, where)) return *v;
  fail(where, "missing key '" + std::string(key) + "'");
}

const JsonInput::Json* JsonInput::optional_member(const Json& parent, std::string_view key,
                                                  const std::string& where) const {
  if (!parent.is_object()) fail(where, "expected an object");
  const auto it = parent.find(key);
  return it == parent.end() ? nullptr : &*it;
}

const JsonInput::Json& JsonInput::object(const Json& parent, std::string_view key,
                                         const std::string& where) const {
  const Json& v = member(parent, key, where);
  if (!v.is_object()) fail(where, "key '" + std::string(key) + "' must be an object");
  return v;
}

const JsonInput::Json& JsonInput::array(const Json& parent, std::string_view key,
                                        const std::string& where, std::size_t max_size) const {
  const Json& v = member(parent, key, where);
  if (!v.is_array()) fail(where, "key '" + std::string(key) + "' must be an array");
  if (v.size() > max_size)
    fail(where, "key '" + std::string(key) + "' holds " + std::to_string(v.size()) +
                    " elements, expected at most " + std::to_string(max_size));
  return v;
}

std::string JsonInput::string_value(const Json& value, const std::string& where,
                                    std::size_t max_bytes) const {
  if (!value.is_string()) fail(where, "must be a string");
  const std::string& s = value.get_ref<const std::string&>();
  if (s.size() > max_bytes)
    fail(where, "a string of " + std::to_string(s.size()) + " bytes, expected at most " +
                    std::to_string(max_bytes));
  return s;
}

std::string JsonInput::text(const Json& parent, std::string_view key, const std::string& where,
                            std::size_t max_bytes) const {
  const Json& v = member(parent, key, where);
  if (!v.is_string()) fail(where, "key '" + std::string(key) + "' must be a string");
  const std::string& s = v.get_ref<const std::string&>();
  if (s.size() > max_bytes)
    fail(where, "key '" + std::string(key) + "' is a string of " + std::to_string(s.size()) +
                    " bytes, expected at most " + std::to_string(max_bytes));
  return s;
}

double JsonInput::number(const Json& parent, std::string_view key, const std::string& where) const {
  const Json& v = member(parent, key, where);
  if (!v.is_number()) fail(where, "key '" + std::string(key) + "' must be a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(where, "key '" + std::string(key) + "' must be finite");
  return x;
}

double JsonInput::number_or_null(const Json& parent, std::string_view key,
                                 const std::string& where) const {
  const Json& v = member(parent, key, where);
  if (v.is_null()) return std::nan("");
  return number(parent, key, where);
}

std::int64_t JsonInput::integer(const Json& parent, std::string_view key, const std::string& where,
                                std::int64_t min, std::int64_t max) const {
  const Json& v = member(parent, key, where);
  if (!v.is_number_integer()) fail(where, "key '" + std::string(key) + "' must be an integer");
  // An unsigned value above INT64_MAX is out of every range a reader asks for.
  const bool huge = v.is_number_unsigned() && v.get<std::uint64_t>() > INT64_MAX;
  const std::int64_t x = huge ? max : v.get<std::int64_t>();
  if (huge || x < min || x > max)
    fail(where, "key '" + std::string(key) + "': found " + v.dump() + ", expected " +
                    std::to_string(min) + " ... " + std::to_string(max));
  return x;
}

std::string JsonInput::hex(const Json& parent, std::string_view key, const std::string& where,
                           std::size_t digits) const {
  const std::string s = text(parent, key, where, digits);
  if (s.size() != digits || s.find_first_not_of("0123456789abcdef") != std::string::npos)
    fail(where, "key '" + std::string(key) + "' must be " + std::to_string(digits) +
                    " lowercase hex digits");
  return s;
}

std::string JsonInput::relative_path(const Json& parent, std::string_view key,
                                     const std::string& where) const {
  const std::string s = text(parent, key, where, kMaxRelativePathBytes);
  if (const auto problem = relative_path_problem(s))
    fail(where, "key '" + std::string(key) + "': found \"" + s + "\", " + *problem);
  return s;
}

}  // namespace toptrace
