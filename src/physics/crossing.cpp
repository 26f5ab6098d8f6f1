#include "physics/crossing.hpp"

#include <algorithm>
#include <boost/math/tools/roots.hpp>
#include <cstdint>

namespace toptrace::physics {

double locate_crossing(const std::function<double(double)>& f, double lo, double hi, double f_lo,
                       double f_hi, int max_iterations) {
  if (f_lo == 0) return lo;
  if (f_hi == 0) return hi;
  boost::math::tools::eps_tolerance<double> tol(50);
  const auto cap = static_cast<std::uintmax_t>(std::max(max_iterations, 1));
  std::uintmax_t iterations = cap;
  auto [a, b] = boost::math::tools::toms748_solve(f, lo, hi, f_lo, f_hi, tol, iterations);
  // At the cap the bracket may still be wide: bisect it (f(a), f(b) keep their signs) until it
  // meets the tolerance or a and b are adjacent doubles; at most ~1100 halvings.
  if (iterations >= cap) {
    double f_a = f(a);
    if (f_a == 0) b = a;
    while (!tol(a, b)) {
      const double mid = a + 0.5 * (b - a);
      if (mid <= a || mid >= b) break;
      const double f_mid = f(mid);
      if ((f_mid < 0) == (f_a < 0)) {
        a = mid;
        f_a = f_mid;
      } else {
        b = mid;
      }
    }
  }
  return 0.5 * (a + b);
}

}  // namespace toptrace::physics
