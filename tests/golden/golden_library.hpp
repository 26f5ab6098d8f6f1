#pragma once
// The golden library: tests/golden/golden.json, one entry per guarded picture, with the exact
// and perceptual hashes and the environment the pictures were made in. Read by the golden test,
// written only by golden_update (scripts/update-golden.sh).
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

namespace toptrace::golden {

inline constexpr int kLibraryVersion = 1;

// What decides whether exact pixels can be expected to repeat.
struct Environment {
  std::string mesa;         // e.g. "22.3.6", from GL_VERSION ("4.5 (Core Profile) Mesa 22.3.6")
  std::string gl_renderer;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string gl_version;   // GL_VERSION
  std::string cpu_vendor;   // vendor_id of /proc/cpuinfo, e.g. "GenuineIntel"
  std::string backend;      // "osmesa" or "egl"
  bool operator==(const Environment&) const = default;
};

struct Entry {
  std::string scene;        // scene file relative to the source tree, e.g. "scenes/sleeping.toml"
  std::string kind;         // "still" or "frame"
  double t = 0;             // simulated time shown, s
  std::int64_t frame = -1;  // animation frame index (kind "frame")
  int width = 0;
  int height = 0;
  std::string sha256;  // of the decoded RGBA8 pixels, see media/image_hash.hpp
  std::uint64_t phash = 0;
  std::uint64_t dhash = 0;
  std::string thumbnail;  // relative to the library's folder, e.g. "thumbs/sleeping.still.png"
  bool operator==(const Entry&) const = default;
};

struct Library {
  int version = kLibraryVersion;
  Environment environment;
  std::map<std::string, Entry> images;  // by id, sorted so the file diffs well
};

// Throws RuntimeError naming the file on a missing file, bad JSON, a missing key or another
// version.
Library read_library(const std::filesystem::path& file);
// Pretty JSON with sorted keys and one entry per block, so updates diff line by line.
std::string to_json(const Library& library);
// Through a temporary file in the same folder, renamed when complete.
void write_library(const std::filesystem::path& file, const Library& library);

// "mesa 22.3.6, llvmpipe (...), GenuineIntel, osmesa": for messages.
std::string describe(const Environment& environment);

}  // namespace toptrace::golden
