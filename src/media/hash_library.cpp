#include "media/hash_library.hpp"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "media/image_hash.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace toptrace::media {
namespace {

using Json = nlohmann::ordered_json;  // keys in the order written: the file diffs well

// Typed access with messages that name the file and the key path.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(file_ + ": " + (where.empty() ? "" : where + ": ") + what);
  }
  const Json& member(const Json& object, const std::string& key, const std::string& where) const {
    if (!object.is_object()) fail(where, "expected an object");
    const auto it = object.find(key);
    if (it == object.end()) fail(where, "missing key '" + key + "'");
    return *it;
  }
  const Json& object(const Json& parent, const std::string& key, const std::string& where) const {
    const Json& v = member(parent, key, where);
    if (!v.is_object()) fail(where, "key '" + key + "' must be an object");
    return v;
  }
  const Json& array(const Json& parent, const std::string& key, const std::string& where) const {
    const Json& v = member(parent, key, where);
    if (!v.is_array()) fail(where, "key '" + key + "' must be an array");
    return v;
  }
  std::string text(const Json& parent, const std::string& key, const std::string& where) const {
    const Json& v = member(parent, key, where);
    if (!v.is_string()) fail(where, "key '" + key + "' must be a string");
    return v.get<std::string>();
  }
  double number(const Json& parent, const std::string& key, const std::string& where) const {
    const Json& v = member(parent, key, where);
    if (!v.is_number()) fail(where, "key '" + key + "' must be a number");
    return v.get<double>();
  }
  std::int64_t integer(const Json& parent, const std::string& key, const std::string& where) const {
    const Json& v = member(parent, key, where);
    if (!v.is_number_integer()) fail(where, "key '" + key + "' must be an integer");
    return v.get<std::int64_t>();
  }
  std::uint64_t hash(const Json& parent, const std::string& key, const std::string& where) const {
    const std::string hex = text(parent, key, where);
    try {
      return parse_hash_hex(hex);
    } catch (const InputError& e) {
      fail(where, "key '" + key + "': " + e.what());
    }
  }

 private:
  std::string file_;
};

Environment read_environment(const Reader& r, const Json& e, const std::string& where,
                             bool has_toptrace) {
  Environment env;
  if (has_toptrace) env.toptrace = r.text(e, "toptrace", where);
  env.mesa = r.text(e, "mesa", where);
  env.gl_renderer = r.text(e, "gl_renderer", where);
  env.gl_version = r.text(e, "gl_version", where);
  env.cpu_vendor = r.text(e, "cpu_vendor", where);
  env.backend = r.text(e, "backend", where);
  return env;
}

Baseline read_baseline(const Reader& r, const Json& b, const std::string& where) {
  Baseline out;
  out.width = static_cast<int>(r.integer(b, "width", where));
  out.height = static_cast<int>(r.integer(b, "height", where));
  if (out.width <= 0 || out.height <= 0) r.fail(where, "width and height must be positive");
  out.sha256 = r.text(b, "sha256", where);
  if (out.sha256.size() != 64) r.fail(where, "sha256 must have 64 hex digits");
  out.phash = r.hash(b, "phash", where);
  out.dhash = r.hash(b, "dhash", where);
  out.thumbnail = r.text(b, "thumbnail", where);
  return out;
}

// Version 1: one environment for the library and one baseline per entry, keyed "images",
// with the picture's source under "scene".
void read_version_1(const Reader& r, const Json& root, HashLibrary& library) {
  library.environments.push_back(
      read_environment(r, r.object(root, "environment", ""), "environment", false));
  for (const auto& [id, e] : r.object(root, "images", "").items()) {
    const std::string where = "images." + id;
    LibraryEntry entry;
    entry.file = r.text(e, "scene", where);
    entry.kind = r.text(e, "kind", where);
    entry.t = r.number(e, "t", where);
    if (e.contains("frame")) entry.frame = r.integer(e, "frame", where);
    entry.baselines.push_back(read_baseline(r, e, where));
    library.entries.emplace(id, std::move(entry));
  }
}

