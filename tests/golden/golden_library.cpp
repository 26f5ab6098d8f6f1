#include "golden_library.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

#include "media/image_hash.hpp"
#include "mini_json.hpp"
#include "util/error.hpp"

namespace toptrace::golden {
namespace {

using test::Json;

const Json& member(const Json& object, const std::string& key, Json::Type type,
                   const std::string& where) {
  const auto it = object.object.find(key);
  if (it == object.object.end()) throw RuntimeError(where + ": missing key '" + key + "'");
  if (it->second.type != type) throw RuntimeError(where + ": key '" + key + "' has the wrong type");
  return it->second;
}

std::string text(const Json& object, const std::string& key, const std::string& where) {
  return member(object, key, Json::Type::String, where).string;
}

double number(const Json& object, const std::string& key, const std::string& where) {
  return member(object, key, Json::Type::Number, where).number;
}

int integer(const Json& object, const std::string& key, const std::string& where) {
  const double v = number(object, key, where);
  if (v != std::floor(v)) throw RuntimeError(where + ": key '" + key + "' is not an integer");
  return static_cast<int>(v);
}

// JSON string literal; our strings are printable ASCII, but quote and escape anyway.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<int>(c));
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace

Library read_library(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw RuntimeError(file.string() + ": cannot read the golden library");
  std::stringstream buffer;
  buffer << in.rdbuf();
  Json root;
  try {
    root = test::parse_json(buffer.str());
  } catch (const std::exception& e) {
    throw RuntimeError(file.string() + ": not valid JSON: " + e.what());
  }
  const std::string where = file.string();
  if (root.type != Json::Type::Object) throw RuntimeError(where + ": expected a JSON object");
  Library library;
  library.version = integer(root, "version", where);
  if (library.version != kLibraryVersion)
    throw RuntimeError(fmt::format("{}: version {}, this test reads version {}", where,
                                   library.version, kLibraryVersion));
  const Json& env = member(root, "environment", Json::Type::Object, where);
  const std::string env_where = where + ": environment";
  library.environment = {text(env, "mesa", env_where), text(env, "gl_renderer", env_where),
                         text(env, "gl_version", env_where), text(env, "cpu_vendor", env_where),
                         text(env, "backend", env_where)};
  for (const auto& [id, e] : member(root, "images", Json::Type::Object, where).object) {
    const std::string at = where + ": images." + id;
    if (e.type != Json::Type::Object) throw RuntimeError(at + ": expected an object");
    Entry entry;
    entry.scene = text(e, "scene", at);
    entry.kind = text(e, "kind", at);
    entry.t = number(e, "t", at);
    entry.frame = e.object.count("frame") ? integer(e, "frame", at) : -1;
    entry.width = integer(e, "width", at);
    entry.height = integer(e, "height", at);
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
  std::string out = fmt::format(
      "{{\n  \"version\": {},\n  \"environment\": {{\n    \"mesa\": {},\n    \"gl_renderer\": {},\n"
      "    \"gl_version\": {},\n    \"cpu_vendor\": {},\n    \"backend\": {}\n  }},\n"
      "  \"images\": {{",
      library.version, quoted(env.mesa), quoted(env.gl_renderer), quoted(env.gl_version),
      quoted(env.cpu_vendor), quoted(env.backend));
  bool first = true;
  for (const auto& [id, e] : library.images) {
    out += first ? "\n" : ",\n";
    first = false;
    out += fmt::format("    {}: {{\n      \"scene\": {},\n      \"kind\": {},\n      \"t\": {},\n",
                       quoted(id), quoted(e.scene), quoted(e.kind), e.t);
    if (e.frame >= 0) out += fmt::format("      \"frame\": {},\n", e.frame);
    out += fmt::format(
        "      \"width\": {},\n      \"height\": {},\n      \"sha256\": {},\n      \"phash\": {},\n"
        "      \"dhash\": {},\n      \"thumbnail\": {}\n    }}",
        e.width, e.height, quoted(e.sha256), quoted(media::hash_hex(e.phash)),
        quoted(media::hash_hex(e.dhash)), quoted(e.thumbnail));
  }
  out += library.images.empty() ? "}\n}\n" : "\n  }\n}\n";
  return out;
}

void write_library(const std::filesystem::path& file, const Library& library) {
  const std::filesystem::path tmp = file.string() + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << to_json(library);
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw RuntimeError(tmp.string() + ": cannot write the golden library");
    }
  }
  std::filesystem::rename(tmp, file);
}

std::string describe(const Environment& e) {
  return fmt::format("Mesa {}, {}, {}, {}", e.mesa.empty() ? "?" : e.mesa, e.gl_renderer,
                     e.cpu_vendor, e.backend);
}

}  // namespace toptrace::golden
