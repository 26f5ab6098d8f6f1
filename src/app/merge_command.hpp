#pragma once
// `toptrace merge OUT SEGMENT...`: joins the segment MP4s of `render --segment I/N` into one MP4
// (remux, no re-encode). Its work (merge_command.cpp) runs in the drawing module.
#include <string>
#include <vector>

#include "app/command_spec.hpp"

namespace toptrace::app {

struct MergeFlags {
  std::string output;
  std::vector<std::string> segments;
  bool quiet = false;
};

struct MergeCommand : Command<MergeFlags, RunsIn::DrawModule> {
  static CommandSpec<Flags> spec() {
    CommandSpec<Flags> c("merge",
                         "Join the segment MP4s of `render --segment I/N` into "
                         "one MP4 (no re-encode)");
    c.add("output", &Flags::output, "The joined MP4 (written atomically)").required().file_path();
    c.add("segments", &Flags::segments,
          "Segment MP4s, in any order (each says which segment of which render it is)")
        .required()
        .existing_file();
    c.add("-q,--quiet", &Flags::quiet, "No summary line");
    c.footer =
        "Every segment of the render must be given once; segments of another render (another "
        "scene\nor other flags) are refused. The joined file decodes to the same frames as the "
        "animation\nrendered whole.\n"
        "Example:\n"
        "  for i in 1 2 3 4; do toptrace render S.toml --mp4 seg$i.mp4 --segment $i/4; done\n"
        "  toptrace merge out.mp4 seg*.mp4";
    return c;
  }

  // Joins the segments (libav). Returns the exit code; throws InputError for missing, duplicate,
  // foreign or untagged segments.
  static int run(const Flags& flags);
};

}  // namespace toptrace::app
