// [view.camera]: an orbit about the target (azimuth, elevation, distance) or an explicit eye.
#include <array>
#include <glm/geometric.hpp>
#include <string>

#include "scene/value_readers.hpp"
#include "scene/view_sections.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 9> kCameraKeys = {
    "azimuth", "elevation", "distance",     "position",         "target",
    "up",      "fov",       "orthographic", "ortho_half_height"};
constexpr std::array<std::string_view, 3> kOrbitKeys = {"azimuth", "elevation", "distance"};
constexpr double kMaxDistance = 1000;  // world units (the sphere has radius 1)

}  // namespace

void read_view_camera(const TableReader& t, options::CameraOptions& c) {
  t.refuse_unknown_keys(kCameraKeys);
  if (t.has("position"))
    for (std::string_view key : kOrbitKeys)
      if (t.has(key))
        t.fail(key, "found both 'position' and '" + std::string(key) +
                        "', expected one of them: position = [x, y, z] places the eye, "
                        "azimuth/elevation/distance orbit the target");

  if (auto a = optional_bounded(t, "azimuth", Quantity::Angle, {-360, 360, false, false, "deg"}))
    c.azimuth_deg = *a;
  if (auto e = optional_bounded(t, "elevation", Quantity::Angle, {-90, 90, false, false, "deg"}))
    c.elevation_deg = *e;
  if (auto d =
          optional_bounded(t, "distance", Quantity::Dimensionless, {0, kMaxDistance, true, false}))
    c.distance = *d;
  if (auto target = optional_dvec3(t, "target")) c.target = *target;
  if (auto eye = optional_dvec3(t, "position")) {
    if (glm::length(*eye - c.target) < 1e-9)
      t.fail("position", "found the eye at the target, expected a position away from target");
    c.position = *eye;
  }
  if (auto up = optional_dvec3(t, "up", true)) c.up = *up;
  if (auto fov = optional_bounded(t, "fov", Quantity::Angle, {0, 180, true, true, "deg"}))
    c.fov_deg = *fov;
  if (auto ortho = t.optional_bool("orthographic")) c.orthographic = *ortho;
  if (auto h = optional_bounded(t, "ortho_half_height", Quantity::Dimensionless,
                                {0, kMaxDistance, true, false}))
    c.ortho_half_height = *h;
}

}  // namespace toptrace::scene
