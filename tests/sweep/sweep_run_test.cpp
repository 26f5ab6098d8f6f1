// Running and merging a sweep in-process: each job's folder holds what `toptrace render` writes
// for its scene (the same pixels) and result.json with numbers of physics; a complete job is
// skipped, a changed scene redoes it; the merge names missing and failed jobs.
#include "sweep/sweep_run.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "media/png.hpp"
#include "physics/closed_forms.hpp"
#include "pipeline/render_plan.hpp"
#include "regression/image_hash.hpp"
#include "sweep/job_result.hpp"
#include "sweep/sweep_merge.hpp"
#include "temp_dir.hpp"

namespace toptrace::sweep {
namespace {

namespace fs = std::filesystem;
const fs::path kData = fs::path(TOPTRACE_SOURCE_DIR) / "tests" / "sweep" / "data";

struct Copy {
  toptrace::testing::TempDir dir{"sweep-run"};
  Copy() {
    fs::copy_file(kData / "small_scene.toml", dir / "small_scene.toml");
    fs::copy_file(kData / "small_sweep.toml", dir / "small_sweep.toml");
  }
  scene::Sweep sweep() const { return scene::load_sweep(dir / "small_sweep.toml"); }
};

const auto quiet = [](const std::string&) {};
using toptrace::testing::read_file;

TEST(SweepRun, EachJobIsTheSceneRenderedAndMeasured) {
  Copy c;
  const scene::Sweep s = c.sweep();
  const fs::path out = c.dir / "out";
  const auto outcomes = run_jobs(s, out, {1, 3}, true, quiet);
  ASSERT_EQ(outcomes.size(), 2u);
  for (const JobOutcome& o : outcomes) EXPECT_EQ(o.status, JobOutcome::Status::Done) << o.message;
  EXPECT_FALSE(fs::exists(out / "job-0000"));
  // The job's still is, pixel for pixel, what `toptrace render` writes for that scene.
  const scene::Scene job_scene = scene::load_scene(s.scene, s.jobs[1].variant);
  const fs::path lone = c.dir / "lone";
  pipeline::run_plan(job_scene, pipeline::plan_scene_outputs(job_scene, lone, true, true), quiet);
  EXPECT_EQ(regression::pixel_sha256(media::read_png(out / "job-0001" / "end.png")),
            regression::pixel_sha256(media::read_png(lone / "end.png")));
  // result.json: the parameters, and the first θmax of the 20 rev/s top (an19) at (an16).
  const JobResult r = *read_result(out, s.jobs[3]);
  EXPECT_EQ(r.parameters.at(0).first, "initial.psi_dot");
  // As a value, not as TOML source text ("\"26 rev/s\"").
  std::ifstream file(out / "job-0003" / "result.json");
  const nlohmann::json raw = nlohmann::json::parse(file);
  EXPECT_EQ(raw.at("parameters").at("initial.psi_dot"), "26 rev/s");
  EXPECT_EQ(raw.at("theta_deg").at("axis"), "R3");
  EXPECT_EQ(r.theta_axis, "R3");
  EXPECT_EQ(r.outputs, std::vector<std::string>{"end.png"});
  const physics::Model m = physics::make_model(physics::cone_body(0.1, 0.12, 0.06), {});
  const physics::AwakenedTop top{physics::lagrange_params(m), 0.2, 2 * std::numbers::pi * 26};
  ASSERT_TRUE(r.report.first_maximum);
  EXPECT_NEAR(r.report.first_maximum->theta, top.theta_max(), 1e-8);
  EXPECT_NEAR(r.report.first_maximum->t, top.time_to_theta_max(), 1e-8);
  // The range comes from the dense output: its maximum is θmax itself, not the largest sample.
  EXPECT_NEAR(r.report.theta_max, top.theta_max(), 1e-8);
  EXPECT_GE(r.report.theta_max, r.report.first_maximum->theta);
  EXPECT_EQ(r.report.theta_min, 0.0);
  EXPECT_LT(r.report.drift.energy_rel, 1e-8);
  EXPECT_EQ(r.report.samples, 81u);  // 0.8 s every 10 ms
}

TEST(SweepRun, CompleteJobsAreSkippedAndAChangedSceneRedoesThem) {
  Copy c;
  const fs::path out = c.dir / "out";
  EXPECT_EQ(run_jobs(c.sweep(), out, {0}, true, quiet).front().status, JobOutcome::Status::Done);
  EXPECT_EQ(run_jobs(c.sweep(), out, {0}, true, quiet).front().status, JobOutcome::Status::Skipped);
  std::ofstream(c.dir / "small_scene.toml", std::ios::app) << "# edited\n";
  EXPECT_EQ(run_jobs(c.sweep(), out, {0}, true, quiet).front().status, JobOutcome::Status::Done);
}

TEST(SweepMerge, SummarisesCompleteJobsAndNamesTheRest) {
  Copy c;
  const scene::Sweep s = c.sweep();
  const fs::path out = c.dir / "out";
  run_jobs(s, out, {0, 2}, true, quiet);
  write_failure(out, s.jobs[3], "disk on fire");
  const MergeResult m = merge_sweep(s, out);
  EXPECT_EQ(m.complete, 2u);
  EXPECT_EQ(m.missing, std::vector<std::size_t>{1});
  ASSERT_EQ(m.failed.size(), 1u);
  EXPECT_EQ(m.failed[0].second, "disk on fire");
  std::ifstream csv(out / "summary.csv");
  std::string header, row0, row2;
  std::getline(csv, header);
  std::getline(csv, row0);
  std::getline(csv, row2);
  EXPECT_EQ(header.rfind("job,initial.psi_dot,folder,energy_rel_drift", 0), 0u) << header;
  EXPECT_EQ(row0.rfind("0,1 rev/s,job-0000,", 0), 0u) << row0;
  EXPECT_EQ(row2.rfind("2,20 rev/s,job-0002,", 0), 0u) << row2;
  // The θ columns say which axis they are of.
  EXPECT_TRUE(
      header.ends_with(",theta_min_deg,theta_max_deg,first_theta_max_deg,"
                       "first_theta_max_t_s,theta_axis"))
      << header;
  EXPECT_TRUE(row2.ends_with(",R3")) << row2;
  EXPECT_TRUE(fs::exists(out / "thumbs" / "job-0000.png"));
  std::ifstream html(out / "index.html");
  const std::string page((std::istreambuf_iterator<char>(html)), {});
  EXPECT_NE(page.find("<img src=\"thumbs/job-0002.png\""), std::string::npos);
  EXPECT_NE(page.find("failed: disk on fire"), std::string::npos);
  // Completing the set: only the missing and failed jobs run.
  const auto outcomes = run_jobs(s, out, {1, 3}, true, quiet);
  for (const JobOutcome& o : outcomes) EXPECT_EQ(o.status, JobOutcome::Status::Done);
  const MergeResult all = merge_sweep(s, out);
  EXPECT_EQ(all.complete, 4u);
  EXPECT_TRUE(all.missing.empty());
  EXPECT_TRUE(all.failed.empty());
  // omega3_drift is a drift only where Ω3 is an invariant: the cone's is a number; a result
  // that says Ω3 is none (an asymmetric body's) leaves the cell empty.
  const auto omega3_cell = [&](std::size_t job) {
    std::ifstream summary(out / "summary.csv");
    std::string line;
    for (std::size_t i = 0; i <= job + 1; ++i) std::getline(summary, line);
    std::vector<std::string> cells(1);
    for (const char ch : line) {
      if (ch == ',')
        cells.emplace_back();
      else
        cells.back().push_back(ch);
    }
    return cells.at(7);  // job, initial.psi_dot, folder, 4 drifts before it
  };
  EXPECT_NE(omega3_cell(1), "");
  EXPECT_LT(std::stod(omega3_cell(1)), 1e-6);
  JobResult moved = *read_result(out, s.jobs[1]);
  moved.report.drift.omega3_invariant = false;
  moved.report.drift.omega3_abs = 25;
  write_result(out, moved);
  merge_sweep(s, out);
  EXPECT_EQ(omega3_cell(1), "");
}

// What a job's folder holds is read as input: a corrupt or forged result is unreadable with its
// reason (file and key), one of another scene is stale, and neither is taken for complete.
TEST(SweepRun, ABrokenOrForgedResultIsNotCompleteAndSaysWhy) {
  Copy c;
  const scene::Sweep s = c.sweep();
  const fs::path out = c.dir / "out";
  run_jobs(s, out, {0}, true, quiet);
  EXPECT_EQ(job_state(s, out, s.jobs[0]).kind, JobState::Kind::Complete);
  EXPECT_EQ(job_state(s, out, s.jobs[1]).kind, JobState::Kind::Absent);
  const fs::path file = out / "job-0000" / "result.json";
  const std::string good = read_file(file);
  const auto forged = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    std::ofstream(file) << text;
    return job_state(s, out, s.jobs[0]);
  };
  JobState st = forged("\"end.png\"", "\"/etc/passwd\"");
  EXPECT_EQ(st.kind, JobState::Kind::Unreadable);
  EXPECT_EQ(st.why, file.string() +
                        ": outputs[0]: found \"/etc/passwd\", expected a path "
                        "relative to the folder (no leading '/')");
  st = forged("\"folder\": \"job-0000\"", "\"folder\": \"../x\"");
  EXPECT_EQ(st.kind, JobState::Kind::Unreadable);
  EXPECT_NE(st.why.find("job: found job 0 in folder \"../x\", expected job 0 in job-0000"),
            std::string::npos)
      << st.why;
  st = forged("\"samples\": 81", "\"samples\": -3");
  EXPECT_EQ(st.kind, JobState::Kind::Unreadable);
  EXPECT_NE(st.why.find("key 'samples': found -3"), std::string::npos) << st.why;
  st = forged("\"fingerprint\": \"", "\"fingerprint\": \"0");
  EXPECT_EQ(st.kind, JobState::Kind::Unreadable);  // 17 digits
  std::ofstream(file) << good;
  std::ofstream(c.dir / "small_scene.toml", std::ios::app) << "# edited\n";
  const scene::Sweep edited = c.sweep();
  st = job_state(edited, out, edited.jobs[0]);
  EXPECT_EQ(st.kind, JobState::Kind::Stale);
  EXPECT_NE(st.why.find("the result of another scene or other values"), std::string::npos);
  EXPECT_FALSE(is_complete(edited, out, edited.jobs[0]));
}

}  // namespace
}  // namespace toptrace::sweep
