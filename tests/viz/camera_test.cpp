// Camera: orbit placement and the projection of world points to top-down pixels, checked
// against the pinhole geometry computed by hand.
#include "viz/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace toptrace::viz {
namespace {

TEST(Camera, OrbitAnglesPlaceTheEye) {
  options::CameraOptions o;
  o.azimuth_deg = 90.0;
  o.elevation_deg = 30.0;
  o.distance = 4.0;
  o.target = glm::dvec3(0.0);
  const Camera c = Camera::from_options(o);
  EXPECT_NEAR(c.eye.x, 0.0, 1e-12);
  EXPECT_NEAR(c.eye.y, 4.0 * std::cos(glm::radians(30.0)), 1e-12);
  EXPECT_NEAR(c.eye.z, 4.0 * std::sin(glm::radians(30.0)), 1e-12);
}

TEST(Camera, ExplicitPositionWins) {
  options::CameraOptions o;
  o.position = glm::dvec3(1.0, 2.0, 3.0);
  EXPECT_EQ(Camera::from_options(o).eye, glm::dvec3(1.0, 2.0, 3.0));
}

TEST(Camera, TargetProjectsToTheImageCentre) {
  options::CameraOptions o;
  o.target = glm::dvec3(0.1, -0.2, 0.3);
  const Camera c = Camera::from_options(o);
  const glm::dvec2 p = c.project(o.target, 640, 360);
  EXPECT_NEAR(p.x, 320.0, 1e-9);
  EXPECT_NEAR(p.y, 180.0, 1e-9);
}

TEST(Camera, PerspectiveEdgeOfTheFieldOfViewIsTheTopRow) {
  // Eye on the −e2 axis looking at the origin, e3 up: a point at height d·tan(fov/2) in the
  // target plane lies on the top edge (y = 0), one at −d·tan(fov/2)·aspect on the left edge.
  Camera c;
  c.eye = glm::dvec3(0.0, -5.0, 0.0);
  c.target = glm::dvec3(0.0);
  c.up = glm::dvec3(0.0, 0.0, 1.0);
  c.fov_deg = 40.0;
  const double h = 5.0 * std::tan(glm::radians(20.0));
  const glm::dvec2 top = c.project({0.0, 0.0, h}, 800, 400);
  EXPECT_NEAR(top.x, 400.0, 1e-9);
  EXPECT_NEAR(top.y, 0.0, 1e-9);
  const glm::dvec2 left = c.project({-2.0 * h, 0.0, 0.0}, 800, 400);
  EXPECT_NEAR(left.x, 0.0, 1e-9);
  // e1 points right when looking along +e2 with e3 up.
  EXPECT_GT(c.project({0.5, 0.0, 0.0}, 800, 400).x, 400.0);
}

TEST(Camera, OrthographicScaleIsHalfHeightPerHalfImage) {
  Camera c;
  c.eye = glm::dvec3(0.0, -5.0, 0.0);
  c.orthographic = true;
  c.ortho_half_height = 2.0;
  // Depth does not matter in a parallel projection.
  const glm::dvec2 a = c.project({0.0, 1.0, 1.0}, 400, 400);
  const glm::dvec2 b = c.project({0.0, -1.0, 1.0}, 400, 400);
  EXPECT_NEAR(a.y, 100.0, 1e-9);
  EXPECT_NEAR(b.y, 100.0, 1e-9);
}

TEST(Camera, DepthIsInsideTheUnitRangeForTheScene) {
  const Camera c = Camera::from_options(options::CameraOptions{});
  double near_depth = 0.0, far_depth = 0.0;
  c.project(c.toward_viewer(glm::dvec3(0.0)) * 1.7, 100, 100, &near_depth);
  c.project(-c.toward_viewer(glm::dvec3(0.0)) * 1.7, 100, 100, &far_depth);
  EXPECT_GT(near_depth, 0.0);
  EXPECT_LT(far_depth, 1.0);
  EXPECT_LT(near_depth, far_depth);
}

TEST(Camera, LookingStraightDownKeepsAValidUpVector) {
  options::CameraOptions o;
  o.elevation_deg = 90.0;
  const Camera c = Camera::from_options(o);
  const glm::dvec2 p = c.project({0.0, 0.5, 0.0}, 200, 200);
  EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
  EXPECT_LT(p.y, 100.0);  // e2 shown upward
}

}  // namespace
}  // namespace toptrace::viz
