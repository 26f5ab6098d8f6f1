#pragma once
// What toptrace reads back — a job's result.json and failed.json, a hash library, a folder's
// record of the files written there — is input like a scene file: read with a size limit, then
// through typed accessors that refuse a wrong type, range, length or path with
// "FILE: key.path: what" (InputError, exit code 2). nlohmann::json stays in .cpp files that read.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace toptrace {

class JsonInput {
 public:
  using Json = nlohmann::ordered_json;

  // Parses `text`, which stands for the file `name` in messages. InputError "NAME: not valid
  // JSON: ..." or "NAME: expected a JSON object".
  JsonInput(std::string_view text, std::string name);
  // Reads `file` (at most `max_bytes`: a longer one is refused before it is parsed) and parses it.
  // `what` names the file's kind in "FILE: cannot read the WHAT".
  static JsonInput read(const std::filesystem::path& file, std::size_t max_bytes,
                        std::string_view what);
  ~JsonInput();
  JsonInput(JsonInput&&) noexcept;
  JsonInput& operator=(JsonInput&&) noexcept;

  const std::string& name() const { return name_; }
  const Json& root() const { return *root_; }

  // "where.key" ("key" at the top), "where[i]": the key paths messages name.
  static std::string at(const std::string& where, std::string_view key);
  static std::string at(const std::string& where, std::size_t index);

  // InputError "NAME: WHERE: WHAT" ("NAME: WHAT" when `where` is empty).
  [[noreturn]] void fail(const std::string& where, const std::string& what) const;

  // `parent` (at `where`) must be an object holding `key`; the accessors below check its type.
  const Json& member(const Json& parent, std::string_view key, const std::string& where) const;
  // Null when `key` is absent.
  const Json* optional_member(const Json& parent, std::string_view key,
                              const std::string& where) const;
  const Json& object(const Json& parent, std::string_view key, const std::string& where) const;
  // An array of at most `max_size` elements.
  const Json& array(const Json& parent, std::string_view key, const std::string& where,
                    std::size_t max_size) const;
  // A string of at most `max_bytes` bytes.
  std::string text(const Json& parent, std::string_view key, const std::string& where,
                   std::size_t max_bytes) const;
  // A finite number.
  double number(const Json& parent, std::string_view key, const std::string& where) const;
  // A finite number or null (toptrace writes NaN and infinity as null): NaN for null.
  double number_or_null(const Json& parent, std::string_view key, const std::string& where) const;
  // An integer in [min, max].
  std::int64_t integer(const Json& parent, std::string_view key, const std::string& where,
                       std::int64_t min, std::int64_t max) const;
  // Exactly `digits` lowercase hex digits.
  std::string hex(const Json& parent, std::string_view key, const std::string& where,
                  std::size_t digits) const;
  // A path relative to a folder, inside it (relative_path_problem()), as written.
  std::string relative_path(const Json& parent, std::string_view key,
                            const std::string& where) const;
  // `value` (a member or element read otherwise) must be a string of at most max_bytes.
  std::string string_value(const Json& value, const std::string& where,
                           std::size_t max_bytes) const;

 private:
  std::string name_;
  std::unique_ptr<Json> root_;
};

}  // namespace toptrace
