#include "physics/integrator.hpp"

#include "physics/integrator_impl.hpp"

namespace toptrace::physics {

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
