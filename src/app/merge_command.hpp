#pragma once
// `toptrace merge OUT SEGMENT...`: joins the segment MP4s of `render --segment I/N` into one MP4
// (remux, no re-encode).
namespace CLI {
class App;
}

namespace toptrace::app {

void add_merge_command(CLI::App& root);

}  // namespace toptrace::app
