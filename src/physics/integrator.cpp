#include "physics/integrator.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "physics/integrator_impl.hpp"
#include "util/interrupt.hpp"

namespace toptrace::physics {
namespace {

std::string seconds(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g s", t);
  return text;
}

bool is_finite(const State& s) {
  return s.R.allFinite() && s.omega.allFinite();
}

// Wraps every integrator so that no run returns garbage or crawls forever: each step is
// checked after the fact (one state copy and 12 isfinite per step, a few ns).
class GuardedIntegrator final : public Integrator {
 public:
  GuardedIntegrator(std::unique_ptr<Integrator> inner, const IntegratorOptions& o)
      : inner_(std::move(inner)),
        adaptive_(o.method == Method::Adaptive || o.method == Method::Dopri5),
        max_steps_(o.max_steps) {}

  void step() override {
    const double t0 = inner_->t_end();
    // A fast top takes billions of steps between two samples: the flag is read here, not only
    // by the loops that call step() (util/interrupt.hpp).
    if (++since_poll_ >= kInterruptPollSteps) {
      since_poll_ = 0;
      if (interrupted())
        throw Interrupted(std::string("interrupted by ") + interrupt_signal_name() +
                          " at t = " + seconds(t0) + " of the integration");
    }
    if (adaptive_ && max_steps_ > 0 && inner_->steps() >= max_steps_)
      throw IntegrationError(t0, "the adaptive integrator used its budget of " +
                                     std::to_string(max_steps_) + " steps (" +
                                     seconds(t0 / static_cast<double>(max_steps_)) +
                                     " per step on average); the motion is too fast for the "
                                     "tolerance, or the duration too long");
    inner_->step();
    const double t1 = inner_->t_end();
    if (!std::isfinite(t1) || !is_finite(inner_->state()))
      throw IntegrationError(t0,
                             "the state is not finite any more: the motion blew up (is |Omega| "
                             "or the inertia extreme, or the first trial step too long?)");
    if (adaptive_ && !(t1 - t0 >= kMinAdaptiveStep))
      throw IntegrationError(t0, "the step size collapsed to " + seconds(t1 - t0) +
                                     ", below the floor of " + seconds(kMinAdaptiveStep) +
                                     "; the motion is too fast or too stiff for the tolerance");
  }
  double t_begin() const override { return inner_->t_begin(); }
  double t_end() const override { return inner_->t_end(); }
  State state() const override { return inner_->state(); }
  State state_at(double t) const override { return inner_->state_at(t); }
  std::int64_t rhs_evaluations() const override { return inner_->rhs_evaluations(); }
  std::int64_t steps() const override { return inner_->steps(); }

 private:
  std::unique_ptr<Integrator> inner_;
  bool adaptive_;
  std::int64_t max_steps_;
  int since_poll_ = 0;  // steps since the interrupt flag was last read
};

std::unique_ptr<Integrator> make_unguarded(const Model& model, const State& initial,
                                           const IntegratorOptions& options) {
  switch (options.method) {
    case Method::Adaptive:
    case Method::Dopri5:
      return make_adaptive_integrator(model, initial, options);
    case Method::Geometric:
      return make_geometric_integrator(model, initial, options);
    case Method::RK4:
      return make_rk4_integrator(model, initial, options);
  }
  throw std::invalid_argument("make_integrator: unknown method");
}

}  // namespace

IntegrationError::IntegrationError(double t, const std::string& why)
    : RuntimeError("integration stopped at t = " + seconds(t) + ": " + why), t_(t) {}

std::string_view method_name(Method m) {
  for (std::size_t i = 0; i < kAllMethods.size(); ++i)
    if (kAllMethods[i] == m) return kMethodNames[i];
  return "?";
}

bool is_fixed_step(Method m) {
  return m == Method::Geometric || m == Method::RK4;
}

std::unique_ptr<Integrator> make_integrator(const Model& model, const State& initial,
                                            const IntegratorOptions& options) {
  return std::make_unique<GuardedIntegrator>(make_unguarded(model, initial, options), options);
}

}  // namespace toptrace::physics
