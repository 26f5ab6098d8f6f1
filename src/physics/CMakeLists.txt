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
  drift_json.cpp
  crossing.cpp
  observable_registry.cpp
  nutation_bounds.cpp
  observable_events.cpp
)
# nlohmann/json for the drift's one JSON form (drift_json.hpp forward-declares it only).
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(toptrace_physics PUBLIC toptrace_util Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE Boost::headers)
