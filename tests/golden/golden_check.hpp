#pragma once
// One golden entry against a fresh render: perceptual check always, exact SHA-256 only where
// the environment matches the one the library was made in.
#include <string>

#include "golden_library.hpp"
#include "media/image_compare.hpp"
#include "util/image.hpp"

namespace toptrace::golden {

// The thresholds the golden suite uses (README "Thresholds"; evidence in
// golden_sensitivity_test.cpp and tests/media/golden_check_test.cpp).
media::GoldenTolerance golden_tolerance();

struct EntryCheck {
  bool pass = false;
  media::GoldenVerdict perceptual;
  bool sha_equal = false;
  bool sha_required = false;
  std::string message;  // what was found, with the numbers (also on pass)
};

EntryCheck check_entry(const Entry& baseline, const Image& baseline_thumbnail, const Image& result,
                       bool environment_matches,
                       const media::GoldenTolerance& tolerance = golden_tolerance());

}  // namespace toptrace::golden
