#include "app/hash_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>

#include "app/exit_codes.hpp"
#include "app/hash_library_command.hpp"
#include "media/image_compare.hpp"
#include "media/image_hash.hpp"
#include "media/png.hpp"
#include "util/error.hpp"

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
    const media::ImageHashes h = media::hash_image(image);
    if (json) {
      all.push_back({{"file", path},
                     {"width", image.width},
                     {"height", image.height},
                     {"sha256", h.sha256},
                     {"phash", media::hash_hex(h.phash)},
                     {"dhash", media::hash_hex(h.dhash)}});
    } else {
      out << "sha256:" << h.sha256 << " phash:" << media::hash_hex(h.phash)
          << " dhash:" << media::hash_hex(h.dhash) << " size:" << image.width << "x" << image.height
          << "  " << path << "\n";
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
  const media::ImageHashes ha = media::hash_image(a), hb = media::hash_image(b);
  const int dp = media::hamming_distance(ha.phash, hb.phash);
  const int dd = media::hamming_distance(ha.dhash, hb.dhash);
  const media::PixelDiff diff = media::compare(a, b, options.threshold);
  const media::GoldenVerdict golden =
      media::check_golden(b, ha.phash, ha.dhash, media::thumbnail(a));
  if (!options.diff_png.empty()) media::write_png(options.diff_png, diff.diff);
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
      << "phash distance: " << dp << " of 64 (" << media::hash_hex(ha.phash) << " vs "
      << media::hash_hex(hb.phash) << ")\n"
      << "dhash distance: " << dd << " of 64 (" << media::hash_hex(ha.dhash) << " vs "
      << media::hash_hex(hb.dhash) << ")\n"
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

void add_hash_command(CLI::App& root) {
  auto options = std::make_shared<HashOptions>();
  CLI::App* cmd = root.add_subcommand(
      "hash", "Exact and perceptual hashes of PNG images; record and check a folder's pictures");
  cmd->add_option("images", options->images,
                  "PNG files; with --record or --check the folders to hash");
  cmd->add_option("--format", options->format, "Output format")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  cmd->add_flag("--compare", options->compare,
                "Compare two images: hash distances and per-pixel differences");
  CLI::Option* threshold =
      cmd->add_option("--threshold", options->threshold,
                      "With --compare: a pixel differs when a channel differs by more than this; "
                      "with --check: the same for the pixels of the 160-px thumbnails")
          ->check(CLI::Range(0, 255))
          ->capture_default_str();
  cmd->add_option("--diff", options->diff_png,
                  "With --compare: write a diff PNG (grey, red where over the threshold)");
  cmd->add_option("--record", options->record,
                  "Hash every PNG (and the first, middle and last frame of every MP4) under the "
                  "folders into the hash library LIB (JSON), thumbnails in LIB.thumbs/")
      ->type_name("LIB");
  cmd->add_flag("--append", options->append,
                "With --record: keep LIB and add pictures unlike every baseline of their entry "
                "as further accepted baselines");
  cmd->add_option("--check", options->check,
                  "Check the pictures under the folders against the hash library LIB: exit 0 "
                  "all match, 1 one differs, is missing or is new, 2 bad input")
      ->type_name("LIB");
  cmd->add_flag("--exact", options->exact,
                "With --check: also require equal pixels (SHA-256) where the entry was recorded "
                "in this environment (toptrace, Mesa, GL renderer, CPU vendor)");
  cmd->add_option("--report", options->report,
                  "With --check: write an HTML report (baseline, result, diff) into this folder")
      ->type_name("OUT");
  cmd->footer(
      "sha256 hashes the decoded RGBA8 pixels (rows top-down), not the PNG bytes; phash (DCT)\n"
      "and dhash (gradient) are 64-bit perceptual hashes; see the README for the algorithms.\n"
      "Examples:\n"
      "  toptrace hash out/*.png --format json\n"
      "  toptrace hash --compare baseline.png result.png --threshold 8 --diff diff.png\n"
      "  toptrace hash --record ci/figures.json output\n"
      "  toptrace hash --check ci/figures.json output --report hash-report\n"
      "--check is perceptual (pHash and dHash distance <= 4, at most 0.1 % of thumbnail pixels\n"
      "more than --threshold levels off); --exact adds equal pixels where the environment is\n"
      "the recorded one. Accept a change: --record --append (another baseline) or --record.");
  cmd->callback([options, threshold] {
    HashOptions o = *options;
    o.threshold_given = threshold->count() > 0;
    if (const int code = run_hash(o, std::cout); code != kExitSuccess)
      throw CLI::RuntimeError(code);
  });
}

}  // namespace toptrace::app
