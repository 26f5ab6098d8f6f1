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
  double options::GeometryOptions::*field;
};
constexpr std::array kLengths = {
    LengthKey{"cone_height", &options::GeometryOptions::cone_height},
    LengthKey{"cone_radius", &options::GeometryOptions::cone_radius},
    LengthKey{"lab_axis_length", &options::GeometryOptions::lab_axis_length},
    LengthKey{"k_length", &options::GeometryOptions::k_length},
    LengthKey{"gravity_length", &options::GeometryOptions::gravity_length},
    LengthKey{"body_axis_length", &options::GeometryOptions::body_axis_length},
    LengthKey{"shaft_radius", &options::GeometryOptions::shaft_radius},
    LengthKey{"head_length", &options::GeometryOptions::head_length},
    LengthKey{"head_radius", &options::GeometryOptions::head_radius},
    LengthKey{"tip_radius", &options::GeometryOptions::tip_radius},
    LengthKey{"ground_radius", &options::GeometryOptions::ground_radius},
};

constexpr auto kGeometryKeys = [] {
  std::array<std::string_view, kLengths.size() + 2> keys{};
  for (std::size_t i = 0; i < kLengths.size(); ++i) keys[i] = kLengths[i].key;
  keys[kLengths.size()] = "gravity_anchor";
  keys[kLengths.size() + 1] = "grid_step";
  return keys;
}();

}  // namespace

void read_view_geometry(const TableReader& t, options::GeometryOptions& g) {
  t.refuse_unknown_keys(kGeometryKeys);
  for (const LengthKey& l : kLengths)
    if (auto x = optional_bounded(t, l.key, Quantity::Dimensionless,
                                  {0, options::kMaxViewExtent, true, false}))
      g.*l.field = *x;
  if (auto anchor = optional_dvec3(t, "gravity_anchor")) {
    if (!(glm::length(*anchor) <= options::kMaxViewExtent))
      t.fail("gravity_anchor", "found a point " + format_number(glm::length(*anchor)) +
                                   " from the fixed point, expected one within " +
                                   format_number(options::kMaxViewExtent) +
                                   " (world units, sphere radius 1)");
    g.gravity_anchor = *anchor;
  }
  if (auto step = optional_bounded(t, "grid_step", Quantity::Angle, {0, 90, true, false, "deg"}))
    g.grid_step_deg = *step;
}

}  // namespace toptrace::scene
