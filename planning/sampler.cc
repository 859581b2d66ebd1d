#include "planning/sampler.h"

#include "base/check.h"

namespace kinoplan {

PositionSampler::PositionSampler(const CollisionChecker& checker, int max_attempts)
    : checker_(checker), max_attempts_(max_attempts) {
  KINOPLAN_CHECK(max_attempts > 0);
}

bool PositionSampler::Sample(Rng* rng, Eigen::Vector2d* p) const {
  const Eigen::Vector2d& lo = checker_.workspace_min();
  const Eigen::Vector2d& hi = checker_.workspace_max();
  for (int k = 0; k < max_attempts_; ++k) {
    const double x = UniformIn(rng, lo.x(), hi.x());
    const double y = UniformIn(rng, lo.y(), hi.y());
    *p = Eigen::Vector2d(x, y);
    if (checker_.PointFree(*p)) {
      ++accepted_;
      return true;
    }
    ++rejected_;
  }
  return false;
}

FullStateSampler::FullStateSampler(const PlanningProblem& problem, int max_attempts)
    : system_(*problem.system), positions_(*problem.collision, max_attempts) {
  const int n = system_.state_dim();
  lower_.resize(n);
  upper_.resize(n);
  for (int i = 0; i < n; ++i) {
    lower_[i] = problem.SampleLower(i);
    upper_[i] = problem.SampleUpper(i);
  }
}

bool FullStateSampler::Sample(Rng* rng, StateVector* x) const {
  Eigen::Vector2d p;
  if (!positions_.Sample(rng, &p)) return false;
  const int n = system_.state_dim();
  x->resize(n);
  const auto& idx = system_.position_indices();
  for (int i = 0; i < n; ++i) {
    if (i == idx[0] || i == idx[1]) continue;
    (*x)[i] = UniformIn(rng, lower_[i], upper_[i]);
  }
  (*x)[idx[0]] = p.x();
  (*x)[idx[1]] = p.y();
  return true;
}

double EstimateFreeArea(const CollisionChecker& checker, int draws, uint64_t seed) {
  KINOPLAN_CHECK(draws > 0);
  Rng rng(seed);
  const Eigen::Vector2d& lo = checker.workspace_min();
  const Eigen::Vector2d& hi = checker.workspace_max();
  int free = 0;
  for (int k = 0; k < draws; ++k) {
    const Eigen::Vector2d p(UniformIn(&rng, lo.x(), hi.x()), UniformIn(&rng, lo.y(), hi.y()));
    if (checker.PointFree(p)) ++free;
  }
  return (hi - lo).prod() * free / draws;
}

}  // namespace kinoplan
