// RHS cost and work–precision of the integrators against the closed form of horizontal
// precession (an23): error of R at t = 5 s versus right-hand-side evaluations.
//   build/bench/physics/bench_physics --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "physics/closed_forms.hpp"
#include "physics/euler_poisson.hpp"
#include "physics/sampling.hpp"

namespace toptrace::physics {
namespace {

constexpr double kT = 5.0;

struct Problem {
  Model model = make_model(cone_body(0.1, 0.12, 0.06), Gravity{9.8, Eigen::Vector3d::UnitY()});
  HorizontalTop top{lagrange_params(model), 2 * std::numbers::pi * 20};
};

void BM_EulerPoissonRhs(benchmark::State& st) {
  const Problem p;
  Packed y = pack(p.top.initial()), dy{};
  y[0] += 1e-3;  // not exactly the identity
  for (auto _ : st) {
    euler_poisson_rhs(p.model, y, dy);
    benchmark::DoNotOptimize(dy);
    benchmark::ClobberMemory();
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_EulerPoissonRhs);

void run_to_end(benchmark::State& st, const IntegratorOptions& o) {
  const Problem p;
  double error = 0;
  std::int64_t evals = 0;
  for (auto _ : st) {
    auto integrator = make_integrator(p.model, p.top.initial(), o);
    const double times[] = {kT};
    const State s = sample_at(*integrator, times).front();
    error = (s.R - p.top.R(kT)).cwiseAbs().maxCoeff();
    evals = integrator->rhs_evaluations();
  }
  st.counters["error"] = error;
  st.counters["rhs_evals"] = static_cast<double>(evals);
}

// Arg: tolerance = 10^-arg.
void BM_Adaptive(benchmark::State& st) {
  run_to_end(st, {Method::Adaptive, std::pow(10.0, -static_cast<double>(st.range(0)))});
}
BENCHMARK(BM_Adaptive)->DenseRange(6, 14, 2)->Unit(benchmark::kMillisecond);

void BM_Dopri5(benchmark::State& st) {
  run_to_end(st, {Method::Dopri5, std::pow(10.0, -static_cast<double>(st.range(0))), 1e-4, 0.05});
}
BENCHMARK(BM_Dopri5)->DenseRange(6, 14, 2)->Unit(benchmark::kMillisecond);

// Arg: steps per second.
void BM_Rk4(benchmark::State& st) {
  run_to_end(st, {Method::RK4, 0, 1.0 / static_cast<double>(st.range(0))});
}
BENCHMARK(BM_Rk4)->RangeMultiplier(4)->Range(1000, 256000)->Unit(benchmark::kMillisecond);

void BM_GeometricStrang(benchmark::State& st) {
  run_to_end(st, {Method::Geometric, 0, 1.0 / static_cast<double>(st.range(0)), 0, 2});
}
BENCHMARK(BM_GeometricStrang)
    ->RangeMultiplier(4)
    ->Range(1000, 256000)
    ->Unit(benchmark::kMillisecond);

void BM_GeometricYoshida4(benchmark::State& st) {
  run_to_end(st, {Method::Geometric, 0, 1.0 / static_cast<double>(st.range(0)), 0, 4});
}
BENCHMARK(BM_GeometricYoshida4)
    ->RangeMultiplier(4)
    ->Range(1000, 64000)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace toptrace::physics

BENCHMARK_MAIN();