void read_version_2(const Reader& r, const Json& root, HashLibrary& library) {
  const Json& environments = r.array(root, "environments", "");
  for (std::size_t i = 0; i < environments.size(); ++i)
    library.environments.push_back(
        read_environment(r, environments[i], fmt::format("environments[{}]", i), true));
  for (const auto& [id, e] : r.object(root, "entries", "").items()) {
    const std::string where = "entries." + id;
    LibraryEntry entry;
    entry.file = r.text(e, "file", where);
    entry.kind = r.text(e, "kind", where);
    if (e.is_object() && e.contains("frame")) entry.frame = r.integer(e, "frame", where);
    if (e.is_object() && e.contains("t")) entry.t = r.number(e, "t", where);
    if (e.is_object() && e.contains("text")) entry.text = r.text(e, "text", where);
    const Json& baselines = r.array(e, "baselines", where);
    if (baselines.empty()) r.fail(where, "'baselines' is empty");
    for (std::size_t i = 0; i < baselines.size(); ++i) {
      const std::string at = fmt::format("{}.baselines[{}]", where, i);
      Baseline b = read_baseline(r, baselines[i], at);
      const std::int64_t env = r.integer(baselines[i], "environment", at);
      if (env < 0 || env >= static_cast<std::int64_t>(library.environments.size()))
        r.fail(at, fmt::format("environment {} is not in 'environments' (0..{})", env,
                               static_cast<std::int64_t>(library.environments.size()) - 1));
      b.environment = static_cast<int>(env);
      entry.baselines.push_back(std::move(b));
    }
    library.entries.emplace(id, std::move(entry));
  }
}

Json environment_json(const Environment& e) {
  return {{"toptrace", e.toptrace},       {"mesa", e.mesa},
          {"gl_renderer", e.gl_renderer}, {"gl_version", e.gl_version},
          {"cpu_vendor", e.cpu_vendor},   {"backend", e.backend}};
}

}  // namespace

HashLibrary read_hash_library(const std::filesystem::path& file) {
  const Reader r(file.string());
  std::ifstream in(file, std::ios::binary);
  if (!in || std::filesystem::is_directory(file)) r.fail("", "cannot read the hash library");
  std::stringstream buffer;
  buffer << in.rdbuf();
  Json root;
  try {
    root = Json::parse(buffer.str());
  } catch (const Json::parse_error& e) {
    r.fail("", std::string("not valid JSON: ") + e.what());
  }
  if (!root.is_object()) r.fail("", "expected a JSON object");
  HashLibrary library;
  const std::int64_t version = r.integer(root, "version", "");
  if (version > kHashLibraryVersion)
    r.fail("", fmt::format("library version {} was written by a newer toptrace; this one reads "
                           "versions {} to {}: update toptrace, or record the library again",
                           version, kOldestHashLibraryVersion, kHashLibraryVersion));
  if (version < kOldestHashLibraryVersion)
    r.fail("", fmt::format("unknown library version {}", version));
  library.version = static_cast<int>(version);
  if (version == 1) {
    read_version_1(r, root, library);
  } else {
    read_version_2(r, root, library);
  }
  return library;
}

std::string to_json(const HashLibrary& library) {
  Json environments = Json::array();
  for (const Environment& e : library.environments) environments.push_back(environment_json(e));
  Json entries = Json::object();
  for (const auto& [id, e] : library.entries) {
    Json entry = {{"file", e.file}, {"kind", e.kind}};
    if (e.t) entry["t"] = *e.t;
    if (e.frame >= 0) entry["frame"] = e.frame;
    if (e.text) entry["text"] = *e.text;
    Json baselines = Json::array();
    for (const Baseline& b : e.baselines)
      baselines.push_back({{"width", b.width},
                           {"height", b.height},
                           {"sha256", b.sha256},
                           {"phash", hash_hex(b.phash)},
                           {"dhash", hash_hex(b.dhash)},
                           {"thumbnail", b.thumbnail},
                           {"environment", b.environment}});
    entry["baselines"] = std::move(baselines);
    entries[id] = std::move(entry);
  }
  const Json root = {{"version", kHashLibraryVersion},
                     {"environments", std::move(environments)},
                     {"entries", std::move(entries)}};
  return root.dump(2) + "\n";
}

void write_hash_library(const std::filesystem::path& file, const HashLibrary& library) {
  write_file_atomically(file, [&](std::ostream& out) { out << to_json(library); });
}

std::vector<IdMatch> match_ids(const HashLibrary& library,
                               const std::vector<std::string>& current) {
  std::map<std::string, IdMatch> by_id;
  for (const auto& [id, entry] : library.entries) by_id[id].entry = &entry;
  for (std::size_t i = 0; i < current.size(); ++i) by_id[current[i]].current = i;
  std::vector<IdMatch> out;
  for (auto& [id, match] : by_id) {
    match.id = id;
    out.push_back(match);
  }
  return out;
}

int environment_index(HashLibrary& library, const Environment& environment) {
  for (std::size_t i = 0; i < library.environments.size(); ++i)
    if (library.environments[i] == environment) return static_cast<int>(i);
  library.environments.push_back(environment);
  return static_cast<int>(library.environments.size()) - 1;
}

std::filesystem::path thumbs_folder(const std::filesystem::path& library_file) {
  return library_file.parent_path() / (library_file.stem().string() + ".thumbs");
}

std::string thumbnail_path(const std::filesystem::path& library_file, const std::string& sha256) {
  return (std::filesystem::path(library_file.stem().string() + ".thumbs") / (sha256 + ".png"))
      .generic_string();
}

}  // namespace toptrace::media
