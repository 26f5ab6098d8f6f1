// [animation]: how simulated time maps to video time, the camera's orbit, HUD and x264 settings.
#include <array>
#include <cmath>
#include <limits>

#include "options/checks.hpp"
#include "options/names.hpp"
#include "scene/sections.hpp"
#include "scene/value_readers.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 7> kAnimationKeys = {"fps", "speed", "duration", "orbit",
                                                            "hud", "crf",   "preset"};

// The key a refusal of the frame count points at: the one the user most likely set too far.
std::string_view frame_count_key(const TableReader& t) {
  for (std::string_view key : {"speed", "duration", "fps"})
    if (t.has(key)) return key;
  return "";
}

}  // namespace

void read_animation(const TableReader& root, Scene& scene) {
  options::AnimationOptions& a = scene.rendering.animation;
  a = options::AnimationOptions{};
  const std::optional<TableReader> t = root.optional_table("animation");
  if (!t) return;
  t->refuse_unknown_keys(kAnimationKeys);
  if (auto fps = optional_bounded(*t, "fps", Quantity::Dimensionless, options::kFps)) a.fps = *fps;
  if (auto speed = optional_bounded(*t, "speed", Quantity::Dimensionless, options::kSpeed))
    a.speed = *speed;
  if (auto d = t->optional_number("duration", Quantity::Time)) a.duration = *d;
  if (const auto problem = options::check_animation(a, scene.simulation.duration)) {
    const std::string_view key = problem->field == "frames" ? frame_count_key(*t) : problem->field;
    if (key.empty()) t->fail_table(problem->message);
    t->fail(key, problem->message);
  }
  if (auto orbit = optional_bounded(*t, "orbit", Quantity::AngularVelocity, options::kOrbit))
    a.orbit_deg_per_s = *orbit;
  if (auto hud = t->optional_bool("hud")) a.hud = *hud;
  if (auto crf = optional_integer_in(*t, "crf", options::kMinCrf, options::kMaxCrf))
    a.crf = static_cast<int>(*crf);
  if (auto i = optional_choice(*t, "preset", options::kX264Presets))
    a.preset = options::kX264Presets[*i];
}

}  // namespace toptrace::scene
