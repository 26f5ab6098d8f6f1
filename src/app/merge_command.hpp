#pragma once
// `toptrace merge OUT SEGMENT...`: joins the segment MP4s of `render --segment I/N` into one MP4
// (remux, no re-encode). The options are defined in the executable (merge_command.cpp), the work
// is done in the drawing module (run_merge.cpp).
#include <string>
#include <vector>

#include "app/command_runner.hpp"

namespace toptrace::app {

struct MergeFlags {
  std::string output;
  std::vector<std::string> segments;
  bool quiet = false;
};

// Registers `merge` on `root`; `run` does the work.
void add_merge_command(CLI::App& root, Runner<MergeFlags> run);

// Joins the segments (libav: in toptrace-draw.so and the tests). Returns the exit code; throws
// InputError for missing, duplicate, foreign or untagged segments.
int run_command(const MergeFlags& flags);

}  // namespace toptrace::app
