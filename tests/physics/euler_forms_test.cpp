// The paper's Euler-angle equations (ss6.1–ss6.3) and the textbook ones from (ss7.1) against
// the frame-free equations (hb8, hb9) on the same motion, on a window where θ stays away from 0.
#include <gtest/gtest.h>

#include <boost/numeric/odeint.hpp>
#include <numbers>

#include "physics/euler_angles.hpp"
#include "physics/euler_equivalence.hpp"
#include "physics_test_util.hpp"

namespace toptrace::physics {
namespace {

struct Window {
  double t0 = 0, t1 = 0;
};

// Frame-free samples every 1 ms; the window starts where θ > 0.4 and ends before θ leaves
// [0.2, π − 0.2], at most 1 s long.
Window find_window(const std::vector<State>& states, double dt) {
  Window w;
  std::size_t i = 0;
  while (i < states.size() && std::acos(states[i].R(2, 2)) < 0.4) ++i;
  w.t0 = w.t1 = static_cast<double>(i) * dt;
  for (; i < states.size(); ++i) {
    const double th = std::acos(states[i].R(2, 2));
    if (th < 0.2 || th > std::numbers::pi - 0.2 || static_cast<double>(i) * dt > w.t0 + 1.0) break;
    w.t1 = static_cast<double>(i) * dt;
  }
  return w;
}

// Largest ‖R(φ, θ, ψ) − R_frame_free‖ over the window, the Euler-angle system started from the
// frame-free state at t0.
double max_difference(const Model& m, const State& s0, EulerForm form, double* window_length) {
  const double dt = 1e-3;
  std::vector<double> times;
  for (double t = 0; t <= 3.0; t += dt) times.push_back(t);
  auto integrator = make_integrator(m, s0, {Method::Adaptive, 1e-13});
  const std::vector<State> states = sample_at(*integrator, times);
  const Window w = find_window(states, dt);
  *window_length = w.t1 - w.t0;
  const auto i0 = static_cast<std::size_t>(std::lround(w.t0 / dt));
  const auto i1 = static_cast<std::size_t>(std::lround(w.t1 / dt));

  const LagrangeEulerTop top{m.inertia(1, 1), m.inertia(2, 2), m.b, m.k.y(), m.k.z()};
  const EulerAngles e0 = euler_from_rotation(states[i0].R);
  EulerPacked y = euler_pack(top, e0, euler_rates_from_omega(e0, states[i0].omega));
  namespace odeint = boost::numeric::odeint;
  odeint::bulirsch_stoer<EulerPacked> stepper(1e-13, 1e-13);
  double diff = 0;
  double t = w.t0;
  for (std::size_t i = i0 + 1; i <= i1; ++i) {
    const double t_next = static_cast<double>(i) * dt;
    odeint::integrate_adaptive(
        stepper,
        [&](const EulerPacked& x, EulerPacked& dx, double) { euler_rhs(top, form, x, dx); }, y, t,
        t_next, 1e-5);
    t = t_next;
    EulerAngles e;
    EulerRates r;
    euler_unpack(top, y, e, r);
    diff = std::max(diff, (rotation_from_euler(e) - states[i].R).cwiseAbs().maxCoeff());
  }
  return diff;
}

State perturbed(State s) {
  s.omega.x() += 1.5;  // adds nutation on top of the closed-form motion
  return s;
}
}  // namespace

TEST(EulerForms, PaperFormMatchesFrameFreeForAnInclinedK) {
  const Model m = testing::cone_model(Eigen::Vector3d::UnitY());
  const HorizontalTop top{lagrange_params(m), 2 * std::numbers::pi * 20};
  double window = 0;
  const double d = max_difference(m, perturbed(top.initial()), EulerForm::Paper, &window);
  EXPECT_GT(window, 0.2);
  EXPECT_LT(d, 1e-8) << "window " << window << " s";
}

TEST(EulerForms, TextbookFormMatchesFrameFreeWhenKIsE3) {
  const Model m = testing::cone_model();
  const AwakenedTop top{lagrange_params(m), 3.0, 2 * std::numbers::pi * 10};
  double window = 0;
  const double d = max_difference(m, top.initial(), EulerForm::Textbook, &window);
  EXPECT_GT(window, 0.2);
  EXPECT_LT(d, 1e-8) << "window " << window << " s";
}

// The paper's point (Sect. IV): with k ≠ e3 the textbook potential b cosθ gives another motion.
TEST(EulerForms, TextbookFormDepartsFromFrameFreeForAnInclinedK) {
  const Model m = testing::cone_model(Eigen::Vector3d::UnitY());
  const HorizontalTop top{lagrange_params(m), 2 * std::numbers::pi * 20};
  double window = 0;
  const double d = max_difference(m, perturbed(top.initial()), EulerForm::Textbook, &window);
  EXPECT_GT(d, 1e-2);
}

}  // namespace toptrace::physics

namespace toptrace::physics {
namespace {

// compare_euler_forms on an inclined top with nutation (k at 60° from R3(0)): the paper's
// equations and the textbook ones in a frame with e3 = k give the frame-free motion to
// integration accuracy; the textbook potential in the paper's frame gives another motion.
TEST(EulerEquivalence, TextbookInTheKFrameIsTheSameMotion) {
  const double beta = std::numbers::pi / 3;
  const Model m = testing::cone_model(Eigen::Vector3d(0, std::sin(beta), std::cos(beta)));
  const InclinedTop top{lagrange_params(m), std::sin(beta), std::cos(beta), 3.0};
  const EquivalenceReport r = compare_euler_forms(m, perturbed(top.initial()));
  std::printf(
      "window %.3f..%.3f s (%d samples): paper %.2e, textbook in k frame %.2e, textbook "
      "in the paper's frame %.2e\n",
      r.t0, r.t1, r.samples, r.paper_vs_frame_free, r.textbook_k_frame_vs_frame_free,
      r.textbook_paper_frame_vs_frame_free);
  EXPECT_GT(r.t1 - r.t0, 0.5);
  EXPECT_GT(r.samples, 500);
  EXPECT_LT(r.paper_vs_frame_free, 1e-8);
  EXPECT_LT(r.textbook_k_frame_vs_frame_free, 1e-8);
  EXPECT_GT(r.textbook_paper_frame_vs_frame_free, 1e-2);
}

}  // namespace
}  // namespace toptrace::physics
