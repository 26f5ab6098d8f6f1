// The work of `toptrace merge` (in the drawing module).
#include "app/merge_command.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app/exit_codes.hpp"
#include "media/mp4_segments.hpp"

namespace toptrace::app {

int MergeCommand::run(const MergeFlags& f) {
  const std::vector<std::filesystem::path> segments(f.segments.begin(), f.segments.end());
  const media::MergeResult r = media::merge_segments(f.output, segments);
  if (!f.quiet)
    std::cerr << fmt::format("merge: wrote {} ({} segments, {} frames, {:.3f} s)\n", f.output,
                             r.segments, r.frames, r.seconds);
  return kExitSuccess;
}

}  // namespace toptrace::app
