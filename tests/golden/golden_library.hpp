#pragma once
// The golden library is a media hash library (src/media/hash_library.hpp), the format
// `toptrace hash --record` writes: tests/golden/golden.json with committed thumbnails in
// tests/golden/thumbs/, one baseline per entry, checked by media::check_entry in exact mode (the
// SHA-256 too where the environment is the recorded one). This file only says where it is, how
// its entries are made and which thresholds the suite uses. Read by the golden test, written only
// by golden_update (scripts/update-golden.sh).
#include <filesystem>

#include "golden_entries.hpp"
#include "media/hash_check.hpp"
#include "media/hash_library.hpp"
#include "media/image_compare.hpp"
#include "util/image.hpp"

namespace toptrace::golden {

inline constexpr const char* kUpdateHint =
    "run scripts/update-golden.sh, look at what it says changed, and commit tests/golden/";

// tests/golden/ and tests/golden/golden.json under the source tree.
std::filesystem::path golden_dir(const std::filesystem::path& source_dir);
std::filesystem::path library_file(const std::filesystem::path& source_dir);

// The thresholds the golden suite uses (README "Thresholds"; evidence in
// golden_sensitivity_test.cpp and tests/media/golden_check_test.cpp).
media::GoldenTolerance golden_tolerance();

// Exact SHA-256 where the environment matches, perceptual always.
inline constexpr media::CheckMode kGoldenCheckMode = media::CheckMode::Exact;

// The library entry of a picture rendered for `spec`: its scene, kind, time and frame, and one
// baseline (environment 0) with the thumbnail thumbnail_name(spec.id).
media::LibraryEntry golden_entry(const EntrySpec& spec, const Image& image);

}  // namespace toptrace::golden
