#pragma once
// The validators every value passes, from a scene file or from the command line: each returns
// what is wrong as "found X, expected Y" (nothing when the value is fine). Callers put the place
// in front: "scene.toml:12:3: animation.fps: " for a scene value, "--fps: " for a flag.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "options/animation_options.hpp"
#include "options/limits.hpp"
#include "options/render_options.hpp"

namespace toptrace::options {

using Problem = std::optional<std::string>;

// "found 300, expected 0 < fps <= 240"; `x` is in r's unit.
Problem check_range(std::string_view name, double x, const Range& r);
// "0 < fps <= 240": r written out for `name`, for messages.
std::string describe_range(std::string_view name, const Range& r);

// Even width and height in 2..kMaxImageSide. `written`: the size as the user wrote it, for the
// message ("found 1281X720, ..."); empty: WIDTHxHEIGHT of the numbers.
Problem check_image_size(std::int64_t width, std::int64_t height, std::string_view written = {});
// One of kMsaaSamples.
Problem check_msaa(std::int64_t samples);

// The cross-checks of an animation (each field already in its range): its duration within the
// simulation's, and at most kMaxVideoFrames frames. `field` names what the problem is about.
struct FieldProblem {
  std::string_view field;  // "duration", "fps", "speed", "length", "frames"
  std::string message;
};
std::optional<FieldProblem> check_animation(const AnimationOptions& a, double simulation_duration);

// How duration, speed and length relate (frames N = fps · length, at t_k = k · speed / fps,
// k = 0 … N − 1, so duration = (N − 1) · speed / fps): with a length, a speed not written is
// derived from the shown duration (speed = duration · fps / (N − 1)); a written speed without
// an [animation] duration gives the duration; all three must agree (frame_count of duration,
// fps and speed is N). fps · length must be a whole number of frames (within
// kWholeFrameTolerance), at least 2. Sets a.speed or a.duration; again after a flag changed one
// (it undoes what it derived before). Problems are about the field "length". Then
// check_animation.
std::optional<FieldProblem> resolve_length(AnimationOptions& a, double simulation_duration);

// One strip of [animation].plot / --plot: one of kPlotNames ("found \"thetta\", expected one of:
// \"theta\", ...").
Problem check_plot_name(std::string_view name);
// The whole list: at most kMaxPlotStrips, each quantity once.
Problem check_plot_list(std::span<const PlotQuantity> strips);

// Two animations drawn side by side run on one clock: the same fps and speed. `left` and
// `right` name them in the message (file names).
Problem check_same_clock(const AnimationOptions& left, std::string_view left_name,
                         const AnimationOptions& right, std::string_view right_name);

// dt of `simulate`: kMinSampleInterval ≤ dt ≤ duration and at most kMaxSamples samples.
Problem check_sample_interval(double dt, double duration);
// A fixed-step integrator's step count duration / step ≤ kMaxFixedSteps.
Problem check_fixed_steps(double duration, double step);

// A number for a message: up to 10 significant digits ("0.001", "1e+06").
std::string format_number(double x);

}  // namespace toptrace::options
