// SceneRenderer's glTF file: the motion it simulated, as the scene's view draws it.
#include "gltf/motion_glb.hpp"
#include "pipeline/render_job.hpp"
#include "scene/scene_motion.hpp"

namespace toptrace::pipeline {

gltf::Glb SceneRenderer::gltf(const GltfJob& job) const {
  const options::RenderOptions& size = scene_.rendering.render;
  gltf::Glb glb =
      gltf::motion_glb(trajectory_, scene_.rendering.view, scene::animation_span(scene_),
                       scene_.title, static_cast<double>(size.width) / size.height);
  gltf::write_glb(job.path, glb.bytes, job.confined_to);
  return glb;
}

}  // namespace toptrace::pipeline
