// The steering interface: what planners know of how to connect two states.
//
//   Steering& steer = ...;            // DI closed form, Ipopt, learned, ...
//   double T;
//   double J = steer.SegCostPartial(x_from, goal_xy, &T);   // hot loop: cost only
//   Edge edge;
//   if (steer.SteerPartial(x_from, goal_xy, &edge)) {
//     // edge.trajectory starts at x_from (t = 0) and ends at edge.end_state;
//     // edge.cost is the true integral of the running cost along it.
//   }
//
// Two kinds of target:
//  - *partial* (PFF): a position p in the workspace; the final velocity /
//    heading and the final time are free, and the steering chooses them.
//    A steering function may be inexact here (a learned controller ends
//    near p, not at it): edge.end_error says how near.
//  - *full* (TPBVP): a full state; final time free. Only offered where it can
//    be solved exactly (supports_full()); planners that need it (FMT*,
//    Kino-RRT*'s rewiring, full goal states) refuse systems without it.
//
// SegCost* may be an estimate (a network's cost-to-go) or exact (closed
// form); it returns +inf when the target cannot be reached. Steer* always
// reports the *true* cost of the trajectory it returns.
//
// Implementations keep scratch buffers (so nothing allocates per SegCost):
// an instance is not thread-safe; give each thread its own. The public
// methods check dimensions (always on) and forward to the private Do*.
#ifndef KINOPLAN_STEERING_STEERING_H_
#define KINOPLAN_STEERING_STEERING_H_

#include <functional>
#include <limits>
#include <utility>

#include <Eigen/Core>

#include "base/check.h"
#include "dynamics/running_cost.h"
#include "dynamics/system.h"
#include "dynamics/trajectory.h"
#include "dynamics/types.h"

namespace kinoplan {

// What regenerates a closed-form edge's samples without the steering that
// made it (the double integrator's arcs): Sample(&traj) writes exactly the
// samples the steering wrote, bit for bit. Lets a planner keep the edges of
// its tree unsampled (planning/tree.h's AddChildUnsampled) and sample only
// those it outputs. No allocation: the parameters live in the object.
struct EdgeSampler {
  static constexpr int kMaxParams = 2 * kMaxStateDim + 2 * kMaxControlDim + 2;
  using Fn = void (*)(const double* params, Trajectory* out);

  // Whether there is a closed form (false: only the sampled trajectory).
  bool has_value() const { return sample != nullptr; }
  // Overwrites *out with the edge's samples. Only when has_value().
  void Sample(Trajectory* out) const {
    KINOPLAN_CHECK(has_value() && out != nullptr);
    sample(params, out);
  }

  Fn sample = nullptr;         // the steering's sampling function
  double params[kMaxParams]{};  // its arguments, in its own encoding
};

// One steered connection.
struct Edge {
  // t from 0 to duration, x[0] = from, x.back() = end_state. Empty in a tree
  // node added with Tree::AddChildUnsampled (Tree::EdgeTrajectory samples it).
  Trajectory trajectory;
  StateVector end_state;   // where the steering really ended
  double cost = 0.0;       // true integral of the running cost along trajectory
  double duration = 0.0;   // final time chosen by the steering
  double end_error = 0.0;  // |position(end_state) - target position|; 0 when exact
  // Set by closed-form steering (cleared by every Steer* call otherwise):
  // regenerates `trajectory`.
  EdgeSampler sampler;
};

class Steering {
 public:
  static constexpr double kInfeasible = std::numeric_limits<double>::infinity();

  virtual ~Steering() = default;

  virtual const System& system() const = 0;
  virtual const RunningCost& running_cost() const = 0;
  // Whether SteerPartial ends exactly (to 1e-9) at its target.
  virtual bool partial_is_exact() const = 0;
  // Whether the full-state TPBVP is offered (always exact when it is).
  virtual bool supports_full() const = 0;

