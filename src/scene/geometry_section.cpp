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

constexpr std::array<std::string_view, 4> kOtherKeys = {"gravity_anchor", "grid_step", "body",
                                                        "ellipsoid"};
constexpr auto kGeometryKeys = [] {
  std::array<std::string_view, kLengths.size() + kOtherKeys.size() + 1> keys{};
  std::size_t i = 0;
  for (const LengthKey& l : kLengths) keys[i++] = l.key;
  for (std::string_view k : kOtherKeys) keys[i++] = k;
  keys[i] = "center_of_mass";
  return keys;
}();

constexpr std::array<std::string_view, 2> kBodyShapeNames = {"cone", "ellipsoid"};
constexpr std::array kBodyShapes = {options::BodyShape::Cone, options::BodyShape::Ellipsoid};

// A point or extents the camera keeps in view: within kMaxViewExtent of the fixed point.
glm::dvec3 in_view(const TableReader& t, std::string_view key, const glm::dvec3& v) {
  if (!(glm::length(v) <= options::kMaxViewExtent))
    t.fail(key, "found a length " + format_number(glm::length(v)) + ", expected at most " +
                    format_number(options::kMaxViewExtent) + " (world units, sphere radius 1)");
  return v;
}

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
  if (auto i = optional_choice(t, "body", kBodyShapeNames)) g.body = kBodyShapes[*i];
  if (auto radii = optional_dvec3(t, "ellipsoid")) {
    if (!(radii->x > 0 && radii->y > 0 && radii->z > 0))
      t.fail("ellipsoid",
             "found a semi-axis <= 0, expected three positive semi-axes along R1, R2, R3");
    g.ellipsoid_radii = in_view(t, "ellipsoid", *radii);
  }
  if (auto c = optional_dvec3(t, "center_of_mass"))
    g.center_of_mass = in_view(t, "center_of_mass", *c);
}

}  // namespace toptrace::scene
