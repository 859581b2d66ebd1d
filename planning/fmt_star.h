// FMT*PFF (Zheng & Tsiotras, "Sampling-based kinodynamic motion planning
// using a neural network controller", Algorithm 1) and kinodynamic FMT*
// (Schmerling, Janson & Pavone, "Optimal sampling-based motion planning under
// differential constraints: the drift case with linear affine dynamics",
// CDC 2015) as ONE loop; they differ only in what is sampled and which
// steering connects to a sample:
//
//   FmtStar pff(FmtStarOptions::Pff());      // positions; SegCostPartial + SteerPartial
//                                            // (registry name "fmt_pff_paper": the paper's
//                                            // Algorithm 1; kinoplan's "fmt_pff" is fmt_pff.h)
//   FmtStar fmt(FmtStarOptions::Full());     // full states; SegCostFull + SteerFull
//   PlannerResult r = pff.Solve(problem, Termination{});
//
// The loop (Janson et al.'s FMT*, lazy collision checking):
//   V = {start, goal} + n samples; unvisited = V \ {start}; open = {start}
//   z = start
//   repeat
//     for y in unvisited within r of z (by position):
//       x* = argmin over open nodes x within r of y of cost(x) + SegCost(x, y)
//            (one SegCostPartialBatch call over the candidates' states)
//       edge = Steer(x*, y); keep it only if it ends within the tolerance of
//            y and is collision-free and within bounds
//       if kept: new node at edge.end_state (where the steering really
//            ended), y -> new-open
//     open += new-open; open -= z; z = the open node of least cost-to-come
//   until the goal is a node (solved) or open is empty (no solution).
// In the code (fmt_star.cc) the loop is a per-solve FmtSearch whose steps
// are the lines above: Expand(z) (for each unvisited y near z:
// BestOpenParent(y), then connect.h's TryConnect), NextZ; the sample set and
// its neighbourhoods are sample_set.h, r is connection_radius.h's rule.
// Time limit: checked before every expansion (and every 256 samples); the
// steering's stop request (planner.h) ends a long steer call at the same
// deadline, and an open set that empties after the deadline is reported as
// kTimedOut (stopped calls do not prove the goal unreachable).
// Costs-to-come are TRUE costs (sums of Edge::cost); SegCost only ranks the
// candidate parents, so an estimated SegCost (a network) is fine.
// No rewiring: a node's parent never changes, so its cost is final when it is
// added, and the loop can stop as soon as the goal is added.
//
// Deviations / choices, all documented in the options:
//  - Neighbourhoods are balls of radius r on the POSITION for both variants
//    (samples of kinodynamic FMT* are full states, but their neighbourhoods
//    are taken on position, with the same r as FMT*PFF, as in the paper's
//    comparison). The default r is the FMT* rule with d = 2, n = num_samples
//    and the workspace's free area (connection_radius.h), capped by
//    options.max_radius and problem.max_radius.
//  - Neighbour lists are computed once per sample (on the samples'
//    positions) and cached; with inexact steering a node sits within the
//    tolerance of its sample, and its sample's position is used for the
//    neighbourhoods while its real state is what is steered from.
//  - The goal is one extra sample: the goal position (partial: final
//    velocity free, reached with SteerPartial in both variants, so FMT*'s
//    "goal with any velocity" is the optimal such connection), or the full
//    goal state when the problem gives one (then SegCostFull + SteerFull,
//    for FMT*PFF too). The goal target is goal_position, or the free point
//    of the goal disc of largest clearance when goal_position itself is in
//    collision (goal_region.h). A partial goal edge must end within
//    steer_tolerance of the target and within goal_tolerance of
//    goal_position.
#ifndef KINOPLAN_PLANNING_FMT_STAR_H_
#define KINOPLAN_PLANNING_FMT_STAR_H_

#include <cstdint>
#include <limits>
#include <string>

#include "absl/status/status.h"
#include "planning/planner.h"
#include "planning/sampler.h"
#include "planning/problem.h"

namespace kinoplan {

struct FmtStarOptions {
  enum class SampleSpace {
    kPartial,  // FMT*PFF: sample positions, connect with SegCostPartial / SteerPartial
    kFull,     // kinodynamic FMT*: sample full states, SegCostFull / SteerFull
  };
  SampleSpace sample_space = SampleSpace::kPartial;
  // Number of samples n (besides the start and the goal); >= 1.
  int num_samples = 1000;
  // Seed of the run's std::mt19937_64 (samples are a function of it alone).
  uint64_t seed = 1;
  // Connection radius r on the position; 0 = the default rule (header).
  double radius = 0.0;
  // eta of the default rule, r = (1 + eta) * 2 (1/d)^(1/d) ... ; > 0.
  double radius_eta = 1.0;
  // Cap on r (the default rule and an explicit radius alike); > 0.
  double max_radius = std::numeric_limits<double>::infinity();
  // A partial-state edge is kept only if it ends within this distance of its
  // sample (inexact, e.g. learned, steering); > 0.
  double steer_tolerance = 0.3;
  // Time step of the densified collision polyline (edge_checker.h); >= 0.
  double collision_resolution_s = 0.01;
  // Monte-Carlo draws for the free-area estimate of the default radius.
  int free_area_draws = kFreeAreaDraws;  // sampler.h

  static FmtStarOptions Pff() { return FmtStarOptions{}; }
  static FmtStarOptions Full() {
    FmtStarOptions o;
    o.sample_space = SampleSpace::kFull;
    return o;
  }
  absl::Status Validate() const;
};

class FmtStar final : public Planner {
 public:
  explicit FmtStar(FmtStarOptions options) : options_(options) {}

  std::string name() const override {
    return options_.sample_space == FmtStarOptions::SampleSpace::kPartial ? "fmt_pff_paper" : "fmt";
  }
  const FmtStarOptions& options() const { return options_; }

 private:
  absl::Status ValidateFor(const PlanningProblem& problem) const override;
  void DoSolve(const PlanningProblem& problem, const Termination& termination,
               const internal::Deadline& deadline, PlannerResult* result) override;

  FmtStarOptions options_;
};

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_FMT_STAR_H_
