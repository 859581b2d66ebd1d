// The double integrator's closed-form steering: the planners' hot loop.
//
//   bazel run --config=bench //steering:steer_benchmark
//
// Inputs are random (fixed seed), precomputed and cycled, so the figures are
// averages over many geometries (1 or 2 local minima in T, all directions).
// The steer benchmarks rescale each case (positions x s^2, velocities x s
// scale T by s exactly) so that T = 2.44 s: with sample_dt = 0.05 every edge
// has exactly 50 samples (counter `samples`). The Edge is reused, as planners
// do, so its buffers do not reallocate.
#include <cmath>
#include <random>
#include <vector>

#include "benchmark/benchmark.h"
#include "dynamics/double_integrator.h"
#include "dynamics/running_cost.h"
#include "steering/double_integrator_pff.h"
#include "steering/double_integrator_steering.h"
#include "steering/double_integrator_tpbvp.h"
#include "steering/steering.h"

namespace kinoplan {
namespace {

using DI = DoubleIntegrator2D;
constexpr int kCases = 1024;  // a power of two: cycled with a mask
constexpr double kSteerDuration = 2.44;

struct Case {
  DI::State from, to;   // full target
  Eigen::Vector2d goal;  // PFF target
  StateVector from_dyn, to_dyn;
};

const DI::Control kR(1.0, 2.0);
constexpr double kW = 1.0;

std::vector<Case> MakeCases(bool fixed_duration_pff, bool fixed_duration_full) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> pos(-10.0, 10.0), vel(-2.0, 2.0);
  std::vector<Case> cases(kCases);
  for (Case& c : cases) {
    c.from << pos(rng), pos(rng), vel(rng), vel(rng);
    c.to << pos(rng), pos(rng), vel(rng), vel(rng);
    c.goal = c.to.head<2>();
    double T = 0;
    if (fixed_duration_pff) di::PffCost<2, 2>(c.from, c.goal, kR, kW, &T);
    if (fixed_duration_full) di::TpbvpCost<2>(c.from, c.to, kR, kW, &T);
    if (T > 0) {
      const double s = kSteerDuration / T;
      c.from.head<2>() *= s * s;
      c.to.head<2>() *= s * s;
      c.from.tail<2>() *= s;
      c.to.tail<2>() *= s;
      c.goal = c.to.head<2>();
    }
    c.from_dyn = c.from;
    c.to_dyn = c.to;
  }
  return cases;
}

void BM_PffCostOnly(benchmark::State& state) {
  const std::vector<Case> cases = MakeCases(false, false);
  int i = 0;
  for (auto _ : state) {
    const Case& c = cases[i++ & (kCases - 1)];
    double T;
    benchmark::DoNotOptimize(di::PffCost<2, 2>(c.from, c.goal, kR, kW, &T));
    benchmark::DoNotOptimize(T);
  }
}
BENCHMARK(BM_PffCostOnly);

void BM_TpbvpCostOnly(benchmark::State& state) {
  const std::vector<Case> cases = MakeCases(false, false);
  int i = 0;
  for (auto _ : state) {
    const Case& c = cases[i++ & (kCases - 1)];
    double T;
    benchmark::DoNotOptimize(di::TpbvpCost<2>(c.from, c.to, kR, kW, &T));
    benchmark::DoNotOptimize(T);
  }
}
BENCHMARK(BM_TpbvpCostOnly);

// The same through the Steering interface (virtual call, dynamic vectors),
// as the planners call it.
void BM_PffSegCostViaInterface(benchmark::State& state) {
  const std::vector<Case> cases = MakeCases(false, false);
  DI di;
  DoubleIntegrator2DSteering concrete(di, RunningCost{kW, ControlVector(kR)});
  Steering& steer = concrete;
  int i = 0;
  for (auto _ : state) {
    const Case& c = cases[i++ & (kCases - 1)];
    benchmark::DoNotOptimize(steer.SegCostPartial(c.from_dyn, c.goal));
  }
}
BENCHMARK(BM_PffSegCostViaInterface);

// SegCost for a candidate set, as FMT*'s parent search asks it: range(0)
// parents (the same random states as above, 4 x n) to one target per call,
// through the Steering interface's SegCostPartialBatch (DI: PffCostBatch,
// SIMD lanes). Counter ns_per_pair: the time per pair.
void BM_PffSegCostBatch(benchmark::State& state) {
  const std::vector<Case> cases = MakeCases(false, false);
  const int n = static_cast<int>(state.range(0));
  DI di;
  DoubleIntegrator2DSteering concrete(di, RunningCost{kW, ControlVector(kR)});
  Steering& steer = concrete;
  // kCases / n batches of n distinct states, each with its own target.
  const int batches = kCases / n;
  std::vector<Eigen::MatrixXd> from(batches, Eigen::MatrixXd(4, n));
  for (int b = 0; b < batches; ++b) {
    for (int j = 0; j < n; ++j) from[b].col(j) = cases[b * n + j].from;
  }
  Eigen::VectorXd costs(n);
  int i = 0;
  for (auto _ : state) {
    const int b = i++ % batches;
    steer.SegCostPartialBatch(from[b], cases[b].goal, costs);
    benchmark::DoNotOptimize(costs.data());
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_pair"] = benchmark::Counter(
      1e-9 * n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_PffSegCostBatch)->Arg(4)->Arg(16)->Arg(32)->Arg(64);

void BM_TpbvpSegCostViaInterface(benchmark::State& state) {
  const std::vector<Case> cases = MakeCases(false, false);
  DI di;
  DoubleIntegrator2DSteering concrete(di, RunningCost{kW, ControlVector(kR)});
  Steering& steer = concrete;
  int i = 0;
  for (auto _ : state) {
    const Case& c = cases[i++ & (kCases - 1)];
    benchmark::DoNotOptimize(steer.SegCostFull(c.from_dyn, c.to_dyn));
  }
}
BENCHMARK(BM_TpbvpSegCostViaInterface);

void BM_PffSteer50Samples(benchmark::State& state) {
  const std::vector<Case> cases = MakeCases(true, false);
  DI di;
  DoubleIntegrator2DSteering concrete(di, RunningCost{kW, ControlVector(kR)});
  Steering& steer = concrete;
  Edge edge;
  int i = 0;
  for (auto _ : state) {
    const Case& c = cases[i++ & (kCases - 1)];
    benchmark::DoNotOptimize(steer.SteerPartial(c.from_dyn, c.goal, &edge));
    benchmark::DoNotOptimize(edge.trajectory.x.data());
    benchmark::ClobberMemory();
  }
  state.counters["samples"] = edge.trajectory.size();
}
BENCHMARK(BM_PffSteer50Samples);

void BM_TpbvpSteer50Samples(benchmark::State& state) {
  const std::vector<Case> cases = MakeCases(false, true);
  DI di;
  DoubleIntegrator2DSteering concrete(di, RunningCost{kW, ControlVector(kR)});
  Steering& steer = concrete;
  Edge edge;
  int i = 0;
  for (auto _ : state) {
    const Case& c = cases[i++ & (kCases - 1)];
    benchmark::DoNotOptimize(steer.SteerFull(c.from_dyn, c.to_dyn, &edge));
    benchmark::DoNotOptimize(edge.trajectory.x.data());
    benchmark::ClobberMemory();
  }
  state.counters["samples"] = edge.trajectory.size();
}
BENCHMARK(BM_TpbvpSteer50Samples);

}  // namespace
}  // namespace kinoplan
