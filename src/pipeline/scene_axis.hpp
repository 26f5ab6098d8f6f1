#pragma once
// The body axis a scene's pictures trace ([view.trace].axis, viz::traced_axis), for the numbers
// that describe the same curve elsewhere (a sweep job's θ range).
#include <Eigen/Core>
#include <string>

#include "scene/scene.hpp"

namespace toptrace::pipeline {

struct SceneAxis {
  Eigen::Vector3d body = Eigen::Vector3d::UnitZ();  // unit, body axes
  std::string key = "R3";                           // "R1", "R2", "R3", "com"
};

SceneAxis traced_axis_of(const scene::Scene& scene);

}  // namespace toptrace::pipeline
