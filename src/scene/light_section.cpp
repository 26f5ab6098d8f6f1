// [view.light]: one directional light in camera axes, Blinn–Phong weights.
#include <array>

#include "scene/value_readers.hpp"
#include "scene/view_sections.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 5> kLightKeys = {"direction", "ambient", "diffuse",
                                                        "specular", "shininess"};
constexpr double kMaxShininess = 10000;

}  // namespace

void read_view_light(const TableReader& t, options::LightOptions& light) {
  t.refuse_unknown_keys(kLightKeys);
  if (auto d = optional_dvec3(t, "direction", true)) light.direction = *d;
  if (auto a = optional_bounded(t, "ambient", Quantity::Dimensionless, {0, 1})) light.ambient = *a;
  if (auto d = optional_bounded(t, "diffuse", Quantity::Dimensionless, {0, 1})) light.diffuse = *d;
  if (auto s = optional_bounded(t, "specular", Quantity::Dimensionless, {0, 1}))
    light.specular = *s;
  if (auto n = optional_bounded(t, "shininess", Quantity::Dimensionless,
                                {0, kMaxShininess, true, false}))
    light.shininess = *n;
}

}  // namespace toptrace::scene
