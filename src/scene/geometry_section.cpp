// [view.geometry]: sizes in world units (the trace sphere has radius 1).
#include <array>
#include <glm/geometric.hpp>

#include "scene/render_settings.hpp"
#include "scene/value_readers.hpp"
#include "scene/view_sections.hpp"

namespace toptrace::scene {
namespace {

struct LengthKey {
  std::string_view key;
  double viz::GeometryOptions::*field;
};
constexpr std::array kLengths = {
    LengthKey{"cone_height", &viz::GeometryOptions::cone_height},
    LengthKey{"cone_radius", &viz::GeometryOptions::cone_radius},
    LengthKey{"lab_axis_length", &viz::GeometryOptions::lab_axis_length},
    LengthKey{"k_length", &viz::GeometryOptions::k_length},
    LengthKey{"gravity_length", &viz::GeometryOptions::gravity_length},
    LengthKey{"body_axis_length", &viz::GeometryOptions::body_axis_length},
    LengthKey{"shaft_radius", &viz::GeometryOptions::shaft_radius},
    LengthKey{"head_length", &viz::GeometryOptions::head_length},
    LengthKey{"head_radius", &viz::GeometryOptions::head_radius},
    LengthKey{"tip_radius", &viz::GeometryOptions::tip_radius},
    LengthKey{"ground_radius", &viz::GeometryOptions::ground_radius},
};

constexpr auto kGeometryKeys = [] {
  std::array<std::string_view, kLengths.size() + 2> keys{};
  for (std::size_t i = 0; i < kLengths.size(); ++i) keys[i] = kLengths[i].key;
  keys[kLengths.size()] = "gravity_anchor";
  keys[kLengths.size() + 1] = "grid_step";
  return keys;
}();

}  // namespace

void read_view_geometry(const TableReader& t, viz::GeometryOptions& g) {
  t.refuse_unknown_keys(kGeometryKeys);
  for (const LengthKey& l : kLengths)
    if (auto x =
            optional_bounded(t, l.key, Quantity::Dimensionless, {0, kMaxViewExtent, true, false}))
      g.*l.field = *x;
  if (auto anchor = optional_dvec3(t, "gravity_anchor")) {
    if (!(glm::length(*anchor) <= kMaxViewExtent))
      t.fail("gravity_anchor", "found a point " + format_number(glm::length(*anchor)) +
                                   " from the fixed point, expected one within " +
                                   format_number(kMaxViewExtent) +
                                   " (world units, sphere radius 1)");
    g.gravity_anchor = *anchor;
  }
  if (auto step = optional_bounded(t, "grid_step", Quantity::Angle, {0, 90, true, false}, kDegrees))
    g.grid_step_deg = *step;
}

}  // namespace toptrace::scene
