#include "viz/camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

namespace toptrace::viz {

namespace {
constexpr double kSceneRadius = 2.0;  // everything a frame draws lies within this of the origin
}

Camera Camera::from_options(const options::CameraOptions& o) {
  Camera c;
  c.target = o.target;
  c.up = o.up;
  c.fov_deg = o.fov_deg;
  c.orthographic = o.orthographic;
  c.ortho_half_height = o.ortho_half_height;
  if (o.position) {
    c.eye = *o.position;
  } else {
    const double az = glm::radians(o.azimuth_deg);
    const double el = glm::radians(o.elevation_deg);
    const glm::dvec3 dir{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    c.eye = o.target + o.distance * (o.orbit_frame * dir);  // about e3, or about k
  }
  // Straight up or down: any up vector not parallel to the view works; keep e2 on screen.
  const glm::dvec3 forward = glm::normalize(c.target - c.eye);
  if (glm::length(glm::cross(forward, glm::normalize(c.up))) < 1e-6) c.up = {0.0, 1.0, 0.0};
  const double d = glm::length(c.eye);
  c.near_plane = std::max(0.02, d - kSceneRadius - 0.5);
  c.far_plane = d + kSceneRadius + 0.5;
  return c;
}

glm::dmat4 Camera::view() const {
  return glm::lookAt(eye, target, up);
}

glm::dmat4 Camera::projection(double aspect) const {
  if (orthographic) {
    const double h = ortho_half_height;
    return glm::ortho(-h * aspect, h * aspect, -h, h, near_plane, far_plane);
  }
  return glm::perspective(glm::radians(fov_deg), aspect, near_plane, far_plane);
}

glm::dmat4 Camera::view_projection(int width, int height) const {
  return projection(static_cast<double>(width) / height) * view();
}

glm::dvec2 Camera::project(const glm::dvec3& world, int width, int height, double* depth) const {
  const glm::dvec4 clip = view_projection(width, height) * glm::dvec4(world, 1.0);
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  if (depth) *depth = 0.5 * ndc.z + 0.5;
  // GL window coordinates are bottom-up; images are top-down.
  return {(0.5 * ndc.x + 0.5) * width, (0.5 - 0.5 * ndc.y) * height};
}

glm::dvec3 Camera::toward_viewer(const glm::dvec3& world) const {
  if (orthographic) return glm::normalize(eye - target);
  return glm::normalize(eye - world);
}

}  // namespace toptrace::viz
