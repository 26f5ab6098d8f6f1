#pragma once
// Typed, located reads from a parsed TOML document. Every refusal is an InputError reading
// "file:line:column: key.path: found X, expected Y", and unknown keys get a nearest-name
// suggestion. Shared by every section parser ([body], [camera], [[output]], ...); included by
// .cpp files only, because toml++ is heavy.
#include <toml++/toml.h>

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>

#include "options/checks.hpp"
#include "scene/units.hpp"

namespace toptrace::scene {

using Vector3 = std::array<double, 3>;
using Matrix3 = std::array<Vector3, 3>;  // rows

// Parses a whole document. A syntax error becomes "file:line:column: TOML syntax error: ...".
toml::table parse_toml(std::string_view text, std::string_view file);

// A value as TOML text, as short as it reads back: 0.1 (not 0.10000000000000001), "10 rev/s",
// [0, 0.5], { mass = 0.1 }. For job lists, titles and messages.
std::string toml_value_text(const toml::node& node);

// The same value as JSON text: "10 rev/s" as a JSON string, 0.1 as 0.1, arrays and inline tables
// as arrays and objects (nan and infinity as null, dates as strings). For result files.
std::string toml_value_json(const toml::node& node);

// "the string \"abc\"", "the integer 3", "an array of 2 elements", "a table": for "found ...".
std::string describe_node(const toml::node& node);
// A number for a message: up to 10 significant digits (one definition for all messages).
using options::format_number;

// Where a value was written. A value a variant set (scene_variant.hpp) is a copy in the
// document, which toml++ makes without its place: Origins keeps the place it was written at.
struct Origin {
  std::string file;
  toml::source_position begin;
};
using Origins = std::unordered_map<const toml::node*, Origin>;

// "file:line:column: path" (no path: "file:line:column"). Line 0 (unknown) is written as line 1.
std::string location(std::string_view file, const toml::source_position& where,
                     std::string_view path);
// "file:line:column: path: message" as an InputError.
[[noreturn]] void fail_at(std::string_view file, const toml::source_position& where,
                          std::string_view path, std::string_view message);

// One table of the document, with its dotted key path ("body.cone") and the file name.
class TableReader {
 public:
  TableReader(const toml::table& table, std::string path, std::string file,
              const Origins* origins = nullptr);

  const toml::table& table() const { return *table_; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  std::string key_path(std::string_view key) const;  // "body.cone" + "mass" → "body.cone.mass"
  bool has(std::string_view key) const { return table_->contains(key); }
  const toml::node* node(std::string_view key) const { return table_->get(key); }
  // Where the table starts; for an implicit table (only [a.b] written), where its first key is.
  toml::source_position position() const;

  // Refuses the first key not in `known`, suggesting the known keys it could be a misspelling of
  // (misspelt_key_candidates): from `suggest` where given (the keys that make sense in the
  // table's context, e.g. the chosen motion's parameters), else from `known`.
  void refuse_unknown_keys(std::span<const std::string_view> known) const;
  void refuse_unknown_keys(std::span<const std::string_view> known,
                           std::span<const std::string_view> suggest) const;

  // A number (integer or float, finite) or, unless q is Dimensionless, a unit string.
  std::optional<double> optional_number(std::string_view key, Quantity q) const;
  double required_number(std::string_view key, Quantity q) const;
  std::optional<std::int64_t> optional_integer(std::string_view key) const;
  std::optional<bool> optional_bool(std::string_view key) const;
  std::optional<std::string> optional_string(std::string_view key) const;
  std::string required_string(std::string_view key) const;
  // Arrays of exactly 3 numbers, or 3 arrays of 3 numbers; each element as optional_number.
  std::optional<Vector3> optional_vector3(std::string_view key, Quantity q) const;
  std::optional<Matrix3> optional_matrix3(std::string_view key, Quantity q) const;
  // Subtables (a [a.b] header or an inline { ... }).
  std::optional<TableReader> optional_table(std::string_view key) const;
  TableReader required_table(std::string_view key, std::string_view what_it_holds) const;

  // "file:line:column: key.path" of `key` (of the table when the key is absent), to open
  // messages built elsewhere (resolve_output_path).
  std::string where(std::string_view key) const;

  // Where `node` (of this document) was written.
  Origin origin_of(const toml::node& node) const;
  // A refusal of `node`, named `path` ("body.inertia_tensor[1][2]").
  [[noreturn]] void fail_node(const toml::node& node, std::string_view path,
                              std::string_view message) const;

  // Refusals at `key` (at the table itself when the key is absent).
  [[noreturn]] void fail(std::string_view key, std::string_view message) const;
  [[noreturn]] void fail_found(std::string_view key, std::string_view expected) const;
  [[noreturn]] void fail_missing(std::string_view key, std::string_view expected) const;
  // A refusal about the table as a whole.
  [[noreturn]] void fail_table(std::string_view message) const;

 private:
  double number_from(const toml::node& node, const std::string& path, Quantity q) const;

  // Where the table itself starts (its origin when a variant set it whole).
  Origin table_origin() const;

  const toml::table* table_;
  std::string path_;
  std::string file_;
  const Origins* origins_;
};

}  // namespace toptrace::scene
