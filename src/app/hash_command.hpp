#pragma once
// `toptrace hash IMAGE... [--format text|json]` and `toptrace hash --compare A B`: exact and
// perceptual hashes of PNGs, and how two PNGs differ (algorithms: src/regression/image_hash.hpp).
// `toptrace hash --record LIB DIR...` and `toptrace hash --check LIB DIR...`: a hash library
// of the pictures under some folders, and those folders checked against it
// (hash_library_command.hpp, src/regression/library_record.hpp and folder_check.hpp). The options
// are defined in the executable (hash_command.cpp), the work is done in the drawing module
// (run_hash.cpp).
#include <iosfwd>
#include <string>
#include <vector>

#include "app/command_runner.hpp"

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

// Registers `hash` on `root`; `run` does the work.
void add_hash_command(CLI::App& root, Runner<HashOptions> run);

// run_hash(options, std::cout) (in toptrace-draw.so and the tests).
int run_command(const HashOptions& options);

// What the command does, writing its report to `out`; returns the exit code (--check: 1 when an
// entry differs, is missing or is new). Throws InputError for unreadable PNGs, sizes that
// differ under --compare, a wrong number of images, flags of another mode, and (--record,
// --check) a bad library or folder or files under it that do not decode.
int run_hash(const HashOptions& options, std::ostream& out);

}  // namespace toptrace::app
