// Error-controlled integration of (hb8, hb9) with dense output, through Boost.Odeint.
//
// Two steppers: Bulirsch–Stoer (extrapolation, variable order up to 16, dense output with
// interpolation error control) — the default, because at the 1e-10…1e-13 tolerances the
// closed-form checks need it takes several times fewer right-hand-side evaluations than
// Dormand–Prince 5(4), whose dense output is only 4th order. Dopri5 stays for moderate
// tolerances and as a cross-check. See bench/physics for the work–precision figures.
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <string>

#include "physics/euler_poisson.hpp"
#include "physics/integrator_impl.hpp"

namespace toptrace::physics {
namespace {

namespace odeint = boost::numeric::odeint;

// The right-hand side as Odeint wants it; counts evaluations through a pointer because Odeint
// copies the system object.
struct System {
  const Model* model;
  std::int64_t* evaluations;
  void operator()(const Packed& y, Packed& dydt, double /*t*/) const {
    ++*evaluations;
    euler_poisson_rhs(*model, y, dydt);
  }
};

bool finite(const Packed& y) {
  for (double v : y)
    if (!std::isfinite(v)) return false;
  return true;
}

template <class DenseStepper>
class OdeintIntegrator final : public Integrator {
 public:
  OdeintIntegrator(const Model& model, const State& initial, DenseStepper stepper,
                   double first_step)
      : model_(model), stepper_(std::move(stepper)) {
    stepper_.initialize(pack(initial), 0.0, first_step);
  }
  void step() override {
    const double t0 = t_end();
    const Packed y0 = stepper_.current_state();
    double dt = stepper_.current_time_step();
    while (true) {
      try {
        stepper_.do_step(System{&model_, &evaluations_});
      } catch (const odeint::odeint_error& e) {  // 500 rejected trial steps in a row
        throw IntegrationError(t0, std::string("the error control failed (") + e.what() +
                                       "); the motion is too fast or too stiff for the tolerance");
      }
      // Odeint accepts a trial step whose error estimate overflowed to NaN (every comparison
      // with NaN is false), e.g. a first step of 1e-4 s at |Ω| = 1e6 rad/s: the state, or the
      // next step size computed from that error, is then not finite. Go back and try a 16×
      // shorter one; the guard of make_integrator reports what is left below the floor.
      if (finite(stepper_.current_state()) && std::isfinite(stepper_.current_time_step())) break;
      dt /= 16;
      if (!(dt >= kMinAdaptiveStep)) break;
      stepper_.initialize(y0, t0, dt);
    }
    ++steps_;
  }
  double t_begin() const override { return stepper_.previous_time(); }
  double t_end() const override { return stepper_.current_time(); }
  State state() const override { return unpack(stepper_.current_state()); }
  State state_at(double t) const override {
    Packed y{};
    // calc_state is logically const but not declared so in Odeint.
    const_cast<DenseStepper&>(stepper_).calc_state(t, y);
    return unpack(y);
  }
  std::int64_t rhs_evaluations() const override { return evaluations_; }
  std::int64_t steps() const override { return steps_; }

 private:
  Model model_;
  DenseStepper stepper_;
  std::int64_t evaluations_ = 0;
  std::int64_t steps_ = 0;
};

}  // namespace

std::unique_ptr<Integrator> make_adaptive_integrator(const Model& model, const State& initial,
                                                     const IntegratorOptions& o) {
  const double tol = o.tolerance;
  if (o.method == Method::Dopri5) {
    auto stepper =
        odeint::make_dense_output(tol, tol, o.max_step, odeint::runge_kutta_dopri5<Packed>());
    return std::make_unique<OdeintIntegrator<decltype(stepper)>>(model, initial, std::move(stepper),
                                                                 o.step);
  }
  using BS = odeint::bulirsch_stoer_dense_out<Packed>;
  BS stepper(tol, tol, 1.0, 1.0, o.max_step, /*control_interpolation=*/true);
  return std::make_unique<OdeintIntegrator<BS>>(model, initial, std::move(stepper), o.step);
}

}  // namespace toptrace::physics
