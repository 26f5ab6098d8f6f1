// The "done when" of issue 3: a scene for an asymmetric body with an off-axis centre of mass,
// run through `toptrace simulate`, matches an independent integration of (hb8, hb9) written here
// (classical RK4 on R and Ω with a tiny fixed step, no code shared with src/physics) to 1e-8.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <string>

#include "csv_rows.hpp"
#include "subprocess.hpp"

namespace toptrace::app {
namespace {

using testing::Csv;
using testing::parse_csv;
struct Body {
  Eigen::Matrix3d I;       // about the fixed point, kg m²
  double mass = 0;         // kg
  Eigen::Vector3d com;     // m
  double a = 0;            // m/s²
  Eigen::Vector3d k;       // unit
  Eigen::Vector3d omega0;  // rad/s
};

// Inertia about the centre of mass (principal moments 4, 7, 9 × 1e-4 kg m², axes turned off the
// lab axes), moved to the fixed point by the parallel-axis theorem: a body that exists.
Body asymmetric_body() {
  Body b;
  b.mass = 0.25;
  b.com = Eigen::Vector3d(0.015, -0.01, 0.06);
  const Eigen::Matrix3d Q = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  const Eigen::Matrix3d I_cm = Q * Eigen::Vector3d(4e-4, 7e-4, 9e-4).asDiagonal() * Q.transpose();
  b.I = I_cm +
        b.mass * (b.com.squaredNorm() * Eigen::Matrix3d::Identity() - b.com * b.com.transpose());
  b.I = 0.5 * (b.I + b.I.transpose());
  b.a = 9.8;
  b.k = Eigen::Vector3d(0.1, -0.2, 1.0).normalized();
  b.omega0 = Eigen::Vector3d(2.0, -1.0, 30.0);
  return b;
}

std::string num(double x) {
  char s[40];
  std::snprintf(s, sizeof s, "%.17g", x);
  return s;
}

std::string vec(const Eigen::Vector3d& v) {
  std::string out = "[";  // appended: GCC 12 warns falsely on "[" + string&& (bug 105329)
  out += num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]";
  return out;
}

std::string scene_of_body(const Body& b, const std::string& integrator) {
  std::string rows;
  for (int i = 0; i < 3; ++i) rows += (i ? ", " : "") + vec(b.I.row(i).transpose());
  return "# asymmetric body, off-axis centre of mass\n[body]\ninertia_tensor = [" + rows +
         "]\nmass = " + num(b.mass) + "\ncom = " + vec(b.com) + "\n[gravity]\ng = " + num(b.a) +
         "\nk = " + vec(b.k) + "\n[initial]\nomega = " + vec(b.omega0) +
         "\n[simulation]\nduration = 2.0\nintegrator = \"" + integrator +
         "\"\ntolerance = 1e-13\ndt = 0.05\n";
}

// (hb8): I Ω̇ = [IΩ, Ω] + b [Rᵀk, z(0)], with b z(0) = a μ com; (hb9): Ṙ = R [Ω]×.
struct Derivative {
  Eigen::Matrix3d R_dot;
  Eigen::Vector3d omega_dot;
};

Derivative rhs(const Body& b, const Eigen::Matrix3d& I_inv, const Eigen::Matrix3d& R,
               const Eigen::Vector3d& w) {
  Eigen::Matrix3d cross;
  cross << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  const Eigen::Vector3d K = R.transpose() * b.k;
  return {R * cross, I_inv * ((b.I * w).cross(w) + b.a * b.mass * K.cross(b.com))};
}

void rk4_step(const Body& b, const Eigen::Matrix3d& I_inv, double h, Eigen::Matrix3d& R,
              Eigen::Vector3d& w) {
  const Derivative k1 = rhs(b, I_inv, R, w);
  const Derivative k2 = rhs(b, I_inv, R + 0.5 * h * k1.R_dot, w + 0.5 * h * k1.omega_dot);
  const Derivative k3 = rhs(b, I_inv, R + 0.5 * h * k2.R_dot, w + 0.5 * h * k2.omega_dot);
  const Derivative k4 = rhs(b, I_inv, R + h * k3.R_dot, w + h * k3.omega_dot);
  R += h / 6 * (k1.R_dot + 2 * k2.R_dot + 2 * k3.R_dot + k4.R_dot);
  w += h / 6 * (k1.omega_dot + 2 * k2.omega_dot + 2 * k3.omega_dot + k4.omega_dot);
}

class SimulateIndependent : public ::testing::TestWithParam<const char*> {};

TEST_P(SimulateIndependent, MatchesRk4OfHb8Hb9To1e8) {
  const Body b = asymmetric_body();
  // The body really is asymmetric with an off-axis centre of mass.
  const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(b.I).eigenvalues();
  ASSERT_GT(moments[1] - moments[0], 1e-5);
  ASSERT_GT(moments[2] - moments[1], 1e-5);
  ASSERT_GT(std::abs(b.I(0, 1)), 1e-6);
  ASSERT_GT(b.com.head<2>().norm(), 0.01);

  const TempDir dir("independent");
  const std::string scene = dir.write("asym.toml", scene_of_body(b, GetParam())).string();
  const RunResult r = run_toptrace("simulate " + scene);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv csv = parse_csv(r.out);
  ASSERT_EQ(csv.rows.size(), 41u);

  const Eigen::Matrix3d I_inv = b.I.inverse();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d w = b.omega0;
  constexpr int kStepsPerSample = 5000;  // h = 1e-5 s: RK4 error far below 1e-10 here
  constexpr double h = 0.05 / kStepsPerSample;
  double worst_R = 0, worst_omega = 0, worst_energy = 0, worst_km = 0;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    if (i > 0)
      for (int s = 0; s < kStepsPerSample; ++s) rk4_step(b, I_inv, h, R, w);
    const std::vector<double>& row = csv.rows[i];
    ASSERT_EQ(row.size(), 15u);
    EXPECT_NEAR(row[0], 0.05 * static_cast<double>(i), 1e-15);
    for (int m = 0; m < 3; ++m)
      for (int n = 0; n < 3; ++n)
        worst_R = std::max(worst_R, std::abs(row[1 + 3 * m + n] - R(m, n)));
    for (int m = 0; m < 3; ++m) worst_omega = std::max(worst_omega, std::abs(row[10 + m] - w[m]));
    // (hb13): E = ½ ΩᵀIΩ + a μ (Rᵀk, com), (k, m) = (Rᵀk, IΩ).
    const Eigen::Vector3d K = R.transpose() * b.k;
    const double energy = 0.5 * w.dot(b.I * w) + b.a * b.mass * K.dot(b.com);
    worst_energy = std::max(worst_energy, std::abs(row[13] - energy));
    worst_km = std::max(worst_km, std::abs(row[14] - K.dot(b.I * w)));
  }
  std::printf(
      "[ %s ] max |dR| = %.3g, max |dOmega| = %.3g rad/s, max |dE| = %.3g J, "
      "max |d(k,m)| = %.3g J s\n",
      GetParam(), worst_R, worst_omega, worst_energy, worst_km);
  EXPECT_LT(worst_R, 1e-8);
  EXPECT_LT(worst_omega, 1e-8);
  EXPECT_LT(worst_energy, 1e-8);
  EXPECT_LT(worst_km, 1e-8);
  // The motion is not trivial: the body has turned well away from R(0) = 1.
  EXPECT_GT((R - Eigen::Matrix3d::Identity()).norm(), 0.5);
}

INSTANTIATE_TEST_SUITE_P(Integrators, SimulateIndependent, ::testing::Values("adaptive", "dopri5"));

}  // namespace
}  // namespace toptrace::app
