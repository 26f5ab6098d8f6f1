#pragma once
// Integrators of (hb8, hb9) behind one interface: step, dense output, evaluation count.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "physics/body.hpp"
#include "physics/state.hpp"
#include "util/error.hpp"

namespace toptrace::physics {

enum class Method {
  Adaptive,   // Boost.Odeint Bulirsch–Stoer with dense output: high order, error-controlled
  Dopri5,     // Boost.Odeint Dormand–Prince 5(4) with dense output
  Geometric,  // splitting: exact free-rotation sub-flows and gravity kicks on SO(3)
  RK4,        // classical fixed-step Runge–Kutta, the reference for benchmarks
};

// Every method and the name users give it (scene files, messages), in the order they are listed.
inline constexpr std::array kAllMethods = {Method::Adaptive, Method::Dopri5, Method::Geometric,
                                           Method::RK4};
inline constexpr std::array<std::string_view, kAllMethods.size()> kMethodNames = {
    "adaptive", "dopri5", "geometric", "rk4"};

std::string_view method_name(Method m);
// Fixed step size (no error control): the step count is the cost.
bool is_fixed_step(Method m);

struct IntegratorOptions {
  Method method = Method::Adaptive;
  double tolerance = 1e-10;  // adaptive methods: absolute and relative error per step
  double step = 1e-4;        // fixed-step methods: step size, s; adaptive: first trial step
  double max_step = 0.05;    // adaptive: cap on the step, s (keeps dense output well sampled)
  int order = 2;             // geometric: 2 (Strang) or 4 (Yoshida triple jump)
  // Adaptive methods: give up after this many steps (a run that crawls just above the step
  // floor would otherwise take hours). Fixed-step methods take duration/step steps, which the
  // scene layer bounds. 0 = no budget.
  std::int64_t max_steps = 100'000'000;
};

// An adaptive step shorter than this stops the run: the motion is too fast or too stiff for the
// tolerance (|Ω| ≳ 1e7 rad/s with dopri5, ≳ 1e8 rad/s with Bulirsch–Stoer), and it would never
// finish. A real top spinning at 50 rev/s takes steps of ≥ 1e-4 s even at tolerance 1e-14.
inline constexpr double kMinAdaptiveStep = 1e-9;  // s

// A run that cannot go on: the state stopped being finite (the motion blew up), the adaptive
// step collapsed below kMinAdaptiveStep, the step budget ran out, or the error control failed.
// t() is the simulated time reached, where the state was last good; the message names it.
class IntegrationError : public RuntimeError {
 public:
  IntegrationError(double t, const std::string& why);
  double t() const { return t_; }

 private:
  double t_;
};

// Advances one step at a time; between steps, any state in [t_begin, t_end] can be read.
class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual void step() = 0;
  virtual double t_begin() const = 0;
  virtual double t_end() const = 0;
  virtual State state() const = 0;  // at t_end()
  // Dense output; t must lie in [t_begin(), t_end()].
  virtual State state_at(double t) const = 0;
  virtual std::int64_t rhs_evaluations() const = 0;
  virtual std::int64_t steps() const = 0;
};

// Starts at t = 0 in `initial`. Every step() is guarded: it throws IntegrationError instead of
// returning a non-finite state, a step below kMinAdaptiveStep, or a step past max_steps.
std::unique_ptr<Integrator> make_integrator(const Model& model, const State& initial,
                                            const IntegratorOptions& options);

}  // namespace toptrace::physics
