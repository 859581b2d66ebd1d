// The sample set of the FMT* planners and what is computed on it: the drawn
// samples with the start and the goal, and their cached neighbourhoods.
//
//   SampleSet samples(problem, *GoalTarget(problem));    // 0 = start, 1 = goal
//   int drawn = 0;
//   if (DrawSamples(problem, /*full_states=*/false, n, &rng, deadline, &samples, &drawn) !=
//       DrawOutcome::kDone) { ... }
//   SampleNeighborhoods near(*problem.collision, samples, r, &result->stats);
//   for (int y : near.Near(z)) { ... samples.Target(y) ... }
//
// A sample is a position (FMT*PFF) or a full state (kinodynamic FMT*); its
// connect target (connect.h) is partial or full accordingly. The goal is the
// sample kGoal: the goal target position (goal_region.h), a full target when
// the problem gives a goal state; its target carries the goal-region check.
// Neighbourhoods are closed balls of radius r on the samples' positions,
// computed once per sample on first use (ids ascending).
#ifndef KINOPLAN_PLANNING_SAMPLE_SET_H_
#define KINOPLAN_PLANNING_SAMPLE_SET_H_

#include <vector>

#include <Eigen/Core>

#include "collision/collision_checker.h"
#include "dynamics/types.h"
#include "planning/connect.h"
#include "planning/planner.h"
#include "planning/problem.h"
#include "planning/sampler.h"

namespace kinoplan {

class SampleSet {
 public:
  static constexpr int kStart = 0;
  static constexpr int kGoal = 1;

  // The start (a full state) and the goal at `goal_target`.
  SampleSet(const PlanningProblem& problem, const Eigen::Vector2d& goal_target);

  void AddPosition(const Eigen::Vector2d& p);
  void AddState(const StateVector& x);

  int size() const { return static_cast<int>(position_.size()); }
  const Eigen::Vector2d& position(int i) const { return position_[i]; }
  const std::vector<Eigen::Vector2d>& positions() const { return position_; }
  // The connect target of sample i (refers to this set's storage).
  ConnectTarget Target(int i) const;

 private:
  const System& system_;
  std::vector<Eigen::Vector2d> position_;
  std::vector<StateVector> state_;  // the full target (where is_full_)
  std::vector<char> is_full_;
};

enum class DrawOutcome {
  kDone,
  kTimedOut,       // the deadline passed (checked every 256 draws)
  kWorkspaceFull,  // the rejection sampler found no free position
};

// Adds n samples to `samples`: free positions, or with `full_states` full
// states (FullStateSampler), drawn from `rng`. *drawn: how many were added.
DrawOutcome DrawSamples(const PlanningProblem& problem, bool full_states, int n, Rng* rng,
                        const internal::Deadline& deadline, SampleSet* samples, int* drawn);

// Radius-r neighbourhoods of a fixed sample set, each computed once.
class SampleNeighborhoods {
 public:
  // `samples` and `stats` must outlive this; the index holds the samples'
  // positions at construction.
  SampleNeighborhoods(const CollisionChecker& workspace, const SampleSet& samples, double r,
                      PlannerStats* stats);

  // The sample ids within r of sample i (i included), ascending. The
  // reference stays valid for the lifetime of this object.
  const std::vector<int>& Near(int i);

 private:
  const SampleSet& samples_;
  double r_;
  CountedNeighborIndex index_;
  std::vector<std::vector<int>> near_;
  std::vector<char> done_;
  std::vector<int> scratch_;  // the last query's answer (capacity reused)
};

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_SAMPLE_SET_H_
