#include "physics/euler_equivalence.hpp"

#include <Eigen/Geometry>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "physics/euler_angles.hpp"
#include "physics/integrator.hpp"
#include "physics/sampling.hpp"
#include "util/interrupt.hpp"

namespace toptrace::physics {
namespace {

namespace odeint = boost::numeric::odeint;

// Rows: the basis of a lab frame whose e3' is k (e1' = e1, e2' = k × e1): R' = Q R.
Eigen::Matrix3d k_frame(const Eigen::Vector3d& k) {
  const Eigen::Vector3d e1 = Eigen::Vector3d::UnitX(), e3 = k.normalized();
  Eigen::Matrix3d Q;
  Q.row(0) = e1.transpose();
  Q.row(1) = e3.cross(e1).transpose();
  Q.row(2) = e3.transpose();
  return Q;
}

double sin_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.cross(b).norm();
}

// One Euler-angle system, stepped from sample to sample.
class EulerRun {
 public:
  EulerRun(const LagrangeEulerTop& top, EulerForm form, const Eigen::Matrix3d& R,
           const Eigen::Vector3d& omega, double t0, double tolerance)
      : top_(top), form_(form), t_(t0), stepper_(tolerance, tolerance) {
    const EulerAngles e = euler_from_rotation(R);
    y_ = euler_pack(top_, e, euler_rates_from_omega(e, omega));
  }
  // R3 in this run's lab frame at t.
  Eigen::Vector3d axis_at(double t) {
    odeint::integrate_adaptive(
        stepper_,
        [this](const EulerPacked& x, EulerPacked& dx, double) { euler_rhs(top_, form_, x, dx); },
        y_, t_, t, 1e-4,
        [this](const EulerPacked&, double) {
          // A fast top takes many steps per sample: the flag is read inside (util/interrupt.hpp).
          if (++steps_since_poll_ < kInterruptPollSteps) return;
          steps_since_poll_ = 0;
          throw_if_interrupted("the Euler-angle comparison was not finished");
        });
    t_ = t;
    EulerAngles e;
    EulerRates r;
    euler_unpack(top_, y_, e, r);
    return rotation_from_euler(e).col(2);
  }

 private:
  LagrangeEulerTop top_;
  EulerForm form_;
  double t_;
  int steps_since_poll_ = 0;
  EulerPacked y_{};
  odeint::bulirsch_stoer<EulerPacked> stepper_;
};

}  // namespace

EquivalenceReport compare_euler_forms(const Model& model, const State& initial,
                                      const EquivalenceOptions& o) {
  const LagrangeParams p = lagrange_params(model);
  if (std::abs(model.k.x()) > 1e-12 || std::abs(model.k.y()) < 1e-6)
    throw std::invalid_argument("compare_euler_forms: needs k = (0, k2, k3) with k2 != 0");
  const Eigen::Matrix3d Q = k_frame(model.k);
  const Eigen::Vector3d e3 = Eigen::Vector3d::UnitZ();

  // The frame-free run, sampled every dt; the window starts where both frames' θ are clear of
  // the poles (with a margin) and ends where either comes within min_sin_theta of one.
  auto frame_free = make_integrator(model, initial, {Method::Adaptive, o.tolerance});
  auto clear = [&](const State& s, double margin) {
    const Eigen::Vector3d r3 = s.R.col(2);
    return sin_angle(r3, e3) > o.min_sin_theta + margin &&
           sin_angle(r3, model.k) > o.min_sin_theta + margin;
  };
  EquivalenceReport report;
  const double search = 20.0;  // s
  State s = initial;
  double t = 0;
  for (; t <= search && !clear(s, 0.1); t += o.sample_dt)
    s = sample_at(*frame_free, std::vector<double>{t + o.sample_dt}).front();
  if (!clear(s, 0.1))
    throw std::runtime_error("compare_euler_forms: R3 never leaves the poles of either frame");
  report.t0 = report.t1 = t;

  const LagrangeEulerTop paper{p.I2, p.I3, p.b, model.k.y(), model.k.z()};
  const LagrangeEulerTop along_k{p.I2, p.I3, p.b, 0.0, 1.0};
  EulerRun paper_run(paper, EulerForm::Paper, s.R, s.omega, t, o.tolerance);
  EulerRun textbook_k(along_k, EulerForm::Textbook, Q * s.R, s.omega, t, o.tolerance);
  EulerRun textbook_paper(paper, EulerForm::Textbook, s.R, s.omega, t, o.tolerance);
  while (report.t1 + o.sample_dt <= report.t0 + o.max_window) {
    const double next = report.t1 + o.sample_dt;
    const State ff = sample_at(*frame_free, std::vector<double>{next}).front();
    if (!clear(ff, 0.0)) break;
    const Eigen::Vector3d truth = Q * ff.R.col(2);
    report.paper_vs_frame_free =
        std::max(report.paper_vs_frame_free, (Q * paper_run.axis_at(next) - truth).norm());
    report.textbook_k_frame_vs_frame_free =
        std::max(report.textbook_k_frame_vs_frame_free, (textbook_k.axis_at(next) - truth).norm());
    report.textbook_paper_frame_vs_frame_free =
        std::max(report.textbook_paper_frame_vs_frame_free,
                 (Q * textbook_paper.axis_at(next) - truth).norm());
    report.t1 = next;
    ++report.samples;
  }
  return report;
}

}  // namespace toptrace::physics
