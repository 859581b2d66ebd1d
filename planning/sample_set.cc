#include "planning/sample_set.h"

#include "base/check.h"

namespace kinoplan {

SampleSet::SampleSet(const PlanningProblem& problem, const Eigen::Vector2d& goal_target)
    : system_(*problem.system) {
  position_.push_back(system_.Position(problem.start));
  state_.push_back(problem.start);
  is_full_.push_back(1);
  position_.push_back(goal_target);
  state_.push_back(problem.goal_state.value_or(StateVector()));
  is_full_.push_back(problem.goal_state.has_value());
}

void SampleSet::AddPosition(const Eigen::Vector2d& p) {
  position_.push_back(p);
  state_.push_back(StateVector());
  is_full_.push_back(0);
}

void SampleSet::AddState(const StateVector& x) {
  position_.push_back(system_.Position(x));
  state_.push_back(x);
  is_full_.push_back(1);
}

ConnectTarget SampleSet::Target(int i) const {
  return is_full_[i] ? ConnectTarget::Full(state_[i], i == kGoal)
                     : ConnectTarget::Partial(position_[i], i == kGoal);
}

DrawOutcome DrawSamples(const PlanningProblem& problem, bool full_states, int n, Rng* rng,
                        const internal::Deadline& deadline, SampleSet* samples, int* drawn) {
  PositionSampler positions(*problem.collision);
  FullStateSampler states(problem);
  for (*drawn = 0; *drawn < n; ++*drawn) {
    if ((*drawn & 255) == 255) {
      if (deadline.Expired()) return DrawOutcome::kTimedOut;
      deadline.Progress("sampling", *drawn, n);
    }
    if (full_states) {
      StateVector x;
      if (!states.Sample(rng, &x)) return DrawOutcome::kWorkspaceFull;
      samples->AddState(x);
    } else {
      Eigen::Vector2d p;
      if (!positions.Sample(rng, &p)) return DrawOutcome::kWorkspaceFull;
      samples->AddPosition(p);
    }
  }
  return DrawOutcome::kDone;
}

SampleNeighborhoods::SampleNeighborhoods(const CollisionChecker& workspace,
                                         const SampleSet& samples, double r, PlannerStats* stats)
    : samples_(samples),
      r_(r),
      index_(workspace, r, stats),
      near_(samples.size()),
      done_(samples.size(), 0) {
  for (int i = 0; i < samples.size(); ++i) index_.Insert(i, samples.position(i));
}

const std::vector<int>& SampleNeighborhoods::Near(int i) {
  if (!done_[i]) {
    // Into the reused scratch, then one exact-size copy: growing near_[i] by
    // push_back cost ~7 allocations per neighbourhood.
    index_.Radius(samples_.position(i), r_, &scratch_);
    near_[i].assign(scratch_.begin(), scratch_.end());
    done_[i] = 1;
  }
  return near_[i];
}

}  // namespace kinoplan
