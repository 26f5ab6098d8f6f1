#pragma once
// A pinhole (or parallel) camera: view and projection matrices and the projection of world
// points to pixels. The renderer draws with exactly these matrices, so a pixel found here is the
// pixel drawn there (tests and the label overlay rely on it).
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "options/view_options.hpp"

namespace toptrace::viz {

struct Camera {
  glm::dvec3 eye{0.0, -5.0, 0.0};  // world position
  glm::dvec3 target{0.0};          // looked-at point
  glm::dvec3 up{0.0, 0.0, 1.0};    // world direction shown upward
  double fov_deg = 30.0;           // vertical field of view (perspective), deg
  bool orthographic = false;
  double ortho_half_height = 1.5;  // world units (orthographic)
  double near_plane = 0.1;         // world units along the view direction
  double far_plane = 20.0;

  // Eye from orbit angles (or the explicit position), near/far fitted to a scene of radius 2.
  static Camera from_options(const options::CameraOptions& options);

  glm::dmat4 view() const;
  glm::dmat4 projection(double aspect) const;  // aspect = width / height; GL clip space
  glm::dmat4 view_projection(int width, int height) const;

  // Pixel coordinates, x to the right and y downward from the top-left corner of the image;
  // pixel (i, j) covers [i, i+1) × [j, j+1). `depth` (optional) gets the window depth in [0, 1].
  glm::dvec2 project(const glm::dvec3& world, int width, int height, double* depth = nullptr) const;
  // Unit vector from a world point toward the viewer (constant when orthographic).
  glm::dvec3 toward_viewer(const glm::dvec3& world) const;
};

}  // namespace toptrace::viz
