# Physics: the equations, integrators and closed forms against each other and against the paper.
toptrace_add_test(physics_tests
  SOURCES
    model_test.cpp
    rhs_test.cpp
    closed_forms_test.cpp
    awakened_test.cpp
    invariants_test.cpp
    convergence_test.cpp
    kinematics_test.cpp
    euler_forms_test.cpp
    sampling_test.cpp
    observables_test.cpp
    observable_registry_test.cpp
    nutation_bounds_test.cpp
    observable_events_test.cpp
    table1_test.cpp
    robustness_test.cpp
    work_bound_test.cpp
  LIBS toptrace_physics Boost::headers)
