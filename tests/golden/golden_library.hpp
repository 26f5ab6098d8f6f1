#pragma once
// The golden library is a hash library (src/regression/hash_library.hpp), the format
// `toptrace hash --record` writes: tests/golden/golden.json with committed thumbnails in
// tests/golden/thumbs/, one baseline per entry, checked by regression::check_entry in exact mode
// (the SHA-256 too where the environment is the recorded one). This file only says where it is, how
// its entries are made and which thresholds the suite uses. Read by the golden test, written only
// by golden_update (scripts/update-golden.sh).
#include <filesystem>
#include <optional>
#include <string>

#include "golden_entries.hpp"
#include "regression/baseline_check.hpp"
#include "regression/hash_library.hpp"
#include "regression/image_compare.hpp"
#include "util/image.hpp"

namespace toptrace::golden {

inline constexpr const char* kUpdateHint =
    "run scripts/update-golden.sh, look at what it says changed, and commit tests/golden/";

// tests/golden/ and tests/golden/golden.json under the source tree.
std::filesystem::path golden_dir(const std::filesystem::path& source_dir);
std::filesystem::path library_file(const std::filesystem::path& source_dir);

// The thresholds the golden suite uses (README "Thresholds"; evidence in
// golden_sensitivity_test.cpp and tests/regression/golden_check_test.cpp).
regression::GoldenTolerance golden_tolerance();

// Exact SHA-256 where the environment matches, perceptual always.
inline constexpr regression::CheckMode kGoldenCheckMode = regression::CheckMode::Exact;

// The library entry of a picture rendered for `spec`: its scene, kind, time and frame, and one
// baseline (environment 0) with the thumbnail thumbnail_name(spec.id).
// `text`: every text the picture draws (SceneFrames::text_of), stored to be checked exactly.
regression::LibraryEntry golden_entry(const EntrySpec& spec, const Image& image,
                                      const std::optional<std::string>& text = std::nullopt);

// The text check: empty when the recorded text and the picture's are the same string, else a
// message naming the first line that differs with both versions ("text line 3: recorded
// \"φ̇ = 0.419 rev/s\", now \"φ̇ = -0.419 rev/s\""), or saying which one has none.
std::string text_problem(const std::optional<std::string>& recorded,
                         const std::optional<std::string>& now);

}  // namespace toptrace::golden
