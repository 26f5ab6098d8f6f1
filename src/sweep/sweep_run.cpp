#include "sweep/sweep_run.hpp"

#include <fmt/format.h>

#include "options/limits.hpp"
#include "physics/run_report.hpp"
#include "pipeline/render_plan.hpp"
#include "pipeline/scene_axis.hpp"
#include "sweep/job_result.hpp"
#include "util/error.hpp"
#include "util/interrupt.hpp"

namespace toptrace::sweep {
namespace {

namespace fs = std::filesystem;

JobResult run_one(const scene::Sweep& sweep, const fs::path& dir, const scene::SweepJob& job,
                  bool quiet, bool still, bool& interrupted) {
  const scene::Scene s = scene::load_scene(sweep.scene, job.variant);
  const fs::path folder = job_folder(dir, job);
  // The pictures: the scene's [[output]] list, as `toptrace render SCENE -o folder` writes it,
  // but confined to the sweep's folder, so a link at the job's folder is refused too; a video is
  // whole or absent (an interrupted job is not complete, and leaves no part of one). A scene
  // without [[output]] gets render's default still only when asked (--still): a job writes what
  // the scene names, and its numbers.
  pipeline::RenderPlan plan;
  if (!s.rendering.outputs.empty() || still)
    plan = pipeline::plan_scene_outputs(s, folder, true, quiet);
  plan.confine_to(dir);
  plan.animation.whole_or_nothing = true;
  JobResult r;
  if (!plan.outputs.empty()) {
    const pipeline::AnimationResult a = pipeline::run_plan(s, plan, [&](const std::string& line) {
      if (!quiet) std::fputs((line + "\n").c_str(), stderr);
    });
    interrupted = a.interrupted;
  }
  for (const pipeline::PlannedOutput* o : plan.in_writing_order())
    r.outputs.push_back(o->path.lexically_relative(folder).generic_string());
  // The numbers: what `toptrace simulate` reports, and the first maximum of θ.
  r.dt = s.simulation.dt.value_or(options::kDefaultSampleInterval);
  r.duration = s.simulation.duration;
  r.integrator = std::string(physics::method_name(s.simulation.integrator.method));
  // θ of the axis the scene's pictures trace ([view.trace].axis), as they show it.
  const pipeline::SceneAxis axis = pipeline::traced_axis_of(s);
  r.theta_axis = axis.key;
  r.report = physics::report_run(physics::make_model(s.body, s.gravity), s.initial,
                                 s.simulation.integrator, r.duration, r.dt, axis.body);
  r.job = job.index;
  r.folder = job.folder;
  r.fingerprint = fingerprint(sweep, job);
  for (std::size_t i = 0; i < sweep.keys.size(); ++i)
    r.parameters.emplace_back(sweep.keys[i], job.values_json[i]);
  return r;
}

}  // namespace

fs::path job_folder(const fs::path& dir, const scene::SweepJob& job) {
  return dir / job.folder;
}
fs::path result_file(const fs::path& dir, const scene::SweepJob& job) {
  return job_folder(dir, job) / kResultFile;
}
fs::path failure_file(const fs::path& dir, const scene::SweepJob& job) {
  return job_folder(dir, job) / kFailureFile;
}

JobState job_state(const scene::Sweep& sweep, const fs::path& dir, const scene::SweepJob& job) {
  try {
    const std::optional<JobResult> r = read_result(dir, job);
    if (!r) return {JobState::Kind::Absent, {}, std::nullopt};
    const std::string want = fingerprint(sweep, job);
    if (r->fingerprint != want)
      return {JobState::Kind::Stale,
              fmt::format("{}: the result of another scene or other values (fingerprint {}, "
                          "expected {})",
                          result_file(dir, job).string(), r->fingerprint, want),
              std::nullopt};
    return {JobState::Kind::Complete, {}, *r};
  } catch (const InputError& e) {
    return {JobState::Kind::Unreadable, e.what(), std::nullopt};
  }
}

bool is_complete(const scene::Sweep& sweep, const fs::path& dir, const scene::SweepJob& job) {
  return job_state(sweep, dir, job).kind == JobState::Kind::Complete;  // a broken one is redone
}

std::vector<JobOutcome> run_jobs(const scene::Sweep& sweep, const fs::path& dir,
                                 const std::vector<std::size_t>& jobs, bool quiet,
                                 const std::function<void(const std::string&)>& say, bool still) {
  std::vector<JobOutcome> out;
  InterruptGuard guard;
  for (const std::size_t j : jobs) {
    const scene::SweepJob& job = sweep.jobs.at(j);
    if (interrupted()) {
      out.push_back({j, JobOutcome::Status::Interrupted, "not started: interrupted"});
      continue;
    }
    if (is_complete(sweep, dir, job)) {
      out.push_back({j, JobOutcome::Status::Skipped, "complete already"});
      say(fmt::format("sweep: job {} ({}) complete already, skipped", j, job.folder));
      continue;
    }
    remove_failure(dir, job);  // only a record this job left
    try {
      bool stopped = false;
      const JobResult r = run_one(sweep, dir, job, quiet, still, stopped);
      if (stopped) {  // its video is discarded; the job is not complete
        out.push_back({j, JobOutcome::Status::Interrupted, "interrupted"});
        continue;
      }
      write_result(dir, r);
      out.push_back({j, JobOutcome::Status::Done, fmt::format("{} files", r.outputs.size() + 1)});
      say(fmt::format("sweep: job {} ({}) done: {}", j, job.folder, job.variant.describe()));
    } catch (const Interrupted&) {  // stopped inside its integration: not complete, not failed
      out.push_back({j, JobOutcome::Status::Interrupted, "interrupted"});
    } catch (const std::exception& e) {
      // The job's error is kept whatever happens to its record: a failed.json that cannot be
      // written (a full disk, a link) adds its own reason and the sweep goes on.
      std::string error = e.what();
      try {
        write_failure(dir, job, error);
      } catch (const std::exception& record) {
        error += fmt::format("; and its {} could not be written: {}", kFailureFile, record.what());
      }
      out.push_back({j, JobOutcome::Status::Failed, error});
      say(fmt::format("sweep: job {} ({}) failed", j, job.folder));  // the reason: the summary
    }
  }
  return out;
}

}  // namespace toptrace::sweep
