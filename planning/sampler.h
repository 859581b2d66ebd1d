// Random samples for the planners, from an explicit seeded generator.
//
//   Rng rng(seed);                                     // owned by the planner run
//   PositionSampler positions(checker);                // uniform over the free workspace
//   Eigen::Vector2d p;
//   if (positions.Sample(&rng, &p)) { ... }
//   FullStateSampler states(problem);                  // free position + other components
//   StateVector x;                                     //   uniform in the problem's box
//   states.Sample(&rng, &x);
//
// Uniform doubles are made from the generator's raw 64-bit output (53 bits,
// [0, 1)), not std::uniform_real_distribution, so that a seed gives the same
// samples with every standard library.
// Rejection sampling: a draw in collision is redrawn, at most `max_attempts`
// times per sample (false after that: the workspace is essentially full).
#ifndef KINOPLAN_PLANNING_SAMPLER_H_
#define KINOPLAN_PLANNING_SAMPLER_H_

#include <cstdint>
#include <random>

#include <Eigen/Core>

#include "collision/collision_checker.h"
#include "dynamics/types.h"
#include "planning/problem.h"

namespace kinoplan {

using Rng = std::mt19937_64;

// Uniform in [0, 1), 53 random bits.
inline double Uniform01(Rng* rng) {
  return static_cast<double>((*rng)() >> 11) * (1.0 / 9007199254740992.0);
}
// Uniform in [lo, hi).
inline double UniformIn(Rng* rng, double lo, double hi) {
  return lo + (hi - lo) * Uniform01(rng);
}

class PositionSampler {
 public:
  explicit PositionSampler(const CollisionChecker& checker, int max_attempts = 100000);
  // A position uniform over {p in workspace : checker.PointFree(p)}.
  bool Sample(Rng* rng, Eigen::Vector2d* p) const;
  // Number of rejected draws so far (an estimate of the occupied share).
  int64_t rejected() const { return rejected_; }
  int64_t accepted() const { return accepted_; }

 private:
  const CollisionChecker& checker_;
  int max_attempts_;
  mutable int64_t rejected_ = 0;
  mutable int64_t accepted_ = 0;
};

class FullStateSampler {
 public:
  explicit FullStateSampler(const PlanningProblem& problem, int max_attempts = 100000);
  // Position as PositionSampler; every other component i uniform in
  // [problem.SampleLower(i), problem.SampleUpper(i)).
  bool Sample(Rng* rng, StateVector* x) const;

 private:
  const System& system_;
  PositionSampler positions_;
  StateVector lower_, upper_;
};

// Monte-Carlo estimate of the free area mu(X_free) of the workspace from
// `draws` uniform points (deterministic: its own generator seeded with
// `seed`). Used for the default connection radius.
// The planners' default draw count (FmtStarOptions / KinoRrtStarOptions
// free_area_draws; setup.h's PlanningProblem::free_area).
inline constexpr int kFreeAreaDraws = 20000;
double EstimateFreeArea(const CollisionChecker& checker, int draws = kFreeAreaDraws,
                        uint64_t seed = 1);

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_SAMPLER_H_
