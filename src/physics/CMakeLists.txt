# Physics: Eigen (and Boost.Odeint/Boost.Math inside .cpp files only). No GL, no I/O.
add_library(toptrace_physics STATIC
  body.cpp
  euler_poisson.cpp
  invariants.cpp
  euler_angles.cpp
  integrator.cpp
  adaptive_integrator.cpp
  geometric_integrator.cpp
  rk4_integrator.cpp
  sampling.cpp
  closed_forms.cpp
  observables.cpp
  table1.cpp
  euler_equivalence.cpp
  run_report.cpp
  crossing.cpp
  observable_registry.cpp
  nutation_bounds.cpp
)
target_link_libraries(toptrace_physics PUBLIC toptrace_util Eigen3::Eigen PRIVATE Boost::headers)
