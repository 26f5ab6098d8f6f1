#pragma once
// `toptrace render`: stills and animations of a scene, from its [[output]] list or the flags. Its
// work (render_command.cpp) runs in the drawing module.
#include <optional>
#include <string>
#include <vector>

#include "app/command_spec.hpp"

namespace toptrace::app {

struct RenderFlags {
  std::vector<std::string> scenes;
  std::string output_dir = "output";
  bool output_dir_given = false;  // -o given: --png/--mp4/--frames/--gltf paths go inside
  std::string png;
  std::string at;  // "0.6", "0.6 s", "600 ms"
  std::string mp4;
  std::string frames;
  std::string gltf;  // the motion as a binary glTF (.glb)
  std::string size;  // "1280x720"
  std::optional<double> fps;
  std::string duration;
  std::optional<double> speed;
  std::string length;        // "6", "6 s": the video's length (exactly fps · length frames)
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

struct RenderCommand : Command<RenderFlags, RunsIn::DrawModule> {
  static CommandSpec<Flags> spec() {
    CommandSpec<Flags> c("render",
                         "Render a scene: stills (PNG) and animations (MP4, PNG "
                         "frames), and its motion as glTF");
    c.add("scenes", &Flags::scenes, "Scene files (TOML); each renders its [[output]] list")
        .required()
        .existing_file();
    c.add("-o,--output-dir", &Flags::output_dir,
          "Folder for the scene's [[output]] list (and for --png/--mp4/--frames/--gltf paths, "
          "when given)")
        .show_default()
        .record_given(&Flags::output_dir_given);
    c.add("--png", &Flags::png, "Render one still to FILE instead of the scene's outputs");
    c.add("--at", &Flags::at,
          "Simulated time of the --png still (s, or with a unit: \"600 ms\"); default: the "
          "scene's duration");
    c.add("--mp4", &Flags::mp4, "Render the animation to FILE (H.264 MP4)");
    c.add("--frames", &Flags::frames, "Render the animation as frame_00000.png ... into DIR");
    c.add("--gltf", &Flags::gltf,
          "Write the motion over the animation's span as binary glTF 2.0 to FILE (.glb): the "
          "body as drawn, animated by R(t) in simulated seconds");
    c.add("--size", &Flags::size, "Image size WxH (even), e.g. 1920x1080");
    c.add("--fps", &Flags::fps, "Video frames per second");
    c.add("--duration", &Flags::duration, "Simulated seconds to animate (s, or with a unit)");
    c.add("--speed", &Flags::speed, "Simulated seconds per video second (0.25: 4x slow motion)");
    c.add("--length", &Flags::length,
          "Video length (s, or with a unit): exactly fps x length frames spanning the animated "
          "duration (speed follows; with --speed, the duration follows)");
    c.add("--shutter", &Flags::shutter,
          "Exposure per frame as an angle of the frame interval (degrees, or with a unit; "
          "default 180, 0: an instant); with --png, the still's exposure");
    c.add("--plot", &Flags::plot,
          "Inset strip chart: comma-separated theta, phi_dot, psi_dot, energy_error (or none)");
    c.add("--side-by-side", &Flags::side_by_side,
          "Render the two scenes given side by side, on one clock, into FILE (MP4)");
    c.add("--backend", &Flags::backend, "OpenGL backend: osmesa (default) or egl");
    c.add("--msaa", &Flags::msaa, "Samples per pixel: 1, 2, 4 or 8");
    c.add("--max-memory", &Flags::max_memory,
          "Refuse a render estimated to need more memory than SIZE (512M, 4G); default: what "
          "the machine and its cgroup have left");
    c.add("--estimate-memory", &Flags::estimate_memory,
          "Print the memory the render is estimated to need, and what is available; render "
          "nothing");
    c.add("--segment", &Flags::segment,
          "With --mp4: render only segment I/N of the animation (whole GOPs, starting on a key "
          "frame); join the segments with `toptrace merge`");
    c.add("-q,--quiet", &Flags::quiet, "No progress output");
    c.footer =
        "Examples:\n"
        "  toptrace render scenes/awakened_n10.toml                 # the scene's [[output]] "
        "list into output/\n"
        "  toptrace render scenes/*.toml -o output/scenes           # every shipped scene\n"
        "  toptrace render scenes/horizontal.toml --png h.png --at 0.5 --size 1920x1080\n"
        "  toptrace render scenes/fast_top.toml --mp4 fast.mp4 --fps 60 --speed 0.25 --duration "
        "2\n"
        "  toptrace render scenes/awakened_n10.toml --gltf awakened.glb  # for Blender, three.js\n"
        "  toptrace render scenes/awakened_n10.toml --mp4 a.mp4 --plot theta,energy_error\n"
        "  toptrace render scenes/awakened_n10.toml scenes/awakened_n20.toml --side-by-side "
        "n10_n20.mp4\n"
        "  toptrace render scenes/fast_top.toml --mp4 part2.mp4 --segment 2/4   # then toptrace "
        "merge\n"
        "  toptrace render scenes/fast_top.toml --mp4 big.mp4 --size 3840x2160 "
        "--estimate-memory\n"
        "Ctrl-C during an animation finishes the MP4 with the frames so far (exit code 130).";
    return c;
  }

  // Renders every scene of `flags` (GL, libav). Returns the exit code; throws InputError for bad
  // flags.
  static int run(const Flags& flags);
};

}  // namespace toptrace::app
