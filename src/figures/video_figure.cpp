#include "figures/video_figure.hpp"

#include <fmt/format.h>

#include "figures/motion_viewer.hpp"
#include "figures/run_record.hpp"
#include "gltf/motion_glb.hpp"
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
  // One path from plan to pixels, as `toptrace render` draws the scene: the video (whole or
  // absent, not cut by an interrupt), the scene beside it when [animation].beside names one, and
  // the glTF file of the page's 3D view, whose bytes the viewer's data holds.
  pipeline::RenderPlan plan;
  plan.animation.quiet = quiet;
  plan.animation.whole_or_nothing = true;
  plan.add(s, scene::OutputDef::Kind::Mp4, dir / (r.name + ".mp4"));
  plan.add(s, scene::OutputDef::Kind::Gltf, dir / motion_view_files(r.name)[0]);
  plan.confine_to(dir);
  std::string glb_summary;
  const auto viewer = [&](const pipeline::SceneRenderer& renderer, const pipeline::PlannedOutput&,
                          const gltf::Glb* glb) {
    if (!glb) return;
    glb_summary = gltf::describe(glb->stats);
    write_viewer_data(renderer, r.name, dir, glb->bytes);
    r.runs.push_back(make_run_record(s.title, s, renderer.trajectory(), span));
  };
  // The memory checked before the simulation (a figure set from --scenes is anyone's).
  const pipeline::AnimationResult result = pipeline::run_plan(
      s, plan, [](const std::string&) {}, nullptr, viewer);
  interrupted = result.interrupted;
  r.files = {r.name + ".mp4"};
  for (std::string& file : motion_view_files(r.name)) r.files.push_back(std::move(file));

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
