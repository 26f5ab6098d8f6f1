#include "pipeline/scene_axis.hpp"

#include "viz/traced_axis.hpp"

namespace toptrace::pipeline {

SceneAxis traced_axis_of(const scene::Scene& scene) {
  const viz::TracedAxis axis = viz::traced_axis(physics::make_model(scene.body, scene.gravity),
                                                scene.rendering.view.trace.axis);
  return {Eigen::Vector3d(axis.body.x, axis.body.y, axis.body.z), axis.key};
}

}  // namespace toptrace::pipeline
