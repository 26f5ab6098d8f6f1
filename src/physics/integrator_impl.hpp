#pragma once
// Factories of the concrete integrators (private to src/physics).
#include <memory>

#include "physics/integrator.hpp"

namespace toptrace::physics {

std::unique_ptr<Integrator> make_adaptive_integrator(const Model&, const State&,
                                                     const IntegratorOptions&);
std::unique_ptr<Integrator> make_geometric_integrator(const Model&, const State&,
                                                      const IntegratorOptions&);
std::unique_ptr<Integrator> make_rk4_integrator(const Model&, const State&,
                                                const IntegratorOptions&);

}  // namespace toptrace::physics
