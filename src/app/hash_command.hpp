#pragma once
// `toptrace hash IMAGE... [--format text|json]` and `toptrace hash --compare A B`: exact and
// perceptual hashes of PNGs, and how two PNGs differ (algorithms: src/regression/image_hash.hpp).
// `toptrace hash --record LIB DIR...` and `toptrace hash --check LIB DIR...`: a hash library
// of the pictures under some folders, and those folders checked against it
// (hash_library_command.hpp, src/regression/library_record.hpp and folder_check.hpp). Its work
// (hash_command.cpp) runs in the drawing module.
#include <iosfwd>
#include <string>
#include <vector>

#include "app/command_spec.hpp"

namespace toptrace::app {

struct HashOptions {
  std::vector<std::string> images;  // PNG files; the folders with --record and --check
  std::string format = "text";      // "text" or "json"
  bool compare = false;             // compare images[0] with images[1]
  int threshold = 8;                // levels: a pixel differs when a channel differs by more
  bool threshold_given = false;     // --threshold was on the command line
  std::string diff_png;             // --compare: where to write the diff image ("" = nowhere)
  std::string record;               // --record LIB: write the hash library LIB
  bool append = false;              // --record: add pictures as further baselines
  std::string check;                // --check LIB: compare the folders with LIB
  bool exact = false;               // --check: exact SHA-256 where the environment matches
  std::string report;               // --check: HTML report folder ("" = none)
};

// What the command does, writing its report to `out`; returns the exit code (--check: 1 when an
// entry differs, is missing or is new). Throws InputError for unreadable PNGs, sizes that
// differ under --compare, a wrong number of images, flags of another mode, and (--record,
// --check) a bad library or folder or files under it that do not decode.
int run_hash(const HashOptions& options, std::ostream& out);

struct HashCommand : Command<HashOptions, RunsIn::DrawModule> {
  static CommandSpec<Flags> spec() {
    CommandSpec<Flags> c("hash",
                         "Exact and perceptual hashes of PNG images; record and "
                         "check a folder's pictures");
    c.add("images", &Flags::images, "PNG files; with --record or --check the folders to hash")
        .file_or_folder_path();
    c.add("--format", &Flags::format, "Output format").one_of({"text", "json"}).show_default();
    c.add("--compare", &Flags::compare,
          "Compare two images: hash distances and per-pixel differences");
    c.add("--threshold", &Flags::threshold,
          "With --compare: a pixel differs when a channel differs by more than this; with "
          "--check: the same for the pixels of the 160-px thumbnails")
        .range(0, 255)
        .show_default()
        .record_given(&Flags::threshold_given);
    c.add("--diff", &Flags::diff_png,
          "With --compare: write a diff PNG (grey, red where over the threshold)")
        .file_path();
    c.add("--record", &Flags::record,
          "Hash every PNG (and the first, middle and last frame of every MP4) under the folders "
          "into the hash library LIB (JSON), thumbnails in LIB.thumbs/")
        .type_name("LIB")
        .file_path();
    c.add("--append", &Flags::append,
          "With --record: keep LIB and add pictures unlike every baseline of their entry as "
          "further accepted baselines");
    c.add("--check", &Flags::check,
          "Check the pictures under the folders against the hash library LIB: exit 0 all "
          "match, 1 one differs, is missing or is new, 2 bad input")
        .type_name("LIB")
        .file_path();
    c.add("--exact", &Flags::exact,
          "With --check: also require equal pixels (SHA-256) where the entry was recorded in "
          "this environment (toptrace, Mesa, GL renderer, CPU vendor)");
    c.add("--report", &Flags::report,
          "With --check: write an HTML report (baseline, result, diff) into this folder")
        .type_name("OUT")
        .folder_path();
    c.footer =
        "sha256 hashes the decoded RGBA8 pixels (rows top-down), not the PNG bytes; phash (DCT)\n"
        "and dhash (gradient) are 64-bit perceptual hashes; see the README for the algorithms.\n"
        "Examples:\n"
        "  toptrace hash out/*.png --format json\n"
        "  toptrace hash --compare baseline.png result.png --threshold 8 --diff diff.png\n"
        "  toptrace hash --record ci/figures.json output\n"
        "  toptrace hash --check ci/figures.json output --report hash-report\n"
        "--check is perceptual (pHash and dHash distance <= 4, at most 0.1 % of thumbnail "
        "pixels\nmore than --threshold levels off); --exact adds equal pixels where the "
        "environment is\nthe recorded one. Accept a change: --record --append (another baseline) "
        "or --record.";
    return c;
  }

  // run_hash(flags, std::cout).
  static int run(const Flags& flags);
};

}  // namespace toptrace::app
