#pragma once
// How simulated time becomes video time, and what an animation frame adds to a still
// ([animation] in a scene file, or the command line's --fps, --speed, --duration, --length).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace toptrace::options {

// What an inset strip chart may show ([animation].plot, --plot), one strip each, in this order
// of kPlotNames (names.hpp): θ(t), φ̇(t), ψ̇(t) about k, and |ΔE|/E on a log scale.
enum class PlotQuantity { Theta, PhiDot, PsiDot, EnergyError };

struct AnimationOptions {
  double fps = 30;                 // video frames per second, in kFps (limits.hpp)
  double speed = 1;                // simulated seconds per video second (0.25: 4× slow motion)
  std::optional<double> duration;  // simulated seconds to show; default [simulation].duration
  // The video's length, s: exactly fps · length frames (a whole number), the first at t = 0 and
  // the last at the end of the shown duration. With it, speed is derived from the duration (or,
  // where speed is written, the duration from speed): resolve_length in checks.hpp.
  std::optional<double> length;
  bool speed_written = false;       // speed was written (the key or --speed), not derived
  bool duration_derived = false;    // duration came from length and a written speed
  double orbit_deg_per_s = 0;       // camera azimuth turn per video second, deg/s
  bool hud = true;                  // t, θ, φ̇, ψ̇ and the relative energy error in a corner
  int crf = 18;                     // x264 constant rate factor, kMinCrf..kMaxCrf
  std::string preset = "veryfast";  // x264 preset, one of kX264Presets (names.hpp)
  // The exposure of each frame, as an angle of the frame interval (a film camera's rotary
  // shutter): the frame shows the average of the motion over shutter/360 · speed/fps simulated
  // seconds centred on its time; 0: an instant. In kShutter.
  double shutter_deg = 180;
  std::vector<PlotQuantity> plot;  // an inset strip chart, growing with the video; empty: none
  // Another scene drawn to the right of this one on the same clock (a scene file; relative
  // paths are relative to this scene's folder); empty: none.
  std::filesystem::path beside;
};

// The simulated seconds one frame's exposure lasts: shutter/360 · speed / fps.
double exposure_seconds(const AnimationOptions& a);

// The simulated span an animation shows: its own duration, else the simulation's, s.
double shown_duration(const AnimationOptions& a, double simulation_duration);

// Frames at t_k = k · speed / fps, k = 0 … N − 1, with N = round(duration · fps / speed) + 1: the
// last frame shows the end, and the video lasts N / fps s. The one definition of the count.
std::int64_t frame_count(double duration, double fps, double speed);
// The simulated time of frame k, s (never past `duration`).
double frame_time(std::int64_t k, double duration, double fps, double speed);

}  // namespace toptrace::options