  // Cost (and, if `duration` is non-null, arrival time) from `from` to the
  // position `to`, final state otherwise free. +inf when not steerable.
  double SegCostPartial(const StateVector& from, const Eigen::Vector2d& to,
                        double* duration = nullptr) {
    CheckState(from);
    return DoSegCostPartial(from, to, duration);
  }

  // costs[i] = SegCostPartial(from.col(i), to) for a batch of states stored
  // as the columns of `from` (state_dim x n). The default loops; learned
  // steering evaluates its network once for the whole batch; the double
  // integrator solves the batch's quartics in SIMD lanes (di::PffCostBatch,
  // the scalar's results bit for bit).
  void SegCostPartialBatch(const Eigen::Ref<const Eigen::MatrixXd>& from,
                           const Eigen::Vector2d& to, Eigen::Ref<Eigen::VectorXd> costs) {
    KINOPLAN_CHECK(from.rows() == system().state_dim());
    KINOPLAN_CHECK(costs.size() == from.cols());
    DoSegCostPartialBatch(from, to, costs);
  }

  // Steers to the position `to`. False (and `edge` unspecified) when no
  // trajectory was found.
  bool SteerPartial(const StateVector& from, const Eigen::Vector2d& to, Edge* edge) {
    CheckState(from);
    KINOPLAN_CHECK(edge != nullptr);
    edge->sampler.sample = nullptr;
    return DoSteerPartial(from, to, edge);
  }

  // Full-state TPBVP, free final time. Only when supports_full().
  double SegCostFull(const StateVector& from, const StateVector& to,
                     double* duration = nullptr) {
    CheckState(from);
    CheckState(to);
    KINOPLAN_CHECK(supports_full()) << system().name() << " has no full-state steering";
    return DoSegCostFull(from, to, duration);
  }
  bool SteerFull(const StateVector& from, const StateVector& to, Edge* edge) {
    CheckState(from);
    CheckState(to);
    KINOPLAN_CHECK(edge != nullptr);
    KINOPLAN_CHECK(supports_full()) << system().name() << " has no full-state steering";
    edge->sampler.sample = nullptr;
    return DoSteerFull(from, to, edge);
  }

  // A cooperative stop request for long calls (an Ipopt solve can take
  // seconds): a planner sets it for the duration of its Solve() (and clears
  // it with nullptr); an implementation that can stop early polls
  // ShouldStop() inside its call and then fails the call (Steer* returns
  // false, SegCost* +inf). Cheap closed-form steering ignores it.
  void set_stop_request(std::function<bool()> stop) { stop_ = std::move(stop); }

 protected:
  bool ShouldStop() const { return stop_ && stop_(); }

 private:
  std::function<bool()> stop_;

  void CheckState(const StateVector& x) const {
    KINOPLAN_CHECK(x.size() == system().state_dim())
        << x.size() << " vs " << system().state_dim();
  }

  virtual double DoSegCostPartial(const StateVector& from, const Eigen::Vector2d& to,
                                  double* duration) = 0;
  virtual void DoSegCostPartialBatch(const Eigen::Ref<const Eigen::MatrixXd>& from,
                                     const Eigen::Vector2d& to,
                                     Eigen::Ref<Eigen::VectorXd> costs) {
    StateVector x(from.rows());
    for (Eigen::Index i = 0; i < from.cols(); ++i) {
      x = from.col(i);
      costs[i] = DoSegCostPartial(x, to, nullptr);
    }
  }
  virtual bool DoSteerPartial(const StateVector& from, const Eigen::Vector2d& to,
                              Edge* edge) = 0;
  virtual double DoSegCostFull(const StateVector& /*from*/, const StateVector& /*to*/,
                               double* /*duration*/) {
    return kInfeasible;
  }
  virtual bool DoSteerFull(const StateVector& /*from*/, const StateVector& /*to*/,
                           Edge* /*edge*/) {
    return false;
  }
};

}  // namespace kinoplan

#endif  // KINOPLAN_STEERING_STEERING_H_
