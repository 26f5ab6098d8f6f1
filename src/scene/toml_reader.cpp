#include "scene/toml_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "scene/edit_distance.hpp"
#include "util/error.hpp"

namespace toptrace::scene {
namespace {

std::string expected_for(Quantity q) {
  if (q == Quantity::Dimensionless) return "a number";
  return std::string(quantity_name(q)) + " (a plain number in " + std::string(si_unit(q)) +
         ", or a string like \"" + std::string(unit_example(q)) +
         "\"; units: " + accepted_units(q) + ")";
}

std::string quoted_excerpt(std::string_view s) {
  constexpr std::size_t kMax = 40;  // keep messages one line
  std::string out = "\"";
  out += s.size() > kMax ? std::string(s.substr(0, kMax)) + "..." : std::string(s);
  return out + "\"";
}

// The file a value was written in: the scene's own, or another one for a value set by a figure's
// or a sweep's variant (scene_variant.hpp), whose nodes keep where they were written.

std::string plain_key(std::string_view key) {
  return std::string(key);
}

std::string json_string(std::string_view text) {
  std::ostringstream out;
  out << toml::json_formatter(toml::value<std::string>(std::string(text)));
  return out.str();
}

// An array as [a, b] and a table as `open` key `between` value, ... `close`, each element written
// by `value` and each key by `key`; nothing for any other node.
std::optional<std::string> compound_text(const toml::node& node, std::string_view open,
                                         std::string_view between, std::string_view close,
                                         std::string (*key)(std::string_view),
                                         std::string (*value)(const toml::node&)) {
  if (const auto* a = node.as_array()) {
    std::string text = "[";
    for (std::size_t i = 0; i < a->size(); ++i) (text += i ? ", " : "") += value((*a)[i]);
    return text + "]";
  }
  const auto* t = node.as_table();
  if (!t) return std::nullopt;
  std::string text(open);
  bool first = true;
  for (auto&& [k, v] : *t) {
    ((text += first ? "" : ", ") += key(k.str())) += between;
    text += value(v);
    first = false;
  }
  return text + std::string(close);
}
}  // namespace

toml::table parse_toml(std::string_view text, std::string_view file) {
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    fail_at(file, e.source().begin, "", "TOML syntax error: " + std::string(e.description()));
  }
}

std::string describe_node(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "the string " + quoted_excerpt(*node.value<std::string_view>());
    case toml::node_type::integer:
      return "the integer " + std::to_string(*node.value<std::int64_t>());
    case toml::node_type::floating_point:
      return "the number " + format_number(*node.value<double>());
    case toml::node_type::boolean:
      return *node.value<bool>() ? "true" : "false";
    case toml::node_type::array:
      return "an array of " + std::to_string(node.as_array()->size()) + " elements";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time of day";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

std::string toml_value_text(const toml::node& node) {
  if (const auto* f = node.as_floating_point()) {
    const double x = f->get();
    std::string text = fmt::format("{}", x);  // the shortest that reads back exactly
    if (std::isfinite(x) && text.find_first_of(".e") == std::string::npos) text += ".0";
    return text;
  }
  if (auto text = compound_text(node, "{ ", " = ", " }", plain_key, toml_value_text)) return *text;
  std::ostringstream out;
  node.visit([&out](const auto& n) { out << toml::toml_formatter(n, toml::format_flags::none); });
  return out.str();
}

std::string toml_value_json(const toml::node& node) {
  if (const auto* f = node.as_floating_point())
    return std::isfinite(f->get()) ? fmt::format("{}", f->get()) : "null";
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* str = node.as_string()) return json_string(str->get());
  if (auto text = compound_text(node, "{", ": ", "}", json_string, toml_value_json)) return *text;
  return json_string(toml_value_text(node));  // a date or time
}

std::string location(std::string_view file, const toml::source_position& where,
                     std::string_view path) {
  const unsigned line = where.line > 0 ? where.line : 1;
  const unsigned column = where.column > 0 ? where.column : 1;
  std::string text = std::string(file) + ":" + std::to_string(line) + ":" + std::to_string(column);
  if (!path.empty()) (text += ": ") += path;
  return text;
}

void fail_at(std::string_view file, const toml::source_position& where, std::string_view path,
             std::string_view message) {
  std::string text = location(file, where, path);
  (text += ": ") += message;
  throw InputError(text);
}

TableReader::TableReader(const toml::table& table, std::string path, std::string file,
                         const Origins* origins)
    : table_(&table), path_(std::move(path)), file_(std::move(file)), origins_(origins) {}

Origin TableReader::origin_of(const toml::node& node) const {
  if (origins_)
    if (const auto it = origins_->find(&node); it != origins_->end()) return it->second;
  return {file_, node.source().begin};
}

Origin TableReader::table_origin() const {
  if (origins_)
    if (const auto it = origins_->find(table_); it != origins_->end()) return it->second;
  return {file_, position()};
}

void TableReader::fail_node(const toml::node& node, std::string_view path,
                            std::string_view message) const {
  const Origin o = origin_of(node);
  fail_at(o.file, o.begin, path, message);
}

std::string TableReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

toml::source_position TableReader::position() const {
  toml::source_position pos = table_->source().begin;
  if (pos.line > 0) return pos;
  for (auto&& [key, value] : *table_) {
    const toml::source_position k = key.source().begin;
    if (k.line > 0 && (pos.line == 0 || k.line < pos.line)) pos = k;
  }
  return pos;
}

void TableReader::refuse_unknown_keys(std::span<const std::string_view> known) const {
  refuse_unknown_keys(known, known);
}

