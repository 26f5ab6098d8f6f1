#pragma once
// A hash library: for each guarded picture one or more accepted baselines (size, pixel SHA-256,
// pHash, dHash, a committed thumbnail) and the environments they were made in. The one format
// behind `toptrace hash --record/--check` and the project's own tests/golden/golden.json.
//
// JSON, version 2 (version 1, the golden library's first format, is read too):
//   {"version": 2,
//    "environments": [{"toptrace", "mesa", "gl_renderer", "gl_version", "cpu_vendor",
//                      "backend"}, ...],
//    "entries": {"<id>": {"file": "...", "kind": "...", "frame": k (optional),
//                         "t": s (optional), "text": "..." (optional),
//                         "baselines": [{"width", "height", "sha256", "phash", "dhash",
//                                        "thumbnail", "environment": index}, ...]}}}
// Thumbnail paths are relative to the library's folder. Entries are sorted by id, keys are
// written in this order, so a library diffs line by line.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "regression/hash_environment.hpp"
#include "util/image.hpp"

namespace toptrace::regression {

inline constexpr int kHashLibraryVersion = 2;
inline constexpr int kOldestHashLibraryVersion = 1;

struct Baseline {
  int width = 0;  // pixels
  int height = 0;
  std::string sha256;  // of the decoded RGBA8 pixels, see image_hash.hpp
  std::uint64_t phash = 0;
  std::uint64_t dhash = 0;
  std::string thumbnail;  // PNG, relative to the library's folder
  int environment = 0;    // index into HashLibrary::environments
  bool operator==(const Baseline&) const = default;
};

struct LibraryEntry {
  std::string file;         // where the picture comes from: "plots/a.png", "talk.mp4", a scene
  std::string kind;         // "png", "mp4" (a video frame); the golden library: "still", "frame"
  std::int64_t frame = -1;  // video or animation frame index, -1 for none
  std::optional<double> t;  // simulated time shown, s (the golden library)
  std::vector<Baseline> baselines;  // any one of them passing is a match; at least one
  // The golden library: every text the picture draws (labels, HUD, captions, titles), checked
  // exactly: a thumbnail is too small for the image check to see a wrong digit or sign.
  std::optional<std::string> text;
  bool operator==(const LibraryEntry&) const = default;
};

struct HashLibrary {
  int version = kHashLibraryVersion;  // as read; written as kHashLibraryVersion
  std::vector<Environment> environments;
  std::map<std::string, LibraryEntry> entries;  // by id, sorted
};

// Reads version 1 or 2, validated like a scene file. Throws InputError naming the file (and the
// key) when it cannot be read, is over 256 MiB, is not JSON, lacks a key, has a wrong type, a
// value out of range (sizes, an environment index), a string too long, a sha256 that is not 64
// lowercase hex digits, a thumbnail that is not a .png path inside the library's folder (no
// "..", not absolute), or a version this toptrace does not read ("written by a newer toptrace").
HashLibrary read_hash_library(const std::filesystem::path& file);
// The same for a library's text; `name` stands for the file in messages.
HashLibrary parse_hash_library(std::string_view text, const std::string& name);
// Version 2 JSON, two-space indented, newline at the end.
std::string to_json(const HashLibrary& library);
// Through a temporary file beside `file`, renamed when complete.
void write_hash_library(const std::filesystem::path& file, const HashLibrary& library);

// A baseline's thumbnail, read inside the library's folder without following a symbolic link
// there. InputError naming the file when it is missing, a link, or not a PNG.
Image read_thumbnail(const std::filesystem::path& library_file, const Baseline& baseline);

// The library's ids against the ids of the pictures there are now: every id of either once,
// sorted, with its entry (nullptr: a new picture) and its index in `current` (none: missing).
struct IdMatch {
  std::string id;
  const LibraryEntry* entry = nullptr;
  std::optional<std::size_t> current;
};
std::vector<IdMatch> match_ids(const HashLibrary& library, const std::vector<std::string>& current);

// The index of `environment` in the library, appended when new.
int environment_index(HashLibrary& library, const Environment& environment);

// The folder that holds a user library's thumbnails: "figures.json" -> "figures.thumbs".
std::filesystem::path thumbs_folder(const std::filesystem::path& library_file);
// A user library's thumbnail of a picture, relative to the library's folder, named by the
// picture's SHA-256 (equal pixels, equal thumbnail): "figures.thumbs/<sha256>.png". Named by
// content, a new thumbnail never overwrites one the library on disk still refers to.
std::string thumbnail_path(const std::filesystem::path& library_file, const std::string& sha256);

}  // namespace toptrace::regression
