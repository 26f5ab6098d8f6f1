// [view.camera]: an orbit about the target (azimuth, elevation, distance) or an explicit eye;
// the orbit's angles measured about e3 or, with about = "k", about k.
#include <array>
#include <glm/geometric.hpp>
#include <string>

#include "physics/euler_angles.hpp"
#include "scene/value_readers.hpp"
#include "scene/view_sections.hpp"

namespace toptrace::scene {
namespace {

constexpr std::array<std::string_view, 10> kCameraKeys = {
    "about",  "azimuth", "elevation", "distance",     "position",
    "target", "up",      "fov",       "orthographic", "ortho_half_height"};
constexpr std::array<std::string_view, 4> kOrbitKeys = {"about", "azimuth", "elevation",
                                                        "distance"};
constexpr std::array<std::string_view, 2> kAboutNames = {"e3", "k"};
constexpr double kDefaultTargetHeight = 0.22;  // world units along the orbit's pole
constexpr double kMaxDistance = 1000;          // world units (the sphere has radius 1)

}  // namespace

void read_view_camera(const TableReader& t, options::CameraOptions& c, const glm::dvec3& k) {
  t.refuse_unknown_keys(kCameraKeys);
  if (t.has("position"))
    for (std::string_view key : kOrbitKeys)
      if (t.has(key))
        t.fail(key, "found both 'position' and '" + std::string(key) +
                        "', expected one of them: position = [x, y, z] places the eye, "
                        "about/azimuth/elevation/distance orbit the target");
  if (optional_choice(t, "about", kAboutNames) == std::size_t{1}) {
    // The lab frame along k (the one the Euler angles are taken in): azimuth about k, elevation
    // above the plane ⟂ k, k up on screen and the target above the fixed point along k.
    const Eigen::Matrix3d q = physics::frame_along_k(Eigen::Vector3d(k.x, k.y, k.z));
    for (int col = 0; col < 3; ++col)
      for (int row = 0; row < 3; ++row) c.orbit_frame[col][row] = q(row, col);
    c.up = k;
    c.target = kDefaultTargetHeight * k;
  }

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
