#include "physics/integrator.hpp"

#include <stdexcept>
#include <string>

#include "physics/integrator_impl.hpp"

namespace toptrace::physics {

Method method_from_name(std::string_view name) {
  for (Method m : kAllMethods)
    if (method_name(m) == name) return m;
  throw std::invalid_argument("unknown integrator \"" + std::string(name) +
                              "\" (expected adaptive, dopri5, geometric or rk4)");
}

std::string_view method_name(Method m) {
  switch (m) {
    case Method::Adaptive:
      return "adaptive";
    case Method::Dopri5:
      return "dopri5";
    case Method::Geometric:
      return "geometric";
    case Method::RK4:
      return "rk4";
  }
  return "?";
}

std::unique_ptr<Integrator> make_integrator(const Model& model, const State& initial,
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

}  // namespace toptrace::physics
