#include "regression/hash_library.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "media/png.hpp"
#include "regression/image_hash.hpp"
#include "util/atomic_file.hpp"
#include "util/confined_dir.hpp"
#include "util/error.hpp"
#include "util/json_input.hpp"

namespace toptrace::regression {
namespace {

using Json = nlohmann::ordered_json;  // keys in the order written: the file diffs well

// A library is input like a scene file (anyone may hand one over): every field has a type, a
// range and a length, and a thumbnail is a PNG path inside the library's folder.
constexpr std::size_t kMaxLibraryBytes = std::size_t{256} << 20;
constexpr std::size_t kMaxEntries = 1'000'000;
constexpr std::size_t kMaxBaselines = 1000;
constexpr std::size_t kMaxEnvironments = 1000;
constexpr std::size_t kMaxIdBytes = 1024;
constexpr std::size_t kMaxFieldBytes = 1024;
constexpr std::size_t kMaxTextBytes = std::size_t{1} << 20;
constexpr std::int64_t kMaxSide = 65535;
constexpr std::int64_t kMaxFrame = 1'000'000'000;

std::string text(const JsonInput& r, const Json& parent, const std::string& key,
                 const std::string& where) {
  return r.text(parent, key, where, kMaxFieldBytes);
}

std::uint64_t hash(const JsonInput& r, const Json& parent, const std::string& key,
                   const std::string& where) {
  const std::string hex = r.text(parent, key, where, 64);
  try {
    return parse_hash_hex(hex);
  } catch (const InputError& e) {
    r.fail(where, "key '" + key + "': " + e.what());
  }
}

Environment read_environment(const JsonInput& r, const Json& e, const std::string& where,
                             bool has_toptrace) {
  Environment env;
  if (has_toptrace) env.toptrace = text(r, e, "toptrace", where);
  env.mesa = text(r, e, "mesa", where);
  env.gl_renderer = text(r, e, "gl_renderer", where);
  env.gl_version = text(r, e, "gl_version", where);
  env.cpu_vendor = text(r, e, "cpu_vendor", where);
  env.backend = text(r, e, "backend", where);
  return env;
}

Baseline read_baseline(const JsonInput& r, const Json& b, const std::string& where) {
  Baseline out;
  if (!b.is_object()) r.fail(where, "expected an object");
  out.width = static_cast<int>(r.integer(b, "width", where, 1, kMaxSide));
  out.height = static_cast<int>(r.integer(b, "height", where, 1, kMaxSide));
  if (static_cast<std::int64_t>(out.width) * out.height > media::kMaxPngPixels)
    r.fail(where, fmt::format("{}x{} pixels, expected at most {}", out.width, out.height,
                              media::kMaxPngPixels));
  const Json& sha = r.member(b, "sha256", where);
  if (!sha.is_string() || sha.get_ref<const std::string&>().size() != 64)
    r.fail(where, "sha256 must have 64 hex digits");
  out.sha256 = r.hex(b, "sha256", where, 64);
  out.phash = hash(r, b, "phash", where);
  out.dhash = hash(r, b, "dhash", where);
  out.thumbnail = r.relative_path(b, "thumbnail", where);
  if (!out.thumbnail.ends_with(".png"))
    r.fail(where, "key 'thumbnail': found \"" + out.thumbnail + "\", expected a .png file");
  return out;
}

// An entry's id names a picture (a path relative to its folder, "#frameN" for a video frame):
// printed and made into report file names, so bounded and free of control characters.
void check_id(const JsonInput& r, const std::string& id, const std::string& where) {
  const bool control = std::any_of(id.begin(), id.end(), [](char c) {
    return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
  });
  if (id.empty() || id.size() > kMaxIdBytes || control)
    r.fail(where, fmt::format("an entry's id must be 1 to {} bytes without control characters",
                              kMaxIdBytes));
}

// Version 1: one environment for the library and one baseline per entry, keyed "images",
// with the picture's source under "scene".
void read_version_1(const JsonInput& r, const Json& root, HashLibrary& library) {
  library.environments.push_back(
      read_environment(r, r.object(root, "environment", ""), "environment", false));
  const Json& images = r.object(root, "images", "");
  if (images.size() > kMaxEntries) r.fail("images", "too many entries");
  for (const auto& [id, e] : images.items()) {
    const std::string where = "images." + id;
    check_id(r, id, "images");
    LibraryEntry entry;
    entry.file = text(r, e, "scene", where);
    entry.kind = text(r, e, "kind", where);
    entry.t = r.number(e, "t", where);
    if (e.contains("frame")) entry.frame = r.integer(e, "frame", where, 0, kMaxFrame);
    entry.baselines.push_back(read_baseline(r, e, where));
    library.entries.emplace(id, std::move(entry));
  }
}

void read_version_2(const JsonInput& r, const Json& root, HashLibrary& library) {
  const Json& environments = r.array(root, "environments", "", kMaxEnvironments);
  for (std::size_t i = 0; i < environments.size(); ++i)
    library.environments.push_back(
        read_environment(r, environments[i], fmt::format("environments[{}]", i), true));
  const Json& entries = r.object(root, "entries", "");
  if (entries.size() > kMaxEntries)
    r.fail("entries", fmt::format("{} entries, expected at most {}", entries.size(), kMaxEntries));
  for (const auto& [id, e] : entries.items()) {
    const std::string where = "entries." + id;
    check_id(r, id, "entries");
    LibraryEntry entry;
    entry.file = text(r, e, "file", where);
    entry.kind = text(r, e, "kind", where);
    if (e.is_object() && e.contains("frame"))
      entry.frame = r.integer(e, "frame", where, 0, kMaxFrame);
    if (e.is_object() && e.contains("t")) entry.t = r.number(e, "t", where);
    if (e.is_object() && e.contains("text")) entry.text = r.text(e, "text", where, kMaxTextBytes);
    const Json& baselines = r.array(e, "baselines", where, kMaxBaselines);
    if (baselines.empty()) r.fail(where, "'baselines' is empty");
    for (std::size_t i = 0; i < baselines.size(); ++i) {
      const std::string at = fmt::format("{}.baselines[{}]", where, i);
      Baseline b = read_baseline(r, baselines[i], at);
      const std::int64_t env = r.integer(baselines[i], "environment", at, INT32_MIN, INT32_MAX);
      if (env < 0 || env >= static_cast<std::int64_t>(library.environments.size()))
        r.fail(at, fmt::format("environment {} is not in 'environments' (0..{})", env,
                               static_cast<std::int64_t>(library.environments.size()) - 1));
      b.environment = static_cast<int>(env);
      entry.baselines.push_back(std::move(b));
    }
    library.entries.emplace(id, std::move(entry));
  }
}

HashLibrary read_library(const JsonInput& r) {
  const Json& root = r.root();
  HashLibrary library;
  const std::int64_t version = r.integer(root, "version", "", INT32_MIN, INT32_MAX);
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

Json environment_json(const Environment& e) {
  return {{"toptrace", e.toptrace},       {"mesa", e.mesa},
          {"gl_renderer", e.gl_renderer}, {"gl_version", e.gl_version},
          {"cpu_vendor", e.cpu_vendor},   {"backend", e.backend}};
}

}  // namespace

HashLibrary read_hash_library(const std::filesystem::path& file) {
  return read_library(JsonInput::read(file, kMaxLibraryBytes, "hash library"));
}

HashLibrary parse_hash_library(std::string_view text, const std::string& name) {
  return read_library(JsonInput(text, name));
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

Image read_thumbnail(const std::filesystem::path& library_file, const Baseline& baseline) {
  const std::filesystem::path folder =
      library_file.parent_path().empty() ? "." : library_file.parent_path();
  const std::filesystem::path shown = folder / baseline.thumbnail;
  const std::string bytes =
      read_confined_file(folder, baseline.thumbnail, shown, std::size_t{256} << 20);
  return media::decode_png({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()},
                           shown.string());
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

}  // namespace toptrace::regression
