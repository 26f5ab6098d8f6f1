#include "options/checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "options/names.hpp"
#include "util/sample_grid.hpp"

namespace toptrace::options {
namespace {

std::string with_unit(double x, std::string_view unit) {
  std::string text = format_number(x);
  if (!unit.empty()) (text += ' ') += unit;
  return text;
}

bool inside(double x, const Range& r) {
  const bool above = r.lo_open ? x > r.lo : x >= r.lo;
  const bool below = r.hi_open ? x < r.hi : x <= r.hi;
  return above && below;
}

}  // namespace

std::string format_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", x);
  return buffer;
}

std::string describe_range(std::string_view name, const Range& r) {
  const std::string key(name);
  if (r.hi == std::numeric_limits<double>::infinity())
    return key + (r.lo_open ? " > " : " >= ") + with_unit(r.lo, r.unit);
  return format_number(r.lo) + (r.lo_open ? " < " : " <= ") + key + (r.hi_open ? " < " : " <= ") +
         with_unit(r.hi, r.unit);
}

Problem check_range(std::string_view name, double x, const Range& r) {
  if (inside(x, r)) return std::nullopt;
  return "found " + with_unit(x, r.unit) + ", expected " + describe_range(name, r);
}

Problem check_image_size(std::int64_t width, std::int64_t height, std::string_view written) {
  const std::string found = "found " +
                            (written.empty() ? std::to_string(width) + "x" + std::to_string(height)
                                             : std::string(written)) +
                            ", expected ";
  if (width < 2 || height < 2 || width > kMaxImageSide || height > kMaxImageSide)
    return found + "width and height in 2.." + std::to_string(kMaxImageSide) + " px";
  if (width % 2 != 0 || height % 2 != 0)
    return found + "even width and height (H.264 in yuv420p needs them), e.g. " +
           std::to_string(width + width % 2) + "x" + std::to_string(height + height % 2);
  return std::nullopt;
}

Problem check_msaa(std::int64_t samples) {
  if (std::find(kMsaaSamples.begin(), kMsaaSamples.end(), samples) != kMsaaSamples.end())
    return std::nullopt;
  return "found " + std::to_string(samples) + ", expected 1 (off), 2, 4 or 8 samples per pixel";
}

std::optional<FieldProblem> check_animation(const AnimationOptions& a, double simulation_duration) {
  if (a.duration && !(*a.duration > 0 && *a.duration <= simulation_duration))
    return FieldProblem{"duration", "found " + format_number(*a.duration) +
                                        " s, expected 0 < duration <= [simulation].duration (" +
                                        format_number(simulation_duration) + " s)"};
  // As a double first: a tiny speed would overflow the integer count.
  const double frames = std::round(shown_duration(a, simulation_duration) * a.fps / a.speed) + 1;
  if (frames > kMaxVideoFrames)
    return FieldProblem{"frames", "found fps * duration / speed + 1 = " + format_number(frames) +
                                      " frames, expected at most " +
                                      format_number(kMaxVideoFrames)};
  return std::nullopt;
}

