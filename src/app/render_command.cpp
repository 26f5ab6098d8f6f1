#include "app/render_command.hpp"

#include <CLI/CLI.hpp>
#include <memory>
#include <utility>

namespace toptrace::app {

void add_render_command(CLI::App& root, Runner<RenderFlags> run) {
  auto f = std::make_shared<RenderFlags>();
  CLI::App* cmd = root.add_subcommand(
      "render",
      "Render a scene: stills (PNG) and animations (MP4, PNG frames), and its motion as glTF");
  cmd->add_option("scenes", f->scenes, "Scene files (TOML); each renders its [[output]] list")
      ->required()
      ->check(CLI::ExistingFile);
  f->output_dir_option =
      cmd->add_option("-o,--output-dir", f->output_dir,
                      "Folder for the scene's [[output]] list (and for --png/--mp4/--frames/--gltf "
                      "paths, when given)")
          ->capture_default_str();
  cmd->add_option("--png", f->png, "Render one still to FILE instead of the scene's outputs");
  cmd->add_option("--at", f->at,
                  "Simulated time of the --png still (s, or with a unit: \"600 ms\"); default: the "
                  "scene's duration");
  cmd->add_option("--mp4", f->mp4, "Render the animation to FILE (H.264 MP4)");
  cmd->add_option("--frames", f->frames, "Render the animation as frame_00000.png ... into DIR");
  cmd->add_option("--gltf", f->gltf,
                  "Write the motion over the animation's span as binary glTF 2.0 to FILE (.glb): "
                  "the body as drawn, animated by R(t) in simulated seconds");
  cmd->add_option("--size", f->size, "Image size WxH (even), e.g. 1920x1080");
  cmd->add_option("--fps", f->fps, "Video frames per second");
  cmd->add_option("--duration", f->duration, "Simulated seconds to animate (s, or with a unit)");
  cmd->add_option("--speed", f->speed, "Simulated seconds per video second (0.25: 4x slow motion)");
  cmd->add_option("--shutter", f->shutter,
                  "Exposure per frame as an angle of the frame interval (degrees, or with a "
                  "unit; default 180, 0: an instant); with --png, the still's exposure");
  cmd->add_option("--plot", f->plot,
                  "Inset strip chart: comma-separated theta, phi_dot, psi_dot, energy_error "
                  "(or none)");
  cmd->add_option("--side-by-side", f->side_by_side,
                  "Render the two scenes given side by side, on one clock, into FILE (MP4)");
  cmd->add_option("--backend", f->backend, "OpenGL backend: osmesa (default) or egl");
  cmd->add_option("--msaa", f->msaa, "Samples per pixel: 1, 2, 4 or 8");
  cmd->add_option("--max-memory", f->max_memory,
                  "Refuse a render estimated to need more memory than SIZE (512M, 4G); default: "
                  "what the machine and its cgroup have left");
  cmd->add_flag("--estimate-memory", f->estimate_memory,
                "Print the memory the render is estimated to need, and what is available; render "
                "nothing");
  cmd->add_option("--segment", f->segment,
                  "With --mp4: render only segment I/N of the animation (whole GOPs, starting on "
                  "a key frame); join the segments with `toptrace merge`");
  cmd->add_flag("-q,--quiet", f->quiet, "No progress output");
  cmd->footer(
      "Examples:\n"
      "  toptrace render scenes/awakened_n10.toml                 # the scene's [[output]] list "
      "into output/\n"
      "  toptrace render scenes/*.toml -o output/scenes           # every shipped scene\n"
      "  toptrace render scenes/horizontal.toml --png h.png --at 0.5 --size 1920x1080\n"
      "  toptrace render scenes/fast_top.toml --mp4 fast.mp4 --fps 60 --speed 0.25 --duration 2\n"
      "  toptrace render scenes/awakened_n10.toml --gltf awakened.glb  # for Blender, three.js\n"
      "  toptrace render scenes/awakened_n10.toml --mp4 a.mp4 --plot theta,energy_error\n"
      "  toptrace render scenes/awakened_n10.toml scenes/awakened_n20.toml --side-by-side "
      "n10_n20.mp4\n"
      "  toptrace render scenes/fast_top.toml --mp4 part2.mp4 --segment 2/4   # then toptrace "
      "merge\n"
      "  toptrace render scenes/fast_top.toml --mp4 big.mp4 --size 3840x2160 --estimate-memory\n"
      "Ctrl-C during an animation finishes the MP4 with the frames so far (exit code 130).");
  run_on_parse<RenderFlags>(*cmd, f, std::move(run));
}

}  // namespace toptrace::app
