// What every planner returns, and the interface they share.
//
//   FmtStar planner(FmtStarOptions::Pff());            // or KinoRrtStar, ...
//   Termination stop;
//   stop.time_limit_s = 2.0;
//   PlannerResult r = planner.Solve(problem, stop);
//   if (r.status == PlannerStatus::kSolved) {
//     // r.solution: start -> goal, the dynamics/trajectory.h convention;
//     // r.cost: its true cost (sum of the edges' true costs).
//   }
//   std::cout << r.message << " " << r.stats.segcost_s << "\n";
//
// Three kinds of failure (ARCHITECTURE.md): bad input -> kInvalidInput with
// a message naming the field (nothing is planned); "nothing found within the
// budget" -> kNoSolution (the search space is exhausted: e.g. the goal is
// walled in) or kTimedOut (the time limit hit first); a broken invariant
// aborts (KINOPLAN_CHECK).
//
// Solve() is non-virtual (Drake's NVI): it validates the problem, the
// termination and the planner's options, runs DoSolve(), and extracts the
// solution from the tree, so every planner gets the same checks and the same
// extraction. For the duration of DoSolve() it also sets a stop request on
// problem.steering (Steering::set_stop_request) that turns true once the
// time limit has passed, and clears it afterwards: a steering that polls it
// (a long Ipopt solve) fails its call early, and the planner, which checks
// the same deadline between its steps, ends with kTimedOut (or, Kino-RRT*,
// its best solution). Without a time limit no stop request is set.
#ifndef KINOPLAN_PLANNING_PLANNER_H_
#define KINOPLAN_PLANNING_PLANNER_H_

#include <chrono>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "absl/status/status.h"
#include "dynamics/trajectory.h"
#include "planning/problem.h"
#include "planning/refined_plan.h"
#include "planning/tree.h"

namespace kinoplan {

enum class PlannerStatus { kSolved, kNoSolution, kTimedOut, kInvalidInput };
// "solved", "no_solution", "timed_out", "invalid_input".
const char* PlannerStatusName(PlannerStatus status);

// Where a long run stands, for a person watching it (tools print it on
// stderr: tools/plan_lib.h FormatProgress). Phases: "sampling" (drawing
// collision-free samples), "expanding" (the
// FMT* wavefront: done = samples expanded), "rewiring" (fmt_pff's exact
// rewire: done = states popped, total unknown), "iterating" (Kino-RRT*).
struct ProgressUpdate {
  const char* phase = "";
  int64_t done = 0;
  int64_t total = 0;             // <= 0: not known
  double elapsed_s = 0.0;        // since Solve() started (on Termination::clock)
  double phase_elapsed_s = 0.0;  // since this phase (of this batch) started
  double time_limit_s = std::numeric_limits<double>::infinity();
};

// The clock of a time budget.
enum class BudgetClock {
  kWall,       // std::chrono::steady_clock (the default)
  kThreadCpu,  // CPU time of the thread that calls Solve() (CLOCK_THREAD_CPUTIME_ID)
};

// When to stop, besides the planner's own sample / iteration budget, and
// whom to tell how far it got.
struct Termination {
  // Budget in seconds on `clock` (+inf: none). FMT* variants that run out of
  // time return kTimedOut; Kino-RRT* returns its best solution so far.
  double time_limit_s = std::numeric_limits<double>::infinity();
  // kThreadCpu: the budget, the anytime log's times and stats.total_s are
  // CPU seconds of the solving thread, so that budgets mean the same on a
  // loaded, shared machine (compare --cpu_time); the per-phase timings of
  // PlannerStats and RefinedPlan::time_s stay wall clock.
  BudgetClock clock = BudgetClock::kWall;
  // Called from the planner's thread at most once per progress_interval_s
  // (the first call after that long), never for a run that ends sooner.
  // Progress is never part of a result: plans are the same with or without.
  std::function<void(const ProgressUpdate&)> progress;
  double progress_interval_s = 1.0;  // > 0 when progress is set

  absl::Status Validate() const;
};

// Counters and wall time per phase. Timings are the only non-deterministic
// fields of a PlannerResult (all *_s fields here, and AnytimeEntry::time_s).
struct PlannerStats {
  int64_t samples = 0;              // samples drawn (FMT*: n; Kino-RRT*: iterations)
  int64_t segcost_evaluations = 0;  // single SegCost values (a batch of k counts k)
  int64_t segcost_batches = 0;      // SegCostPartialBatch calls
  int64_t steer_calls = 0;          // SteerPartial + SteerFull calls
  int64_t steer_failures = 0;       // steering returned false (also: stopped at the time limit)
  int64_t steer_rejected_error = 0; // ended farther than the tolerance from the target
  int64_t neighbor_queries = 0;     // radius / nearest queries
  int64_t edge_checks = 0;          // edges checked for collision and bounds
  int64_t edges_in_collision = 0;   // edges rejected by the collision check
  int64_t edges_out_of_bounds = 0;  // edges rejected by the system's state/control bounds
  int64_t rewires = 0;              // Kino-RRT*: successful rewirings
  int64_t goal_connections = 0;     // times the goal got a (better) parent
  double segcost_s = 0.0;           // wall time in SegCost*
  double steer_s = 0.0;             // ... in Steer*
  double neighbor_s = 0.0;          // ... in neighbour queries
  double collision_s = 0.0;         // ... in edge checks
  double total_s = 0.0;             // whole Solve()
};

// One improvement of the best solution (Kino-RRT*'s anytime log; the FMT*
// variants log their single solution).
struct AnytimeEntry {
  double time_s = 0.0;    // since the start of Solve() (a timing)
  int64_t iteration = 0;  // iteration / expansion count at that moment (deterministic)
  double cost = 0.0;      // true cost of the new best solution
};

struct PlannerResult {
  PlannerStatus status = PlannerStatus::kInvalidInput;
  std::string message;           // human-readable reason / summary
  Trajectory solution;           // start -> goal when solved
  double cost = std::numeric_limits<double>::infinity();  // true cost of `solution`
  Tree tree;                     // the search tree (for pictures and tests)
  int goal_node = -1;            // tree node of the goal when solved
  std::vector<Eigen::Vector2d> samples;  // sampled positions (for pictures)
  double radius = 0.0;           // connection radius (Kino-RRT*: the last one used)
  std::vector<AnytimeEntry> anytime;
  PlannerStats stats;
  // Set only by a planner that refines its solutions inside Solve()
  // (fmt_pff with FmtPffOptions::refine): the best verified refinement
  // (planning/refine.h) of the solutions it found, which may come from an
  // earlier solution than `solution` (a refined cost is not monotone in the
  // cost refined from). `solution`/`cost` stay the tree's path; the anytime
  // log then also holds the refined costs, so its last cost is
  // min(cost, refinement->cost_after). refinement->cost_before is the cost
  // of the solution it refined, time_s the wall time of ALL the
  // refinements of this Solve() (also inside stats.total_s).
  std::optional<RefinedPlan> refinement;