std::optional<FieldProblem> resolve_length(AnimationOptions& a, double simulation_duration) {
  if (!a.length) return std::nullopt;
  if (a.duration_derived) {  // derived before, from the length and speed then: again
    a.duration.reset();
    a.duration_derived = false;
  }
  const double exact = *a.length * a.fps;
  const double frames = std::round(exact);
  const std::string found = "found length = " + format_number(*a.length) + " s at " +
                            format_number(a.fps) + " fps = " + format_number(exact) +
                            (exact == 1 ? " frame" : " frames");
  if (!(std::abs(exact - frames) <= kWholeFrameTolerance)) {
    const double below = std::floor(exact), above = below + 1;
    const auto option = [&](double n) {
      return format_number(n / a.fps) + " s (" + format_number(n) + " frames)";
    };
    return FieldProblem{"length", found + ", expected a whole number of frames: " +
                                      (below >= 2 ? option(below) + " or " : "") + option(above)};
  }
  if (frames < 2)
    return FieldProblem{"length",
                        found +
                            ", expected at least 2 frames (the first shows t = 0, the last "
                            "the end), e.g. " +
                            format_number(2 / a.fps) + " s"};
  if (frames > kMaxVideoFrames)
    return FieldProblem{"length",
                        found + ", expected at most " + format_number(kMaxVideoFrames) + " frames"};
  const double intervals = frames - 1;
  if (a.speed_written && a.duration) {
    const std::int64_t n = frame_count(*a.duration, a.fps, a.speed);
    if (static_cast<double>(n) != frames)
      return FieldProblem{
          "length", found + " with speed = " + format_number(a.speed) + " and duration = " +
                        format_number(*a.duration) + " s, which give " + std::to_string(n) +
                        " frames (" + format_number(static_cast<double>(n) / a.fps) +
                        " s), expected two of duration, speed and length (the third follows) or "
                        "three that agree"};
  } else if (a.speed_written) {
    a.duration = intervals * a.speed / a.fps;
    a.duration_derived = true;
    if (*a.duration > simulation_duration)
      return FieldProblem{"length", found + " at speed = " + format_number(a.speed) +
                                        ", which shows " + format_number(*a.duration) +
                                        " s, expected at most [simulation].duration (" +
                                        format_number(simulation_duration) + " s)"};
  } else {
    a.speed = shown_duration(a, simulation_duration) * a.fps / intervals;
    if (const Problem p = check_range("speed", a.speed, kSpeed))
      return FieldProblem{"length", found + " over " +
                                        format_number(shown_duration(a, simulation_duration)) +
                                        " s, which needs speed = " + format_number(a.speed) +
                                        ", expected " + describe_range("speed", kSpeed)};
  }
  return std::nullopt;
}

Problem check_plot_name(std::string_view name) {
  if (plot_named(name)) return std::nullopt;
  return "found \"" + std::string(name) + "\", expected one of: " + quoted_list(kPlotNames);
}

Problem check_plot_list(std::span<const PlotQuantity> strips) {
  if (strips.size() > kMaxPlotStrips)
    return "found " + std::to_string(strips.size()) + " strips, expected at most " +
           std::to_string(kMaxPlotStrips) + " (one each of " + quoted_list(kPlotNames) + ")";
  for (std::size_t i = 0; i < strips.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (strips[i] == strips[j])
        return "found \"" + std::string(plot_name(strips[i])) +
               "\" twice, expected each quantity at most once";
  return std::nullopt;
}

Problem check_same_clock(const AnimationOptions& left, std::string_view left_name,
                         const AnimationOptions& right, std::string_view right_name) {
  if (left.fps == right.fps && left.speed == right.speed) return std::nullopt;
  return "found fps = " + format_number(left.fps) + ", speed = " + format_number(left.speed) +
         " in " + std::string(left_name) + " but fps = " + format_number(right.fps) +
         ", speed = " + format_number(right.speed) + " in " + std::string(right_name) +
         ", expected the same fps and speed (side by side, both run on one clock)";
}

Problem check_sample_interval(double dt, double duration) {
  if (!(dt >= kMinSampleInterval && dt <= duration))
    return "found " + format_number(dt) + " s, expected " + format_number(kMinSampleInterval) +
           " s <= dt <= duration (" + format_number(duration) + " s)";
  const double samples = static_cast<double>(sample_count(duration, dt));
  if (samples > kMaxSamples)
    return "found dt = " + format_number(dt) + " s, which gives " + format_number(samples) +
           " samples, expected at most " + format_number(kMaxSamples);
  return std::nullopt;
}

Problem check_fixed_steps(double duration, double step) {
  if (duration / step <= kMaxFixedSteps) return std::nullopt;
  return "found duration / step = " + format_number(duration / step) + " steps, expected at most " +
         format_number(kMaxFixedSteps) + " for a fixed-step integrator";
}

}  // namespace toptrace::options
