// kinoplan's FMT*PFF (fmt_pff, one batch), the paper's (fmt_pff_paper),
// kinodynamic FMT* and Kino-RRT* on di_forest at fixed sample counts: wall time per Solve and the share of it in SegCost, steering,
// neighbour search and edge (collision) checks.
//
//   bazel run --config=bench //planning:planner_benchmark
#include <map>
#include <memory>
#include <string>

#include "benchmark/benchmark.h"
#include "collision/obstacle_scaling.h"
#include "collision/scenario.h"
#include "planning/fmt_pff.h"
#include "planning/fmt_star.h"
#include "planning/kino_rrt_star.h"
#include "planning/setup.h"

namespace kinoplan {
namespace {

const PlanningSetup& Forest() {
  static const PlanningSetup* p =
      LoadPlanningSetup("data/scenarios/di_forest.json", {}).value().release();
  return *p;
}

// Shares of the wall time summed over all iterations (one run alone is at
// the mercy of preemption on a loaded machine).
void Report(benchmark::State& state, const PlannerStats& s, double cost, double solved) {
  const double total = s.total_s > 0 ? s.total_s : 1;
  state.counters["segcost_%"] = 100 * s.segcost_s / total;
  state.counters["steer_%"] = 100 * s.steer_s / total;
  state.counters["neighbor_%"] = 100 * s.neighbor_s / total;
  state.counters["collision_%"] = 100 * s.collision_s / total;
  state.counters["segcost_evals"] = s.segcost_evaluations;
  state.counters["steer_calls"] = s.steer_calls;
  state.counters["cost"] = cost;
  state.counters["solved"] = solved;
}

// The obstacle-scaling table's problem with n grains (collision/obstacle_scaling.h),
// built once per n (not timed).
const PlanningSetup& Scattered(int n) {
  static std::map<int, std::unique_ptr<PlanningSetup>>* setups =
      new std::map<int, std::unique_ptr<PlanningSetup>>();
  std::unique_ptr<PlanningSetup>& s = (*setups)[n];
  if (s == nullptr) {
    const Scenario forest = LoadScenario("data/scenarios/di_forest.json").value();
    s = MakePlanningSetup(ObstacleScalingScenario(forest, n), {}).value();
  }
  return *s;
}

void Run(benchmark::State& state, Planner& planner, const PlanningSetup& setup = Forest()) {
  PlannerStats sum, last;
  double cost = 0, solved = 0;
  for (auto _ : state) {
    PlannerResult r = planner.Solve(setup.problem(), Termination{});
    last = r.stats;
    sum.total_s += r.stats.total_s;
    sum.segcost_s += r.stats.segcost_s;
    sum.steer_s += r.stats.steer_s;
    sum.neighbor_s += r.stats.neighbor_s;
    sum.collision_s += r.stats.collision_s;
    cost = r.cost;
    solved = r.solved();
    benchmark::DoNotOptimize(r.cost);
  }
  last.total_s = sum.total_s;
  last.segcost_s = sum.segcost_s;
  last.steer_s = sum.steer_s;
  last.neighbor_s = sum.neighbor_s;
  last.collision_s = sum.collision_s;
  Report(state, last, cost, solved);
}

void BM_FmtPff(benchmark::State& state) {
  FmtPffOptions o;
  o.fmt.num_samples = static_cast<int>(state.range(0));
  FmtPff planner(o);
  Run(state, planner);
}

void BM_FmtPffPaper(benchmark::State& state) {
  FmtStarOptions o = FmtStarOptions::Pff();
  o.num_samples = static_cast<int>(state.range(0));
  FmtStar planner(o);
  Run(state, planner);
}

void BM_Fmt(benchmark::State& state) {
  FmtStarOptions o = FmtStarOptions::Full();
  o.num_samples = static_cast<int>(state.range(0));
  FmtStar planner(o);
  Run(state, planner);
}

void BM_KinoRrtStar(benchmark::State& state) {
  KinoRrtStarOptions o;
  o.max_iterations = static_cast<int>(state.range(0));
  KinoRrtStar planner(o);
  Run(state, planner);
}

// The obstacle-scaling table: fmt_pff_paper and fmt_pff (one batch, as
// BM_FmtPff), 1000 samples, with range(0) random grains.
void BM_FmtPffPaperScattered(benchmark::State& state) {
  FmtStarOptions o = FmtStarOptions::Pff();
  o.num_samples = 1000;
  FmtStar planner(o);
  Run(state, planner, Scattered(static_cast<int>(state.range(0))));
  state.counters["obstacles"] = static_cast<double>(state.range(0));
}

void BM_FmtPffScattered(benchmark::State& state) {
  FmtPffOptions o;
  o.fmt.num_samples = 1000;
  FmtPff planner(o);
  Run(state, planner, Scattered(static_cast<int>(state.range(0))));
  state.counters["obstacles"] = static_cast<double>(state.range(0));
}

BENCHMARK(BM_FmtPff)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FmtPffPaper)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fmt)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KinoRrtStar)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FmtPffPaperScattered)
    ->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FmtPffScattered)
    ->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace kinoplan
