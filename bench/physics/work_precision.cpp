// Work–precision of every integrator on the horizontal top (an23), as JSON for bench/run, with
// the problem itself (inertia, b, z(0), k, the initial state and the closed-form R at t = 5 s)
// so that another integrator (SciPy's DOP853, bench/scipy_work_precision.py) can solve the same
// equations (hb8, hb9) and be scored against the same exact answer.
//   build/bench/physics/work_precision > wp.json
// Per run: error = max |R(5 s) − R_closed(5 s)| over the 9 entries, right-hand-side evaluations,
// wall time (median of 3 runs, ms).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "physics/closed_forms.hpp"
#include "physics/sampling.hpp"

namespace {

using namespace toptrace::physics;
constexpr double kT = 5.0;

nlohmann::json matrix(const Eigen::Matrix3d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({m(i, 0), m(i, 1), m(i, 2)});
  return rows;
}
nlohmann::json vector(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

}  // namespace

int main() {
  // The problem of bench_physics: the cone of (an17) with k = e2, spinning at 20 rev/s.
  const Model model =
      make_model(cone_body(0.1, 0.12, 0.06), Gravity{9.8, Eigen::Vector3d::UnitY()});
  const HorizontalTop top{lagrange_params(model), 2 * std::numbers::pi * 20};
  const State start = top.initial();

  nlohmann::json out;
  out["problem"] = {{"motion", "horizontal top (an23), cone (an17), k = e2, psi_dot0 = 20 rev/s"},
                    {"inertia", matrix(model.inertia)},
                    {"b", model.b},
                    {"z0", vector(model.z0)},
                    {"k", vector(model.k)},
                    {"R0", matrix(start.R)},
                    {"omega0", vector(start.omega)},
                    {"t", kT},
                    {"R_exact", matrix(top.R(kT))}};

  struct Run {
    std::string name, setting;
    IntegratorOptions options;
  };
  std::vector<Run> runs;
  for (int e = 6; e <= 14; e += 1) {
    const double tol = std::pow(10.0, -e);
    runs.push_back({"adaptive", "tol 1e-" + std::to_string(e), {Method::Adaptive, tol}});
    runs.push_back({"dopri5", "tol 1e-" + std::to_string(e), {Method::Dopri5, tol, 1e-4, 0.05}});
  }
  for (int steps = 1000; steps <= 256000; steps *= 2) {
    const std::string per_s = std::to_string(steps) + " steps/s";
    const double h = 1.0 / steps;
    runs.push_back({"rk4", per_s, {Method::RK4, 0, h}});
    runs.push_back({"geometric (Strang)", per_s, {Method::Geometric, 0, h, 0, 2}});
    if (steps <= 128000)
      runs.push_back({"geometric (Yoshida 4)", per_s, {Method::Geometric, 0, h, 0, 4}});
  }

  for (const Run& run : runs) {
    double error = 0;
    std::int64_t evals = 0;
    std::vector<double> ms;
    for (int rep = 0; rep < 3; ++rep) {
      const auto t0 = std::chrono::steady_clock::now();
      auto integrator = make_integrator(model, start, run.options);
      const double times[] = {kT};
      const State s = sample_at(*integrator, times).front();
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      error = (s.R - top.R(kT)).cwiseAbs().maxCoeff();
      evals = integrator->rhs_evaluations();
    }
    std::sort(ms.begin(), ms.end());
    out["runs"].push_back({{"method", run.name},
                           {"setting", run.setting},
                           {"error", error},
                           {"rhs", evals},
                           {"ms", ms[ms.size() / 2]}});
  }
  std::printf("%s\n", out.dump(1).c_str());
  return 0;
}
