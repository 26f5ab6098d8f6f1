#include "figures/video_figure.hpp"

#include <fmt/format.h>

#include "figures/motion_viewer.hpp"
#include "figures/run_record.hpp"
#include "pipeline/render_job.hpp"
#include "pipeline/render_plan.hpp"
#include "scene/scene_motion.hpp"

namespace toptrace::figures {

FigureRecord make_video(const FigureInput& in, const std::filesystem::path& dir, bool quiet,
                        bool& interrupted) {
  const scene::Scene& s = in.variants.front();
  const double span = scene::animation_span(s);
  FigureRecord r;
  r.name = in.def().name;
  pipeline::RenderPlan plan;
  pipeline::AnimationJob& job = plan.animation_job(s, quiet);
  job.mp4 = dir / (r.name + ".mp4");
  job.confined_to = dir;
  job.whole_or_nothing = true;  // a set's video is whole or absent, not cut by an interrupt
  plan.gltf_job(s, dir / (r.name + ".glb"));  // for the page's 3D view
  pipeline::check_plan_memory(s, plan);       // a figure set from --scenes is anyone's
  const pipeline::SceneRenderer renderer(s, span);
  std::string glb_summary;
  const std::vector<std::string> view = write_motion_view(renderer, r.name, dir, glb_summary);
  const pipeline::AnimationResult result = renderer.animate(job);
  interrupted = result.interrupted;
  r.files = {r.name + ".mp4"};
  r.files.insert(r.files.end(), view.begin(), view.end());

  r.runs.push_back(make_run_record(s.title, s, renderer.trajectory(), span));
  const options::AnimationOptions& a = s.rendering.animation;
  r.marks.push_back({"", "frames", static_cast<double>(result.frames)});
  r.marks.push_back({"", "fps", a.fps});
  r.marks.push_back({"", "speed", a.speed});
  r.notes.push_back(
      fmt::format("{}×{}, {:g} fps, {} frames ({:.1f} s of video) showing {:g} s of motion{}.",
                  s.rendering.render.width, s.rendering.render.height, a.fps, result.frames,
                  static_cast<double>(result.frames) / a.fps, span,
                  a.speed < 1 ? fmt::format(" ({:.3g}× slow motion)", 1 / a.speed) : ""));
  r.notes.push_back(
      fmt::format("{}.glb, the motion in 3D (the page’s view, Blender, any glTF "
                  "viewer): {}.",
                  r.name, glb_summary));
  return r;
}

}  // namespace toptrace::figures
