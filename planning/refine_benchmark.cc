// Refinement of the shipped scenarios' 1000-sample, seed-1 FMT*PFF plans
// (planning/testdata/plans, see planning/refine_test_util.h for how they
// were made): RefinePlan, i.e. the refiner, its retries and CheckSolution.
//
//   bazel run --config=bench //planning:refine_benchmark
//
// One benchmark per scenario; "Time" is one RefinePlan call. Counters:
// cost_before / cost_after (the plan's and the returned one), applied (1 when
// the refined trajectory was accepted), intervals, iterations (Ipopt, all
// rounds and attempts), attempts, median_ms over the iterations.
//
// Like //steering:ipopt_benchmark, glibc's trim / mmap thresholds are raised
// at start-up (Ipopt and MUMPS allocate and free large blocks every solve).

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "benchmark/benchmark.h"
#include "planning/refine.h"
#include "planning/refine_test_util.h"

namespace kinoplan {
namespace {

void BM_Refine(benchmark::State& state, const std::string& name) {
  const std::unique_ptr<StoredPlan> p =
      LoadStoredPlan("planning/testdata/plans/" + name + "_fmt_pff_1000_seed1.json");
  std::vector<double> ms;
  RefinedPlan last;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    absl::StatusOr<RefinedPlan> r = RefinePlan(p->problem, *p->exact, p->plan);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    if (!r.ok()) {
      state.SkipWithError(std::string(r.status().message()).c_str());
      return;
    }
    last = *std::move(r);
  }
  std::sort(ms.begin(), ms.end());
  state.counters["cost_before"] = last.cost_before;
  state.counters["cost_after"] = last.cost_after;
  state.counters["applied"] = last.applied;
  state.counters["intervals"] = last.intervals;
  state.counters["iterations"] = last.iterations;
  state.counters["attempts"] = last.attempts;
  state.counters["rounds"] = last.rounds;
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.SetLabel(last.status);
}

BENCHMARK_CAPTURE(BM_Refine, di_walls, std::string("di_walls"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Refine, di_forest, std::string("di_forest"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Refine, car_forest, std::string("car_forest"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Refine, car_walls, std::string("car_walls"))->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace kinoplan
