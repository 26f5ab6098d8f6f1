// Classical fixed-step Runge–Kutta 4 on (hb8, hb9): the reference the benchmarks compare with.
// Dense output is cubic Hermite from the end-point values and derivatives.
#include <stdexcept>

#include "physics/euler_poisson.hpp"
#include "physics/integrator_impl.hpp"

namespace toptrace::physics {
namespace {

class Rk4Integrator final : public Integrator {
 public:
  Rk4Integrator(const Model& model, const State& initial, const IntegratorOptions& o)
      : model_(model), h_(o.step), y1_(pack(initial)) {
    if (!(h_ > 0)) throw std::invalid_argument("rk4 integrator: step must be positive");
    f(y1_, f1_);
    y0_ = y1_;
    f0_ = f1_;
  }
  void step() override {
    y0_ = y1_;
    f0_ = f1_;
    Packed k2, k3, k4, tmp;
    axpy(y0_, h_ / 2, f0_, tmp);
    f(tmp, k2);
    axpy(y0_, h_ / 2, k2, tmp);
    f(tmp, k3);
    axpy(y0_, h_, k3, tmp);
    f(tmp, k4);
    for (std::size_t i = 0; i < y1_.size(); ++i)
      y1_[i] = y0_[i] + h_ / 6 * (f0_[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    f(y1_, f1_);  // FSAL-like: reused as the next step's k1
    ++steps_;
    t0_ = t1_;
    t1_ = static_cast<double>(steps_) * h_;
  }
  double t_begin() const override { return t0_; }
  double t_end() const override { return t1_; }
  State state() const override { return unpack(y1_); }
  State state_at(double t) const override {
    const double s = (t - t0_) / h_;
    const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
    const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
    Packed y{};
    for (std::size_t i = 0; i < y.size(); ++i)
      y[i] = h00 * y0_[i] + h10 * h_ * f0_[i] + h01 * y1_[i] + h11 * h_ * f1_[i];
    return unpack(y);
  }
  std::int64_t rhs_evaluations() const override { return evaluations_; }
  std::int64_t steps() const override { return steps_; }

 private:
  void f(const Packed& y, Packed& dydt) {
    ++evaluations_;
    euler_poisson_rhs(model_, y, dydt);
  }
  static void axpy(const Packed& y, double a, const Packed& x, Packed& out) {
    for (std::size_t i = 0; i < y.size(); ++i) out[i] = y[i] + a * x[i];
  }

  Model model_;
  double h_;
  Packed y0_{}, f0_{}, y1_{}, f1_{};
  double t0_ = 0, t1_ = 0;
  std::int64_t steps_ = 0, evaluations_ = 0;
};

}  // namespace

std::unique_ptr<Integrator> make_rk4_integrator(const Model& model, const State& initial,
                                                const IntegratorOptions& o) {
  return std::make_unique<Rk4Integrator>(model, initial, o);
}

}  // namespace toptrace::physics