  bool solved() const { return status == PlannerStatus::kSolved; }
};

namespace internal {

// Wall-clock stopwatch for the per-phase timings.
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

// CPU seconds of the calling thread.
double ThreadCpuSeconds();

// A time limit on a stopwatch started at construction, on `clock`: the
// run's clock, which the planners poll between their steps. It also carries
// the run's progress report (Termination::progress): Progress(phase, done,
// total) is a no-op without one, and otherwise reads the clock and reports
// at most once per interval. Planners call it once per step of their outer
// loops (one FMT* expansion, one Kino-RRT* iteration), never inside the hot
// SegCost loops.
class Deadline {
 public:
  explicit Deadline(double limit_s, BudgetClock clock = BudgetClock::kWall)
      : limit_s_(limit_s),
        clock_(clock),
        cpu_start_(clock == BudgetClock::kThreadCpu ? ThreadCpuSeconds() : 0.0) {}
  Deadline(double limit_s, BudgetClock clock,
           std::function<void(const ProgressUpdate&)> progress, double progress_interval_s)
      : Deadline(limit_s, clock) {
    progress_ = std::move(progress);
    interval_s_ = progress_interval_s;
    next_report_s_ = progress_interval_s;
  }
  bool Expired() const { return elapsed_s() > limit_s_; }
  double elapsed_s() const {
    return clock_ == BudgetClock::kWall ? watch_.Seconds() : ThreadCpuSeconds() - cpu_start_;
  }
  double limit_s() const { return limit_s_; }

  // `phase`: a string literal (ProgressUpdate's phases). A phase starts when
  // it differs from the last call's or `done` went down (a new batch).
  void Progress(const char* phase, int64_t done, int64_t total) const {
    if (!progress_) return;
    const double now = elapsed_s();
    if (phase_ == nullptr || std::strcmp(phase, phase_) != 0 || done < last_done_) {
      phase_ = phase;
      phase_start_s_ = now;
    }
    last_done_ = done;
    if (now < next_report_s_) return;
    next_report_s_ = now + interval_s_;
    ProgressUpdate u;
    u.phase = phase;
    u.done = done;
    u.total = total;
    u.elapsed_s = now;
    u.phase_elapsed_s = now - phase_start_s_;
    u.time_limit_s = limit_s_;
    progress_(u);
  }

 private:
  double limit_s_;
  BudgetClock clock_;
  double cpu_start_;
  Stopwatch watch_;
  std::function<void(const ProgressUpdate&)> progress_;
  double interval_s_ = 1.0;
  // Progress bookkeeping: mutable because the run's clock is passed as a
  // const reference everywhere; a Deadline belongs to one Solve() on one
  // thread.
  mutable double next_report_s_ = 0.0;
  mutable const char* phase_ = nullptr;
  mutable double phase_start_s_ = 0.0;
  mutable int64_t last_done_ = 0;
};

}  // namespace internal

class Planner {
 public:
  virtual ~Planner() = default;

  // "fmt_pff", "fmt_pff_paper", "fmt", "kino_rrt_star".
  virtual std::string name() const = 0;

  PlannerResult Solve(const PlanningProblem& problem, const Termination& termination);

  // OK when this planner (with its options) can plan `problem`: the same
  // checks Solve() runs first (problem, options, needed capabilities such as
  // a full-state TPBVP), so a tool can refuse a planner before any work.
  absl::Status CheckApplicable(const PlanningProblem& problem) const {
    if (absl::Status s = problem.Validate(); !s.ok()) return s;
    return ValidateFor(problem);
  }

 private:
  // Options valid and the problem meets the planner's needs (e.g. a full
  // TPBVP); the message names the field or the missing capability.
  virtual absl::Status ValidateFor(const PlanningProblem& problem) const = 0;
  // Fills the tree, samples, radius, stats and anytime log; sets status,
  // message and goal_node (the solution is extracted by Solve()).
  // `deadline` is the termination's time limit on Solve()'s clock (the one
  // the steering's stop request reads).
  virtual void DoSolve(const PlanningProblem& problem, const Termination& termination,
                       const internal::Deadline& deadline, PlannerResult* result) = 0;
};

namespace internal {

// Adds the lifetime of the scope to *accumulator.
class ScopedTimer {
 public:
  explicit ScopedTimer(double* accumulator) : accumulator_(accumulator) {}
  ~ScopedTimer() { *accumulator_ += watch_.Seconds(); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double* accumulator_;
  Stopwatch watch_;
};

}  // namespace internal
}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_PLANNER_H_
