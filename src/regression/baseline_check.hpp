#pragma once
// One picture against a library entry's baselines: the perceptual check (check_golden) always,
// the exact SHA-256 where it is asked for and the baseline's environment is the current one.
// `toptrace hash --check` and the golden tests both decide with check_entry.
#include <cstddef>
#include <string>
#include <vector>

#include "regression/hash_environment.hpp"
#include "regression/hash_library.hpp"
#include "regression/image_compare.hpp"
#include "regression/image_hash.hpp"
#include "util/image.hpp"

namespace toptrace::regression {

enum class CheckMode {
  Perceptual,  // hashes and thumbnail only: `hash --check`
  Exact,       // also equal SHA-256 where the environment matches: `--exact`, the golden tests
};

// What one entry got: the exact SHA-256 (with the perceptual check) or the perceptual one alone.
enum class CheckKind { Exact, Perceptual };
const char* check_kind_name(CheckKind kind);  // "exact", "perceptual"

// What a check needs of the picture under test, computed once for all its baselines.
struct PictureDigest {
  int width = 0;
  int height = 0;
  ImageHashes hashes;
  Image thumbnail;  // thumbnail(image, GoldenTolerance::thumbnail_side)
};
PictureDigest digest(const Image& image, int thumbnail_side = GoldenTolerance{}.thumbnail_side);

struct BaselineCheck {
  std::size_t baseline = 0;  // index into the entry's baselines
  CheckKind kind = CheckKind::Perceptual;
  bool pass = false;
  bool same_size = false;
  bool sha_equal = false;
  GoldenVerdict perceptual;  // filled when the sizes agree
  std::string message;       // what was found, with the numbers (also on pass)
};

// Whether the SHA-256 must be equal too, and why not.
enum class ShaRule {
  Required,          // exact check: same environment
  OtherEnvironment,  // exact check asked for, but the baseline was made elsewhere
  NotAsked,          // perceptual check
};
BaselineCheck check_baseline(const Baseline& baseline, const Image& baseline_thumbnail,
                             const PictureDigest& result, ShaRule sha_rule,
                             const GoldenTolerance& tolerance = {});

struct EntryCheck {
  bool pass = false;
  BaselineCheck best;         // the first baseline that passes, else the closest one
  std::size_t baselines = 0;  // how many the entry has
  std::string message;        // best.message, naming the baseline when there are several
};

// `thumbnails[i]` belongs to entry.baselines[i]; `recorded` are the library's environments.
// Exact mode requires the SHA-256 of a baseline whose environment exact_applies() to `now`.
EntryCheck check_entry(const LibraryEntry& entry, const std::vector<Image>& thumbnails,
                       const PictureDigest& result, CheckMode mode, const Environment& now,
                       const std::vector<Environment>& recorded,
                       const GoldenTolerance& tolerance = {});

}  // namespace toptrace::regression
