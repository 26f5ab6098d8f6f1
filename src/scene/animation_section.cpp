// [animation]: how simulated time maps to video time, the camera's orbit, HUD and x264 settings,
// the shutter, the inset chart and the scene drawn beside this one.
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>

#include "options/checks.hpp"
#include "options/names.hpp"
#include "scene/sections.hpp"
#include "scene/value_readers.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 11> kAnimationKeys = {
    "fps", "speed",  "duration", "length", "orbit", "hud",
    "crf", "preset", "shutter",  "plot",   "beside"};

// The key a refusal of the frame count points at: the one the user most likely set too far.
std::string_view frame_count_key(const TableReader& t) {
  for (std::string_view key : {"speed", "duration", "length", "fps"})
    if (t.has(key)) return key;
  return "";
}

// plot = ["theta", "energy_error"]: each name located where it was written.
std::vector<options::PlotQuantity> read_plot(const TableReader& t) {
  const toml::node& n = *t.node("plot");
  const toml::array* a = n.as_array();
  if (!a)
    t.fail_found("plot", "an array of names, e.g. [\"theta\", \"energy_error\"], from " +
                             options::quoted_list(options::kPlotNames));
  std::vector<options::PlotQuantity> strips;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = (*a)[i];
    const std::string path = t.key_path("plot") + "[" + std::to_string(i) + "]";
    const std::optional<std::string_view> name = e.value<std::string_view>();
    if (!name)
      t.fail_node(e, path,
                  "found " + describe_node(e) +
                      ", expected one of: " + options::quoted_list(options::kPlotNames));
    if (const options::Problem p = options::check_plot_name(*name)) t.fail_node(e, path, *p);
    strips.push_back(*options::plot_named(*name));
    if (const options::Problem p = options::check_plot_list(strips)) t.fail_node(e, path, *p);
  }
  return strips;
}

// beside = "other.toml": a scene file, relative to this scene's folder, that exists.
std::filesystem::path read_beside(const TableReader& t, const std::filesystem::path& scene_file) {
  const std::string text = t.required_string("beside");
  if (text.empty() || std::filesystem::path(text).extension() != ".toml")
    t.fail("beside", "found \"" + text + "\", expected a scene file name ending in .toml");
  std::filesystem::path path(text);
  if (path.is_relative()) path = scene_file.parent_path() / path;
  path = path.lexically_normal();
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    t.fail("beside",
           "found \"" + text + "\" (" + path.string() + "), expected an existing scene file");
  if (std::filesystem::weakly_canonical(path, error) ==
      std::filesystem::weakly_canonical(scene_file, error))
    t.fail("beside", "found this scene itself, expected another scene to draw beside it");
  return path;
}

}  // namespace

void read_animation(const TableReader& root, Scene& scene) {
  options::AnimationOptions& a = scene.rendering.animation;
  a = options::AnimationOptions{};
  const std::optional<TableReader> t = root.optional_table("animation");
  if (!t) return;
  t->refuse_unknown_keys(kAnimationKeys);
  if (auto fps = optional_bounded(*t, "fps", Quantity::Dimensionless, options::kFps)) a.fps = *fps;
  if (auto speed = optional_bounded(*t, "speed", Quantity::Dimensionless, options::kSpeed)) {
    a.speed = *speed;
    a.speed_written = true;
  }
  if (auto d = t->optional_number("duration", Quantity::Time)) a.duration = *d;
  if (auto length = optional_bounded(*t, "length", Quantity::Time, options::kLength))
    a.length = *length;
  if (const auto problem = options::resolve_length(a, scene.simulation.duration))
    t->fail(problem->field, problem->message);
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
  if (auto shutter = optional_bounded(*t, "shutter", Quantity::Angle, options::kShutter))
    a.shutter_deg = *shutter;
  if (t->has("plot")) a.plot = read_plot(*t);
  if (t->has("beside")) a.beside = read_beside(*t, scene.source);
}

}  // namespace toptrace::scene
