#include "app/hash_command.hpp"

#include <CLI/CLI.hpp>
#include <memory>
#include <utility>

#include "app/exit_codes.hpp"

namespace toptrace::app {

void add_hash_command(CLI::App& root, Runner<HashOptions> run) {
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
  cmd->callback([options, threshold, run = std::move(run)] {
    HashOptions o = *options;
    o.threshold_given = threshold->count() > 0;
    if (const int code = run(o); code != kExitSuccess) throw CLI::RuntimeError(code);
  });
}

}  // namespace toptrace::app
