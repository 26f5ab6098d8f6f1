// [view]: what a frame shows and how, in the subtables camera, light, style, show, trace and
// geometry. A cone body is drawn with its real proportions unless the geometry says otherwise.
#include <algorithm>
#include <array>

#include "scene/sections.hpp"
#include "scene/view_sections.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 6> kViewKeys = {"camera", "light", "style",
                                                       "show",   "trace", "geometry"};
// The longer of the cone's height and radius is drawn this long (world units, sphere radius 1),
// as viz's default cone height: the R3 rod still shows between the base and the sphere.
constexpr double kConeDrawnSize = 0.8;

// Any other body as the ellipsoid with its principal moments I1, I2, I3 (a uniform ellipsoid of
// the same mass has I1 = μ (b² + c²)/5, ...), scaled so its longest semi-axis is drawn 0.4 long,
// about its centre of mass drawn 0.55 from the fixed point along z(0), or about the fixed point
// where the centre of mass is there.
void default_body_picture(const physics::BodyDef& body, options::GeometryOptions& g) {
  const Eigen::Vector3d I = body.inertia.diagonal();
  Eigen::Vector3d r2;
  for (int i = 0; i < 3; ++i) r2[i] = std::max(1e-9, I[(i + 1) % 3] + I[(i + 2) % 3] - I[i]);
  const Eigen::Vector3d r = r2.cwiseSqrt() * (0.4 / r2.cwiseSqrt().maxCoeff());
  g.ellipsoid_radii = {r.x(), r.y(), r.z()};
  // com = [0, 0, 0]: the centre of mass is the fixed point, and the body is drawn about it.
  const double L = body.com.norm();
  const Eigen::Vector3d c = L > 0 ? Eigen::Vector3d(0.55 * body.com / L) : Eigen::Vector3d::Zero();
  g.center_of_mass = {c.x(), c.y(), c.z()};
}

template <typename Options>
void read_part(const std::optional<TableReader>& view, std::string_view key, Options& options,
               void (*read)(const TableReader&, Options&)) {
  if (!view) return;
  if (const std::optional<TableReader> part = view->optional_table(key)) read(*part, options);
}

}  // namespace

void read_view(const TableReader& root, Scene& scene) {
  options::ViewOptions& view = scene.rendering.view;
  view = options::ViewOptions{};
  if (scene.cone) {
    const double longer = std::max(scene.cone->height, scene.cone->radius);
    view.geometry.cone_height = kConeDrawnSize * scene.cone->height / longer;
    view.geometry.cone_radius = kConeDrawnSize * scene.cone->radius / longer;
    view.geometry.center_of_mass = {0.0, 0.0, 0.75 * view.geometry.cone_height};  // L = 3h/4
  } else {
    default_body_picture(scene.body, view.geometry);
  }
  const std::optional<TableReader> t = root.optional_table("view");
  if (t) t->refuse_unknown_keys(kViewKeys);
  if (t)
    if (const std::optional<TableReader> camera = t->optional_table("camera"))
      read_view_camera(*camera, view.camera,
                       {scene.gravity.k.x(), scene.gravity.k.y(), scene.gravity.k.z()});
  read_part(t, "light", view.light, read_view_light);
  read_part(t, "style", view.style, read_view_style);
  read_part(t, "show", view.show, read_view_show);
  read_part(t, "trace", view.trace, read_view_trace);
  if (view.trace.axis == options::TraceAxis::CenterOfMass && !(scene.body.com.norm() > 0))
    t->optional_table("trace")->fail(
        "axis",
        "found axis = \"com\" for a body whose centre of mass is the fixed point, "
        "expected \"R1\", \"R2\" or \"R3\" (com = [0, 0, 0] has no direction)");
  read_part(t, "geometry", view.geometry, read_view_geometry);
}

}  // namespace toptrace::scene
