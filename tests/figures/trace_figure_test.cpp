// The numbers beside a trace figure are of the curve in it: the CSV's rows are the traced axis'
// tip (z(t) for a body whose centre of mass is off R3: row 1 was R3, 90° away from the picture's
// start, before issue 22), the run records which axis and its circles θ1, θ2 (the cubic's roots
// for a Lagrange top, the integrated extremes otherwise), and the drift table shows |ΔΩ3| only
// where Ω3 is an invariant.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "figures/figure_input.hpp"
#include "figures/page.hpp"
#include "figures/panels_3d.hpp"
#include "physics/nutation_bounds.hpp"
#include "temp_dir.hpp"

namespace toptrace::figures {
namespace {

constexpr double kDeg = 180 / std::numbers::pi;
constexpr const char* kTraceHead = "# Fig. \"T\": \"A trace.\"\n# Shows: the traced axis.\n";
constexpr const char* kRender = "[render]\nsize = \"160x120\"\nmsaa = 1\n";
constexpr const char* kAsym =
    "[body]\ninertia_tensor = [[2.0e-3, 1.0e-4, -5.0e-5], [1.0e-4, 3.0e-3, 2.0e-4], "
    "[-5.0e-5, 2.0e-4, 1.6e-3]]\nmass = 0.2\ncom = [0.01, -0.02, 0.05]\n";

struct TraceRow {
  int panel = 0;
  double t = 0, x = 0, y = 0, z = 0, angle_deg = 0;
  std::string axis;
};

std::vector<TraceRow> read_trace(const std::filesystem::path& file, std::string& header) {
  std::ifstream in(file);
  std::getline(in, header);
  std::vector<TraceRow> rows;
  for (std::string line; std::getline(in, line);) {
    std::stringstream fields(line);
    std::string f[7];
    for (std::string& x : f) std::getline(fields, x, ',');
    rows.push_back({std::stoi(f[0]), std::stod(f[1]), std::stod(f[2]), std::stod(f[3]),
                    std::stod(f[4]), std::stod(f[5]), f[6]});
  }
  return rows;
}

double mark_value(const FigureRecord& r, const std::string& name) {
  for (const Mark& m : r.marks)
    if (m.name == name) return m.value;
  ADD_FAILURE() << "no mark " << name;
  return NAN;
}

// θ1, θ2 of the figure's (first) Lagrange top: the roots of its cubic, computed here.
physics::AngleRange cubic_roots(const FigureInput& in) {
  const physics::Model m = physics::make_model(in.variants[0].body, in.variants[0].gravity);
  return *physics::lagrange_nutation_bounds(m, in.variants[0].initial);
}

FigureRecord make(const toptrace::testing::TempDir& dir, const std::string& scene,
                  FigureInput& in) {
  const auto file =
      dir.write("f.toml", std::string(kTraceHead) + scene + kRender +
                              "[figure]\nname = \"fig-t\"\nkind = \"trace-panels\"\n");
  in = read_figure_input(file, "f.toml");
  return make_3d_panels(in, dir.path());
}

TEST(TraceFigure, CsvAndRunDescribeTheTracedAxisOfABodyWithItsCentreOfMassOffR3) {
  const toptrace::testing::TempDir dir("trace-figure");
  FigureInput in;
  const FigureRecord r =
      make(dir,
           std::string(kAsym) +
               "[initial]\nomega = [1.5, -0.8, 25.0]\n[simulation]\nduration = 1.0\n"
               "tolerance = 1e-12\n",
           in);
  std::string header;
  const std::vector<TraceRow> rows = read_trace(dir / "fig-t.csv", header);
  EXPECT_EQ(header, "panel,t_s,x,y,z,angle_to_k_deg,axis");
  ASSERT_GT(rows.size(), 50u);
  // Row 1 is z(0) = com/|com| (R(0) = 1), where the picture's trace starts.
  const Eigen::Vector3d z0 = Eigen::Vector3d(0.01, -0.02, 0.05).normalized();
  EXPECT_EQ(rows.front().t, 0.0);
  EXPECT_NEAR(rows.front().x, z0.x(), 1e-12);
  EXPECT_NEAR(rows.front().y, z0.y(), 1e-12);
  EXPECT_NEAR(rows.front().z, z0.z(), 1e-12);
  for (const TraceRow& row : rows) EXPECT_EQ(row.axis, "com");
  ASSERT_EQ(r.runs.size(), 1u);
  const RunRecord& run = r.runs.front();
  EXPECT_EQ(run.traced_axis, "com");
  EXPECT_FALSE(run.bounds_from_cubic);
  EXPECT_FALSE(run.drift.omega3_invariant);
  // θ1, θ2 are the extremes of the curve in the CSV: every row within them, and the rows (0.5°
  // apart at most) come within 0.05° of both.
  double lo = 180, hi = 0;
  for (const TraceRow& row : rows) {
    EXPECT_GE(row.angle_deg, run.theta_bounds_deg[0] - 1e-9);
    EXPECT_LE(row.angle_deg, run.theta_bounds_deg[1] + 1e-9);
    lo = std::min(lo, row.angle_deg);
    hi = std::max(hi, row.angle_deg);
  }
  EXPECT_NEAR(lo, run.theta_bounds_deg[0], 0.05);
  EXPECT_NEAR(hi, run.theta_bounds_deg[1], 0.05);
  // The page: Ω3 is no invariant of this body, and the circles' source is said.
  const std::string page = figure_set_page({r}, {});
  EXPECT_NE(page.find("not an invariant of this body"), std::string::npos);
  EXPECT_NE(page.find("(com, integrated)"), std::string::npos);
  EXPECT_NE(page.find("“integrated”: the extremes of the integrated motion"), std::string::npos);
  EXPECT_EQ(page.find("“cubic”"), std::string::npos);
}

// A Lagrange top started by Euler angles (R(0) ≠ 1): its circles are the cubic's roots, the
// first row is R3(0) = the third column of Rz(φ) Rx(θ) Rz(ψ), |ΔΩ3| is a drift.
TEST(TraceFigure, LagrangeTopRecordsTheRootsOfTheCubic) {
  const toptrace::testing::TempDir dir("trace-figure");
  FigureInput in;
  const FigureRecord r =
      make(dir,
           "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
           "[initial]\nmotion = \"euler\"\ntheta = \"30 deg\"\nphi = \"40 deg\"\n"
           "theta_dot = 0\nphi_dot = 0\npsi_dot = \"12 rev/s\"\n"
           "[simulation]\nduration = 1.2\ntolerance = 1e-12\n"
           "[view.trace]\nbounds = true\n",
           in);
  std::string header;
  const std::vector<TraceRow> rows = read_trace(dir / "fig-t.csv", header);
  const double th = 30 / kDeg, ph = 40 / kDeg;
  EXPECT_NEAR(rows.front().x, std::sin(th) * std::sin(ph), 1e-12);
  EXPECT_NEAR(rows.front().y, -std::sin(th) * std::cos(ph), 1e-12);
  EXPECT_NEAR(rows.front().z, std::cos(th), 1e-12);
  EXPECT_NEAR(rows.front().angle_deg, 30.0, 1e-9);
  EXPECT_EQ(rows.front().axis, "R3");
  const RunRecord& run = r.runs.front();
  EXPECT_EQ(run.traced_axis, "R3");
  EXPECT_TRUE(run.bounds_from_cubic);
  EXPECT_TRUE(run.drift.omega3_invariant);
  const physics::AngleRange roots = cubic_roots(in);
  EXPECT_NEAR(run.theta_bounds_deg[0], roots.min * kDeg, 1e-12);
  EXPECT_NEAR(run.theta_bounds_deg[1], roots.max * kDeg, 1e-12);
  EXPECT_NEAR(run.theta_bounds_deg[0], 30.0, 1e-7);  // let go at rest: a cusp at θ0
  double hi = 0;
  for (const TraceRow& row : rows) hi = std::max(hi, row.angle_deg);
  EXPECT_NEAR(hi, run.theta_bounds_deg[1], 0.05);
  // One number per quantity: the marks are the turning points located on the dense output, the
  // cubic's roots to the integration's accuracy (1e-7° asked; tolerance 1e-12 gives ~1e-10°),
  // not the largest of the trace's samples (which fell 1e-4° short at 0.5° spacing).
  EXPECT_NEAR(mark_value(r, "trace_angle_to_k_min_deg"), roots.min * kDeg, 1e-7);
  EXPECT_NEAR(mark_value(r, "trace_angle_to_k_max_deg"), roots.max * kDeg, 1e-7);
  const std::string page = figure_set_page({r}, {});
  EXPECT_NE(page.find("(R3, cubic)"), std::string::npos);
  EXPECT_NE(page.find("“cubic”: the roots in [−1, 1] of the cubic in cos θ"), std::string::npos);
  EXPECT_EQ(page.find("“integrated”"), std::string::npos);
  EXPECT_EQ(page.find("not an invariant"), std::string::npos);
}

// The case: at the default tolerance the largest sample of the trace was 4.7e-4° below
// the cubic's θ2 while the run beside it gave the root. Now the marks are the event-located
// turning points of the dense output, the roots to 1e-7° at the default tolerance too, and a
// figure's numbers agree with its run record.
TEST(TraceFigure, MarksAreTheTurningPointsOfTheDenseOutputAtTheDefaultTolerance) {
  const toptrace::testing::TempDir dir("trace-figure");
  FigureInput in;
  const FigureRecord r =
      make(dir,
           "[body]\ncone = { mass = 0.1, height = 0.12, radius = 0.06 }\n"
           "[initial]\nmotion = \"euler\"\ntheta = \"30 deg\"\ntheta_dot = 0\nphi_dot = "
           "\"1 rev/s\"\npsi_dot = \"20 rev/s\"\n[simulation]\nduration = 2.0\n",
           in);
  const physics::AngleRange roots = cubic_roots(in);
  const RunRecord& run = r.runs.front();
  ASSERT_TRUE(run.bounds_from_cubic);
  EXPECT_GT(roots.max - roots.min, 1.0 / kDeg);  // a real nutation, several turning points
  EXPECT_NEAR(mark_value(r, "trace_angle_to_k_min_deg"), roots.min * kDeg, 1e-7);
  EXPECT_NEAR(mark_value(r, "trace_angle_to_k_max_deg"), roots.max * kDeg, 1e-7);
  EXPECT_NEAR(mark_value(r, "trace_angle_to_k_max_deg"), run.theta_bounds_deg[1], 1e-7);
  std::printf("θ1 %.10f° (mark %.10f°), θ2 %.10f° (mark %.10f°)\n", roots.min * kDeg,
              mark_value(r, "trace_angle_to_k_min_deg"), roots.max * kDeg,
              mark_value(r, "trace_angle_to_k_max_deg"));
}

}  // namespace
}  // namespace toptrace::figures
