#pragma once
// `toptrace render`: stills and animations of a scene, from its [[output]] list or the flags.
// The options are defined in the executable (render_command.cpp), the work is done in the drawing
// module (run_render.cpp).
#include <optional>
#include <string>
#include <vector>

#include "app/command_runner.hpp"

namespace toptrace::app {

struct RenderFlags {
  std::vector<std::string> scenes;
  std::string output_dir = "output";
  CLI::Option* output_dir_option = nullptr;  // given: --png/--mp4/--frames/--gltf paths go inside
  std::string png;
  std::string at;  // "0.6", "0.6 s", "600 ms"
  std::string mp4;
  std::string frames;
  std::string gltf;  // the motion as a binary glTF (.glb)
  std::string size;  // "1280x720"
  std::optional<double> fps;
  std::string duration;
  std::optional<double> speed;
  std::string shutter;       // "180", "180 deg", "0"
  std::string plot;          // "theta,energy_error", "none"
  std::string side_by_side;  // the MP4 of two scenes side by side
  std::string backend;
  std::optional<int> msaa;
  std::string segment;           // "I/N"
  std::string max_memory;        // "4G": the memory a render may use (default: what is available)
  bool estimate_memory = false;  // print the estimate instead of rendering
  bool quiet = false;
};

// Registers `render` on `root`; `run` does the work.
void add_render_command(CLI::App& root, Runner<RenderFlags> run);

// Renders every scene of `flags` (GL, libav: only in toptrace-draw.so and the tests). Returns the
// exit code; throws InputError for bad flags.
int run_command(const RenderFlags& flags);

}  // namespace toptrace::app