void TableReader::refuse_unknown_keys(std::span<const std::string_view> known,
                                      std::span<const std::string_view> suggest) const {
  for (auto&& [key, value] : *table_) {
    bool found = false;
    for (std::string_view k : known) found = found || k == key.str();
    if (found) continue;
    std::string message = "unknown key '" + std::string(key.str()) + "'";
    const std::vector<std::string_view> near = misspelt_key_candidates(key.str(), suggest);
    if (near.size() == 1) message += " (did you mean '" + std::string(near[0]) + "'?)";
    if (near.size() == 2)
      message +=
          " (did you mean '" + std::string(near[0]) + "' or '" + std::string(near[1]) + "'?)";
    message += "; expected one of: ";
    for (std::size_t i = 0; i < known.size(); ++i) (message += i > 0 ? ", " : "") += known[i];
    Origin o = origin_of(value);
    if (key.source().begin.line > 0) o.begin = key.source().begin;
    fail_at(o.file, o.begin, key_path(key.str()), message);
  }
}

double TableReader::number_from(const toml::node& node, const std::string& path, Quantity q) const {
  if (node.is_integer()) return static_cast<double>(*node.value<std::int64_t>());
  if (node.is_floating_point()) {
    const double x = *node.value<double>();
    if (!std::isfinite(x))
      fail_node(node, path, "found " + describe_node(node) + ", expected a finite number");
    return x;
  }
  if (node.is_string() && q == Quantity::Dimensionless)
    fail_node(
        node, path,
        "found " + describe_node(node) + " (this value takes no unit), expected a plain number");
  if (node.is_string()) {
    const std::string_view text = *node.value<std::string_view>();
    const QuantityParse parsed = parse_quantity(text, q);
    if (parsed.value) return *parsed.value;
    fail_node(
        node, path,
        "found " + describe_node(node) + " (" + parsed.problem + "), expected " + expected_for(q));
  }
  fail_node(node, path, "found " + describe_node(node) + ", expected " + expected_for(q));
}

std::optional<double> TableReader::optional_number(std::string_view key, Quantity q) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  return number_from(*n, key_path(key), q);
}

double TableReader::required_number(std::string_view key, Quantity q) const {
  const std::optional<double> x = optional_number(key, q);
  if (!x) fail_missing(key, expected_for(q));
  return *x;
}

std::optional<std::int64_t> TableReader::optional_integer(std::string_view key) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (!n->is_integer()) fail_found(key, "an integer");
  return *n->value<std::int64_t>();
}

std::optional<bool> TableReader::optional_bool(std::string_view key) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (!n->is_boolean()) fail_found(key, "true or false");
  return *n->value<bool>();
}

std::optional<std::string> TableReader::optional_string(std::string_view key) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (!n->is_string()) fail_found(key, "a string");
  return std::string(*n->value<std::string_view>());
}

std::string TableReader::required_string(std::string_view key) const {
  std::optional<std::string> s = optional_string(key);
  if (!s) fail_missing(key, "a string");
  return *s;
}

std::optional<Vector3> TableReader::optional_vector3(std::string_view key, Quantity q) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  const toml::array* a = n->as_array();
  if (!a || a->size() != 3) fail_found(key, "an array of 3 numbers, each " + expected_for(q));
  Vector3 v{};
  for (std::size_t i = 0; i < 3; ++i)
    v[i] = number_from((*a)[i], key_path(key) + "[" + std::to_string(i) + "]", q);
  return v;
}

std::optional<Matrix3> TableReader::optional_matrix3(std::string_view key, Quantity q) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  const toml::array* rows = n->as_array();
  if (!rows || rows->size() != 3) fail_found(key, "an array of 3 rows of 3 numbers");
  Matrix3 m{};
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string row_path = key_path(key) + "[" + std::to_string(i) + "]";
    const toml::array* row = (*rows)[i].as_array();
    if (!row || row->size() != 3)
      fail_node((*rows)[i], row_path,
                "found " + describe_node((*rows)[i]) + ", expected a row of 3 numbers");
    for (std::size_t j = 0; j < 3; ++j)
      m[i][j] = number_from((*row)[j], row_path + "[" + std::to_string(j) + "]", q);
  }
  return m;
}

std::optional<TableReader> TableReader::optional_table(std::string_view key) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  const toml::table* t = n->as_table();
  if (!t) fail_found(key, "a table");
  return TableReader(*t, key_path(key), file_, origins_);
}

TableReader TableReader::required_table(std::string_view key,
                                        std::string_view what_it_holds) const {
  std::optional<TableReader> t = optional_table(key);
  if (!t)
    fail_at(table_origin().file, table_origin().begin, key_path(key),
            "missing required table [" + key_path(key) + "] (" + std::string(what_it_holds) + ")");
  return *t;
}

std::string TableReader::where(std::string_view key) const {
  const toml::node* n = node(key);
  const Origin o = n ? origin_of(*n) : table_origin();
  return location(o.file, o.begin, key_path(key));
}

void TableReader::fail(std::string_view key, std::string_view message) const {
  const toml::node* n = node(key);
  const Origin o = n ? origin_of(*n) : table_origin();
  fail_at(o.file, o.begin, key_path(key), message);
}

void TableReader::fail_found(std::string_view key, std::string_view expected) const {
  const toml::node* n = node(key);
  if (!n) fail_missing(key, expected);
  fail(key, "found " + describe_node(*n) + ", expected " + std::string(expected));
}

void TableReader::fail_missing(std::string_view key, std::string_view expected) const {
  fail_at(table_origin().file, table_origin().begin, key_path(key),
          "missing required key '" + std::string(key) + "', expected " + std::string(expected));
}

void TableReader::fail_table(std::string_view message) const {
  fail_at(table_origin().file, table_origin().begin, path_, message);
}

}  // namespace toptrace::scene
