#pragma once
// Where a function of time crosses zero inside a bracket (private to src/physics): the one root
// finder behind events and turning points. Boost stays in crossing.cpp.
#include <functional>

namespace toptrace::physics {

// A t in [lo, hi] where f crosses zero, given f(lo) = f_lo and f(hi) = f_hi of opposite signs
// (or one of them 0): TOMS 748 to a relative 2^-49 (≤ 1e-13 s for t < 50 s), finished by
// bisection of the bracket it left when it reaches `max_iterations` first.
double locate_crossing(const std::function<double(double)>& f, double lo, double hi, double f_lo,
                       double f_hi, int max_iterations = 200);

}  // namespace toptrace::physics
