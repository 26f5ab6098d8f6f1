// Structure-preserving integration of (hb8, hb9): a splitting H = T + U of the Hamiltonian
// (hb7.3.1), each part's flow computed exactly on SO(3) × R³.
//
//  U = b (k, R z(0)): the gravity kick. R is fixed and M = IΩ gains h b [Rᵀk, z(0)] (hb8).
//  T = ½ Mᵀ I⁻¹ M: free rotation, in principal axes. For a symmetric body (two equal moments
//     I_e, the odd one I_s on axis s) T = |M|²/(2I_e) + (1/I_s − 1/I_e) M_s²/2; the two parts
//     commute and each is a rotation, so the free flow is exact. Otherwise T = Σ M_i²/(2I_i),
//     composed symmetrically (T1 T2 T3 T2 T1), each a rotation about a principal axis.
//
// Strang composition gives order 2; Yoshida's triple jump order 4. The attitude is a unit
// quaternion renormalised every step, so ‖RᵀR − 1‖ stays at round-off for any run length, and
// the energy error stays bounded (no secular drift): the method is symplectic.
#include <Eigen/Geometry>
#include <cmath>

#include "physics/euler_poisson.hpp"
#include "physics/integrator_impl.hpp"

namespace toptrace::physics {
namespace {

struct Phase {
  Eigen::Quaterniond q;  // principal body axes in lab: R_p = R P, as a unit quaternion
  Eigen::Vector3d M;     // angular momentum in principal axes, kg m²/s
};

class SplittingFlow {
 public:
  explicit SplittingFlow(const Model& model)
      : P_(model.principal_axes),
        I_(model.principal_moments),
        k_(model.k),
        bz_(model.b * (model.principal_axes.transpose() * model.z0)) {
    for (int s = 0; s < 3; ++s) {
      const int i = (s + 1) % 3, j = (s + 2) % 3;
      if (moments_equal(I_[i], I_[j], I_.maxCoeff())) {
        symmetric_axis_ = s;
        break;
      }
    }
  }

  Phase to_phase(const State& s) const {
    const Eigen::Matrix3d Rp = s.R * P_;
    return {Eigen::Quaterniond(Rp).normalized(), I_.cwiseProduct(P_.transpose() * s.omega)};
  }
  State to_state(const Phase& p) const {
    State s;
    s.R = p.q.toRotationMatrix() * P_.transpose();
    s.omega = P_ * p.M.cwiseQuotient(I_);
    return s;
  }

  // Ṁ = b [K, z(0)] with K = R_pᵀ k in principal axes (hb8), R fixed.
  void kick(Phase& p, double h) const {
    const Eigen::Vector3d K = p.q.conjugate() * k_;
    p.M += h * K.cross(bz_);
  }

  void free_rotation(Phase& p, double h) const {
    if (symmetric_axis_ >= 0) {
      const int s = symmetric_axis_;
      const double I_e = I_[(s + 1) % 3];
      // |M|²/(2I_e): Ω = M/I_e, M constant in the body, R_p ← R_p exp(h [M/I_e]×).
      rotate_body(p, p.M / I_e * h);
      // (1/I_s − 1/I_e) M_s²/2: Ω = (1/I_s − 1/I_e) M_s e_s.
      rotate_body(p, Eigen::Vector3d::Unit(s) * ((1 / I_[s] - 1 / I_e) * p.M[s] * h));
    } else {
      axis_flow(p, 0, h / 2);
      axis_flow(p, 1, h / 2);
      axis_flow(p, 2, h);
      axis_flow(p, 1, h / 2);
      axis_flow(p, 0, h / 2);
    }
  }

 private:
  // R_p ← R_p Rot(θ) and M ← Rot(θ)ᵀ M: the body turns by the rotation vector θ (body axes);
  // M, fixed in the lab, is seen turning the other way.
  static void rotate_body(Phase& p, const Eigen::Vector3d& theta) {
    const double angle = theta.norm();
    if (angle == 0) return;
    const Eigen::Quaterniond dq(Eigen::AngleAxisd(angle, theta / angle));
    p.q = p.q * dq;
    p.M = dq.conjugate() * p.M;
  }
  void axis_flow(Phase& p, int i, double h) const {
    rotate_body(p, Eigen::Vector3d::Unit(i) * (p.M[i] / I_[i] * h));
  }

  Eigen::Matrix3d P_;
  Eigen::Vector3d I_;
  Eigen::Vector3d k_;
  Eigen::Vector3d bz_;  // b z(0) in principal axes
  int symmetric_axis_ = -1;
};

class GeometricIntegrator final : public Integrator {
 public:
  GeometricIntegrator(const Model& model, const State& initial, const IntegratorOptions& o)
      : flow_(model), h_(o.step), order_(o.order), begin_(flow_.to_phase(initial)), end_(begin_) {
    if (!(h_ > 0)) throw std::invalid_argument("geometric integrator: step must be positive");
    if (order_ != 2 && order_ != 4)
      throw std::invalid_argument("geometric integrator: order 2 or 4");
  }
  void step() override {
    begin_ = end_;
    t_begin_ = t_end_;
    advance(end_, h_);
    end_.q.normalize();
    ++steps_;
    t_end_ = static_cast<double>(steps_) * h_;  // no accumulated round-off in t
  }
  double t_begin() const override { return t_begin_; }
  double t_end() const override { return t_end_; }
  State state() const override { return flow_.to_state(end_); }
  // A partial step from t_begin: the method's own approximation at t, of the same order.
  State state_at(double t) const override {
    if (t >= t_end_) return state();
    Phase p = begin_;
    const double dt = t - t_begin_;
    if (dt > 0) advance(p, dt);
    p.q.normalize();
    return flow_.to_state(p);
  }
  std::int64_t rhs_evaluations() const override { return kicks_; }
  std::int64_t steps() const override { return steps_; }

 private:
  // One Strang step: kick h/2, free h, kick h/2 (one torque evaluation per step when chained).
  void strang(Phase& p, double h) const {
    flow_.kick(p, h / 2);
    flow_.free_rotation(p, h);
    flow_.kick(p, h / 2);
    ++kicks_;
  }
  void advance(Phase& p, double h) const {
    if (order_ == 2) return strang(p, h);
    // Yoshida (1990) triple jump: w1 = 1/(2 − 2^{1/3}), w0 = 1 − 2 w1.
    const double w1 = 1 / (2 - std::cbrt(2.0)), w0 = 1 - 2 * w1;
    strang(p, w1 * h);
    strang(p, w0 * h);
    strang(p, w1 * h);
  }

  SplittingFlow flow_;
  double h_;
  int order_;
  Phase begin_, end_;
  double t_begin_ = 0, t_end_ = 0;
  std::int64_t steps_ = 0;
  mutable std::int64_t kicks_ = 0;
};

}  // namespace

std::unique_ptr<Integrator> make_geometric_integrator(const Model& model, const State& initial,
                                                      const IntegratorOptions& o) {
  return std::make_unique<GeometricIntegrator>(model, initial, o);
}

}  // namespace toptrace::physics
