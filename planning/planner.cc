#include "planning/planner.h"

#include <time.h>

#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "base/check.h"

namespace kinoplan {

const char* PlannerStatusName(PlannerStatus status) {
  switch (status) {
    case PlannerStatus::kSolved:
      return "solved";
    case PlannerStatus::kNoSolution:
      return "no_solution";
    case PlannerStatus::kTimedOut:
      return "timed_out";
    case PlannerStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

namespace internal {

double ThreadCpuSeconds() {
  timespec ts;
  KINOPLAN_CHECK(clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) == 0);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace internal

absl::Status Termination::Validate() const {
  if (!(time_limit_s > 0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("termination.time_limit_s: must be > 0, got ", time_limit_s));
  }
  if (progress && !(progress_interval_s > 0 && std::isfinite(progress_interval_s))) {
    return absl::InvalidArgumentError(absl::StrCat(
        "termination.progress_interval_s: must be > 0 and finite, got ", progress_interval_s));
  }
  return absl::OkStatus();
}

namespace {

// Sets the deadline as problem.steering's stop request for its lifetime
// (none without a time limit).
class ScopedStopRequest {
 public:
  ScopedStopRequest(Steering* steering, const internal::Deadline& deadline)
      : steering_(std::isfinite(deadline.limit_s()) ? steering : nullptr) {
    if (steering_ != nullptr) {
      steering_->set_stop_request([&deadline] { return deadline.Expired(); });
    }
  }
  ~ScopedStopRequest() {
    if (steering_ != nullptr) steering_->set_stop_request(nullptr);
  }
  ScopedStopRequest(const ScopedStopRequest&) = delete;
  ScopedStopRequest& operator=(const ScopedStopRequest&) = delete;

 private:
  Steering* steering_;
};

}  // namespace

PlannerResult Planner::Solve(const PlanningProblem& problem, const Termination& termination) {
  const internal::Deadline deadline(termination.time_limit_s, termination.clock,
                                   termination.progress, termination.progress_interval_s);
  PlannerResult result;
  absl::Status s = problem.Validate();
  if (s.ok()) s = termination.Validate();
  if (s.ok()) s = ValidateFor(problem);
  if (!s.ok()) {
    result.status = PlannerStatus::kInvalidInput;
    result.message = absl::StrCat(name(), ": ", s.message());
    result.stats.total_s = deadline.elapsed_s();
    return result;
  }
  {
    ScopedStopRequest stop(problem.steering, deadline);
    DoSolve(problem, termination, deadline, &result);
  }
  if (result.status == PlannerStatus::kSolved) {
    KINOPLAN_CHECK(result.goal_node > 0 && result.goal_node < result.tree.size())
        << result.goal_node;
    result.solution = result.tree.PathTo(result.goal_node);
    result.cost = result.tree.node(result.goal_node).cost;
    KINOPLAN_CHECK(std::isfinite(result.cost));
  } else {
    result.goal_node = -1;
    result.solution.clear();
    result.cost = std::numeric_limits<double>::infinity();
  }
  result.stats.total_s = deadline.elapsed_s();
  return result;
}

}  // namespace kinoplan
