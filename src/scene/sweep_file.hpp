#pragma once
// A sweep file: a scene and the values of some of its keys to vary, one job per combination
// (`toptrace sweep`). Each value goes through the scene's own validation when the sweep is read,
// so a bad value is refused at the line it was written on, with its key and its job.
//
//   scene = "../scenes/awakened_n10.toml"      # relative to the sweep file
//   combine = "product"                        # or "zip"
//   [vary]
//   "initial.psi_dot" = ["10 rev/s", "16 rev/s", "20 rev/s", "26 rev/s"]
//   "initial.theta_dot" = [0.1, 0.2]
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "scene/scene_variant.hpp"

namespace toptrace::scene {

struct SweepJob {
  std::size_t index = 0;                 // 0-based, in the order of the combinations
  std::string folder;                    // "job-0003": the job's folder in the output folder
  SceneVariant variant;                  // the keys and this job's values
  std::vector<std::string> values;       // each value as TOML text, in the sweep's key order
  std::vector<std::string> values_json;  // the same values as JSON text ("10 rev/s" as a string)
};

struct Sweep {
  std::filesystem::path file;   // the sweep file
  std::filesystem::path scene;  // the scene file, resolved against the sweep file's folder
  enum class Combine { Product, Zip } combine = Combine::Product;
  std::vector<std::string> keys;  // dotted scene keys, in the order written
  std::vector<SweepJob> jobs;     // product: the first key varies slowest
};

inline constexpr std::size_t kMaxSweepJobs = 100000;

// Reads and validates a sweep file and the scene of every job. InputError naming the sweep file,
// line and key (and the job, for a value its scene refuses): an empty sweep, a key the scene does
// not have, a value the scene would refuse, lists of different lengths with combine = "zip".
Sweep load_sweep(const std::filesystem::path& file);
// The same for a sweep file's text; `file` names it in messages and places it (its scene is
// relative to its folder). `max_jobs` below kMaxSweepJobs lets the fuzz target stay fast.
Sweep parse_sweep(std::string_view text, const std::filesystem::path& file,
                  std::size_t max_jobs = kMaxSweepJobs);

}  // namespace toptrace::scene
