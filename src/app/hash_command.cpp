// The work of `toptrace hash` (in the drawing module).
#include "app/hash_command.hpp"

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <ostream>

#include "app/exit_codes.hpp"
#include "app/hash_library_command.hpp"
#include "media/png.hpp"
#include "regression/image_compare.hpp"
#include "regression/image_hash.hpp"
#include "util/error.hpp"
#include "util/same_file.hpp"

namespace toptrace::app {
namespace {

using Json = nlohmann::ordered_json;  // keys in the order written

std::string fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

void print_hashes(const HashOptions& options, std::ostream& out) {
  const bool json = options.format == "json";
  Json all = Json::array();
  for (const std::string& path : options.images) {
    const Image image = media::read_png(path);
    const regression::ImageHashes h = regression::hash_image(image);
    if (json) {
      all.push_back({{"file", path},
                     {"width", image.width},
                     {"height", image.height},
                     {"sha256", h.sha256},
                     {"phash", regression::hash_hex(h.phash)},
                     {"dhash", regression::hash_hex(h.dhash)}});
    } else {
      out << "sha256:" << h.sha256 << " phash:" << regression::hash_hex(h.phash)
          << " dhash:" << regression::hash_hex(h.dhash) << " size:" << image.width << "x"
          << image.height << "  " << path << "\n";
    }
  }
  if (json) out << all.dump(2) << "\n";
}

void print_comparison(const HashOptions& options, std::ostream& out) {
  require_input(options.images.size() == 2, "hash --compare needs exactly two images, got " +
                                                std::to_string(options.images.size()));
  const std::string &path_a = options.images[0], &path_b = options.images[1];
  const Image a = media::read_png(path_a), b = media::read_png(path_b);
  require_input(a.width == b.width && a.height == b.height,
                "cannot compare " + path_a + " (" + std::to_string(a.width) + "x" +
                    std::to_string(a.height) + ") with " + path_b + " (" + std::to_string(b.width) +
                    "x" + std::to_string(b.height) + "): sizes differ");
  const regression::ImageHashes ha = regression::hash_image(a), hb = regression::hash_image(b);
  // Bits either picture is sure of (image_hash.hpp): noise no one sees moves neither distance.
  const int dp = regression::perceptual_distance(ha.phash, ha.phash_sure | hb.phash_sure, hb.phash);
  const int dd = regression::perceptual_distance(ha.dhash, ha.dhash_sure | hb.dhash_sure, hb.dhash);
  const regression::PixelDiff diff = regression::compare(a, b, options.threshold);
  const regression::GoldenVerdict golden =
      regression::check_golden(b, ha.phash, ha.dhash, media::thumbnail(a));
  if (!options.diff_png.empty()) {
    refuse_output_among_inputs(options.diff_png, {path_a, path_b}, "--diff");
    media::write_png(options.diff_png, diff.diff);
  }
  const double percent = 100.0 * static_cast<double>(diff.pixels_over) / diff.pixels;
  if (options.format == "json") {
    const Json result = {{"a", path_a},
                         {"b", path_b},
                         {"width", a.width},
                         {"height", a.height},
                         {"identical", ha.sha256 == hb.sha256},
                         {"phash_distance", dp},
                         {"dhash_distance", dd},
                         {"max_abs_diff", diff.max_abs_diff},
                         {"rms", diff.rms},
                         {"threshold", diff.threshold},
                         {"pixels_over", diff.pixels_over},
                         {"pixels", diff.pixels},
                         {"golden_pass", golden.pass},
                         {"golden_reason", golden.reason}};
    out << result.dump(2) << "\n";
    return;
  }
  out << path_a << " vs " << path_b << " (" << a.width << "x" << a.height << ")\n"
      << "identical pixels: " << (ha.sha256 == hb.sha256 ? "yes" : "no") << "\n"
      << "phash distance: " << dp << " of 64 (" << regression::hash_hex(ha.phash) << " vs "
      << regression::hash_hex(hb.phash) << ")\n"
      << "dhash distance: " << dd << " of 64 (" << regression::hash_hex(ha.dhash) << " vs "
      << regression::hash_hex(hb.dhash) << ")\n"
      << "max channel difference: " << diff.max_abs_diff << " levels\n"
      << "rms difference: " << fixed(diff.rms, 4) << " levels\n"
      << "pixels over threshold " << diff.threshold << ": " << diff.pixels_over << " of "
      << diff.pixels << " (" << fixed(percent, 3) << "%)\n"
      << "golden check: " << (golden.pass ? "pass" : "fail: " + golden.reason) << "\n";
  if (!options.diff_png.empty()) out << "diff image: " << options.diff_png << "\n";
}

}  // namespace

int run_hash(const HashOptions& options, std::ostream& out) {
  const bool record = !options.record.empty(), check = !options.check.empty();
  require_input(int(options.compare) + int(record) + int(check) <= 1,
                "--compare, --record and --check are different modes: give one of them");
  require_input(!options.append || record, "--append needs --record");
  require_input(!options.exact || check, "--exact needs --check");
  require_input(options.report.empty() || check, "--report needs --check");
  require_input(!options.threshold_given || options.compare || check,
                "--threshold needs --compare or --check");
  require_input(options.format == "text" || options.format == "json",
                "--format must be text or json, got '" + options.format + "'");
  require_input(options.diff_png.empty() || options.compare, "--diff needs --compare");
  if (record || check) {
    require_input(options.format == "text",
                  "--format json is not available with --record or --check");
    require_input(!options.images.empty(),
                  std::string(record ? "--record" : "--check") + " needs at least one folder");
    return record ? run_hash_record(options, out) : run_hash_check(options, out);
  }
  require_input(!options.images.empty(), "hash needs at least one PNG file");
  if (options.compare) {
    print_comparison(options, out);
  } else {
    print_hashes(options, out);
  }
  return kExitSuccess;
}

int HashCommand::run(const HashOptions& options) {
  return run_hash(options, std::cout);
}

}  // namespace toptrace::app
