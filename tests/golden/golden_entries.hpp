#pragma once
// Which pictures the golden library guards: for every scene under scenes/ and
// tests/golden/scenes/ a still at its first png output time (the duration when it has none)
// and, when it writes an animation (mp4 or frames), its first, middle and last frames.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace toptrace::scene {
struct Scene;
}

namespace toptrace::golden {

struct EntrySpec {
  std::string id;           // "<stem>.still", "<stem>.frame<k>"; test scenes' stems start "golden-"
  std::string scene;        // relative to the source tree, '/' separated
  std::string kind;         // "still" or "frame"
  double t = 0;             // simulated time, s
  std::int64_t frame = -1;  // animation frame index (kind "frame")
  std::string error;        // non-empty when the scene could not be read: the entry cannot be made
};

// scenes/*.toml and tests/golden/scenes/*.toml under `source_dir`, sorted.
std::vector<std::filesystem::path> golden_scene_files(const std::filesystem::path& source_dir);

// The entries of one parsed scene (`relative`: its path as stored in the library).
std::vector<EntrySpec> entries_of(const scene::Scene& scene, const std::string& relative);

// Every entry of every scene file; a scene that does not load gives one entry with `error` set.
std::vector<EntrySpec> all_entries(const std::filesystem::path& source_dir);

// The animation's frame count and frame times (options::frame_count, options::frame_time).
std::int64_t animation_frame_count(const scene::Scene& scene);
double animation_frame_time(const scene::Scene& scene, std::int64_t k);

// How far a scene is simulated: the latest time any of its outputs (scene::latest_output_time,
// as `toptrace render` plans it) or golden entries shows.
double simulated_until(const scene::Scene& scene);

// Thumbnail path of an entry, relative to tests/golden/.
std::string thumbnail_name(const std::string& id);

}  // namespace toptrace::golden
