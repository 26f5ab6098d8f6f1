#include "golden_library.hpp"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "media/image_hash.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"

namespace toptrace::golden {
namespace {

using Json = nlohmann::ordered_json;  // keys in the order written: the file diffs well

const Json& member(const Json& object, const std::string& key, Json::value_t type,
                   const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end()) throw RuntimeError(where + ": missing key '" + key + "'");
  const bool number = type == Json::value_t::number_float && it->is_number();
  if (it->type() != type && !number)
    throw RuntimeError(where + ": key '" + key + "' has the wrong type");
  return *it;
}

std::string text(const Json& object, const std::string& key, const std::string& where) {
  return member(object, key, Json::value_t::string, where).get<std::string>();
}

double number(const Json& object, const std::string& key, const std::string& where) {
  return member(object, key, Json::value_t::number_float, where).get<double>();
}

std::int64_t integer(const Json& object, const std::string& key, const std::string& where) {
  const Json& v = member(object, key, Json::value_t::number_float, where);
  if (!v.is_number_integer()) throw RuntimeError(where + ": key '" + key + "' is not an integer");
  return v.get<std::int64_t>();
}

}  // namespace

Library read_library(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw RuntimeError(file.string() + ": cannot read the golden library");
  std::stringstream buffer;
  buffer << in.rdbuf();
  Json root;
  try {
    root = Json::parse(buffer.str());
  } catch (const Json::parse_error& e) {
    throw RuntimeError(file.string() + ": not valid JSON: " + e.what());
  }
  const std::string where = file.string();
  if (!root.is_object()) throw RuntimeError(where + ": expected a JSON object");
  Library library;
  library.version = static_cast<int>(integer(root, "version", where));
  if (library.version != kLibraryVersion)
    throw RuntimeError(fmt::format("{}: version {}, this test reads version {}", where,
                                   library.version, kLibraryVersion));
  const Json& env = member(root, "environment", Json::value_t::object, where);
  const std::string env_where = where + ": environment";
  library.environment = {text(env, "mesa", env_where), text(env, "gl_renderer", env_where),
                         text(env, "gl_version", env_where), text(env, "cpu_vendor", env_where),
                         text(env, "backend", env_where)};
  for (const auto& [id, e] : member(root, "images", Json::value_t::object, where).items()) {
    const std::string at = where + ": images." + id;
    if (!e.is_object()) throw RuntimeError(at + ": expected an object");
    Entry entry;
    entry.scene = text(e, "scene", at);
    entry.kind = text(e, "kind", at);
    entry.t = number(e, "t", at);
    entry.frame = e.contains("frame") ? integer(e, "frame", at) : -1;
    entry.width = static_cast<int>(integer(e, "width", at));
    entry.height = static_cast<int>(integer(e, "height", at));
    entry.sha256 = text(e, "sha256", at);
    try {
      entry.phash = media::parse_hash_hex(text(e, "phash", at));
      entry.dhash = media::parse_hash_hex(text(e, "dhash", at));
    } catch (const std::exception& error) {
      throw RuntimeError(at + ": " + error.what());
    }
    entry.thumbnail = text(e, "thumbnail", at);
    library.images.emplace(id, std::move(entry));
  }
  return library;
}

std::string to_json(const Library& library) {
  const Environment& env = library.environment;
  Json images = Json::object();
  for (const auto& [id, e] : library.images) {
    Json entry = {{"scene", e.scene}, {"kind", e.kind}, {"t", e.t}};
    if (e.frame >= 0) entry["frame"] = e.frame;
    entry["width"] = e.width;
    entry["height"] = e.height;
    entry["sha256"] = e.sha256;
    entry["phash"] = media::hash_hex(e.phash);
    entry["dhash"] = media::hash_hex(e.dhash);
    entry["thumbnail"] = e.thumbnail;
    images[id] = std::move(entry);
  }
  const Json root = {{"version", library.version},
                     {"environment",
                      {{"mesa", env.mesa},
                       {"gl_renderer", env.gl_renderer},
                       {"gl_version", env.gl_version},
                       {"cpu_vendor", env.cpu_vendor},
                       {"backend", env.backend}}},
                     {"images", std::move(images)}};
  return root.dump(2) + "\n";
}

void write_library(const std::filesystem::path& file, const Library& library) {
  write_file_atomically(file, [&](std::ostream& out) { out << to_json(library); });
}

std::string describe(const Environment& e) {
  return fmt::format("Mesa {}, {}, {}, {}", e.mesa.empty() ? "?" : e.mesa, e.gl_renderer,
                     e.cpu_vendor, e.backend);
}

}  // namespace toptrace::golden
