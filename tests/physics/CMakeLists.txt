toptrace_add_test(physics_tests
  SOURCES
    test_model.cpp
    test_rhs.cpp
    test_closed_forms.cpp
    test_awakened.cpp
    test_invariants.cpp
    test_convergence.cpp
    test_kinematics.cpp
    test_euler_forms.cpp
    test_sampling.cpp
    test_observables.cpp
    test_table1.cpp
    test_robustness.cpp
  LIBS toptrace_physics Boost::headers)
