// The time limit reaches into long steering calls: Planner::Solve sets the
// deadline as the steering's stop request (steering.h) for the duration of
// DoSolve and clears it afterwards. A fake steering whose SteerPartial takes
// 5 s unless stopped (it polls ShouldStop() every 10 ms) bounds the overrun:
// without the stop request, FMT* and Kino-RRT* would sit 5 s in their first
// steer call.
#include <chrono>
#include <memory>
#include <thread>

#include "gtest/gtest.h"
#include "planning/fmt_star.h"
#include "planning/kino_rrt_star.h"
#include "planning/setup.h"

namespace kinoplan {
namespace {

// Forwards to `inner`, except that SteerPartial first waits 5 s, polling
// the stop request (and fails when it is set).
class SlowSteering final : public Steering {
 public:
  explicit SlowSteering(Steering& inner) : inner_(inner) {}

  const System& system() const override { return inner_.system(); }
  const RunningCost& running_cost() const override { return inner_.running_cost(); }
  bool partial_is_exact() const override { return inner_.partial_is_exact(); }
  bool supports_full() const override { return inner_.supports_full(); }

  bool stop_requested() const { return ShouldStop(); }
  int stopped_calls() const { return stopped_calls_; }

 private:
  double DoSegCostPartial(const StateVector& from, const Eigen::Vector2d& to,
                          double* duration) override {
    return inner_.SegCostPartial(from, to, duration);
  }
  bool DoSteerPartial(const StateVector& from, const Eigen::Vector2d& to, Edge* edge) override {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (std::chrono::steady_clock::now() < end) {
      if (ShouldStop()) {
        ++stopped_calls_;
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return inner_.SteerPartial(from, to, edge);
  }
  double DoSegCostFull(const StateVector& from, const StateVector& to,
                       double* duration) override {
    return inner_.SegCostFull(from, to, duration);
  }
  bool DoSteerFull(const StateVector& from, const StateVector& to, Edge* edge) override {
    return inner_.SteerFull(from, to, edge);
  }

  Steering& inner_;
  int stopped_calls_ = 0;
};

void ExpectStopsInTime(Planner& planner, PlannerStatus expected) {
  std::unique_ptr<PlanningSetup> p = LoadPlanningSetup("data/scenarios/di_forest.json", {}).value();
  SlowSteering slow(p->steering());
  PlanningProblem problem = p->problem();
  problem.steering = &slow;
  Termination stop;
  stop.time_limit_s = 0.2;
  const auto t0 = std::chrono::steady_clock::now();
  const PlannerResult r = planner.Solve(problem, stop);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.status, expected) << planner.name() << ": " << r.message;
  EXPECT_LT(elapsed, 1.0) << planner.name();  // 0.2 s + one 10 ms poll, generously
  EXPECT_GE(elapsed, 0.2) << planner.name();
  EXPECT_GE(slow.stopped_calls(), 1) << planner.name();
  // Cleared after Solve() although the deadline has passed.
  EXPECT_FALSE(slow.stop_requested()) << planner.name();
}

TEST(StopRequestTest, FmtPffTimesOutInsideALongSteerCall) {
  FmtStar planner(FmtStarOptions::Pff());
  ExpectStopsInTime(planner, PlannerStatus::kTimedOut);
}

TEST(StopRequestTest, KinoRrtStarTimesOutInsideALongSteerCall) {
  KinoRrtStar planner(KinoRrtStarOptions{});
  ExpectStopsInTime(planner, PlannerStatus::kTimedOut);
}

}  // namespace
}  // namespace kinoplan
