// [animation]: how simulated time maps to video time, the camera's orbit, HUD and x264 settings.
#include <array>
#include <cmath>
#include <limits>

#include "scene/sections.hpp"
#include "scene/value_readers.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 7> kAnimationKeys = {"fps", "speed", "duration", "orbit",
                                                            "hud", "crf",   "preset"};
constexpr std::array<std::string_view, 10> kX264Presets = {
    "ultrafast", "superfast", "veryfast", "faster",   "fast",
    "medium",    "slow",      "slower",   "veryslow", "placebo"};

// The key a refusal of the frame count points at: the one the user most likely set too far.
std::string_view frame_count_key(const TableReader& t) {
  for (std::string_view key : {"speed", "duration", "fps"})
    if (t.has(key)) return key;
  return "";
}

}  // namespace

void read_animation(const TableReader& root, Scene& scene) {
  AnimationSettings& a = scene.rendering.animation;
  a = AnimationSettings{};
  const std::optional<TableReader> t = root.optional_table("animation");
  if (!t) return;
  t->refuse_unknown_keys(kAnimationKeys);
  const double sim_duration = scene.simulation.duration;

  if (auto fps = optional_bounded(*t, "fps", Quantity::Dimensionless, {0, kMaxFps, true, false}))
    a.fps = *fps;
  if (auto speed =
          optional_bounded(*t, "speed", Quantity::Dimensionless, {0, kMaxSpeed, true, false}))
    a.speed = *speed;
  if (auto d = t->optional_number("duration", Quantity::Time)) {
    if (!(*d > 0 && *d <= sim_duration))
      t->fail("duration", "found " + format_number(*d) +
                              " s, expected 0 < duration <= [simulation].duration (" +
                              format_number(sim_duration) + " s)");
    a.duration = *d;
  }
  const double frames = std::floor(a.duration.value_or(sim_duration) / a.speed * a.fps) + 1;
  if (frames > kMaxVideoFrames) {
    const std::string message = "found fps * duration / speed = " + format_number(frames) +
                                " frames, expected at most " + format_number(kMaxVideoFrames);
    const std::string_view key = frame_count_key(*t);
    if (key.empty()) t->fail_table(message);
    t->fail(key, message);
  }
  if (auto orbit = optional_bounded(*t, "orbit", Quantity::AngularVelocity,
                                    {-kMaxOrbitDegPerS, kMaxOrbitDegPerS}, kDegreesPerSecond))
    a.orbit_deg_per_s = *orbit;
  if (auto hud = t->optional_bool("hud")) a.hud = *hud;
  if (auto crf = optional_integer_in(*t, "crf", 0, 51)) a.crf = static_cast<int>(*crf);
  if (auto i = optional_choice(*t, "preset", kX264Presets)) a.preset = kX264Presets[*i];
}

}  // namespace toptrace::scene
