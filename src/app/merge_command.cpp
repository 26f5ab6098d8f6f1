#include "app/merge_command.hpp"

#include <CLI/CLI.hpp>
#include <memory>
#include <utility>

namespace toptrace::app {

void add_merge_command(CLI::App& root, Runner<MergeFlags> run) {
  auto f = std::make_shared<MergeFlags>();
  CLI::App* cmd = root.add_subcommand(
      "merge", "Join the segment MP4s of `render --segment I/N` into one MP4 (no re-encode)");
  cmd->add_option("output", f->output, "The joined MP4 (written atomically)")->required();
  cmd->add_option("segments", f->segments,
                  "Segment MP4s, in any order (each says which segment of which render it is)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_flag("-q,--quiet", f->quiet, "No summary line");
  cmd->footer(
      "Every segment of the render must be given once; segments of another render (another scene\n"
      "or other flags) are refused. The joined file decodes to the same frames as the animation\n"
      "rendered whole.\n"
      "Example:\n"
      "  for i in 1 2 3 4; do toptrace render S.toml --mp4 seg$i.mp4 --segment $i/4; done\n"
      "  toptrace merge out.mp4 seg*.mp4");
  run_on_parse<MergeFlags>(*cmd, f, std::move(run));
}

}  // namespace toptrace::app
