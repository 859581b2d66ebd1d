// The double integrator's exact steering (closed forms) behind the Steering
// interface.
//
//   DoubleIntegrator2D di;
//   RunningCost cost{1.0, ControlVector::Ones(2)};
//   DoubleIntegrator2DSteering steer(di, cost);       // or ::Create(...) for a Status
//   double T;
//   double J = steer.SegCostPartial(x0, Eigen::Vector2d(3, 4), &T);
//   Edge edge;
//   steer.SteerFull(x0, x1, &edge);   // edge.trajectory sampled every <= sample_dt
//
// SegCostPartial / SteerPartial: di::PffCost / di::SolvePff with the 2-D
// workspace position fixed (axes 0 and 1; for D > 2 the other axes are
// free). SegCostFull / SteerFull: di::TpbvpCost / di::SolveTpbvp. All exact:
// SegCost* equals the cost of the matching Steer* edge, and
// partial_is_exact() and supports_full() are true. SteerPartial from a state
// of the last SegCostPartialBatch to its target (a planner connecting the
// best parent it ranked) reuses that batch's cost and arrival time instead
// of solving the quartic again: the same arc bit for bit (the batch equals
// PffCost bit for bit), ~one scalar SegCost less per connection.
//
// Edges: trajectory.t from 0 to T at n = ceil(T / sample_dt) equal steps,
// x[0] == from exactly, x.back() == end_state exactly (the target for the
// full TPBVP; for PFF the chosen end state, whose position is the target
// exactly, so end_error = 0), control linear between samples (exact: the
// optimal control is linear in t), cost = the closed-form J, which is the
// integral of the running cost along the samples. from == to (PFF: same
// position) gives a one-sample edge of cost 0 and duration 0.
//
// Steer* returns false for an edge longer than kMaxEdgeSamples * sample_dt
// (only absurd distances get there). The system's bounds are NOT enforced: the closed forms are unconstrained
// (collision and bound checks are the planners' business). With
// cost.time_weight == 0 there is no optimal arrival time: SegCost* return
// +inf and Steer* false (except from == to).
#ifndef KINOPLAN_STEERING_DOUBLE_INTEGRATOR_STEERING_H_
#define KINOPLAN_STEERING_DOUBLE_INTEGRATOR_STEERING_H_

#include <cstring>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "base/check.h"
#include "dynamics/double_integrator.h"
#include "dynamics/running_cost.h"
#include "steering/double_integrator_arc.h"
#include "steering/double_integrator_pff.h"
#include "steering/double_integrator_tpbvp.h"
#include "steering/steering.h"

namespace kinoplan {

struct DoubleIntegratorSteeringOptions {
  // Steer* trajectories are sampled at most this far apart in time [s] (and
  // at both ends). > 0 and finite.
  double sample_dt = 0.05;

  absl::Status Validate() const;
};

template <int D>
class DoubleIntegratorSteering final : public Steering {
 public:
  using Model = DoubleIntegrator<D>;
  using State = typename Model::State;
  using Control = typename Model::Control;

  // `system` must outlive this object. cost.control_weight has D entries;
  // cost and options must be valid (checked: use Create for a Status).
  DoubleIntegratorSteering(const DoubleIntegrator<D>& system, RunningCost cost,
                           DoubleIntegratorSteeringOptions options = {})
      : system_(system), cost_(std::move(cost)), options_(options) {
    const absl::Status cost_ok = cost_.Validate(D);
    KINOPLAN_CHECK(cost_ok.ok()) << cost_ok;
    const absl::Status options_ok = options_.Validate();
    KINOPLAN_CHECK(options_ok.ok()) << options_ok;
    r_ = cost_.control_weight;
    w_ = cost_.time_weight;
  }

  // The same, with bad cost / options reported as InvalidArgument.
  static absl::StatusOr<std::unique_ptr<DoubleIntegratorSteering>> Create(
      const DoubleIntegrator<D>& system, RunningCost cost,
      DoubleIntegratorSteeringOptions options = {}) {
    if (absl::Status s = cost.Validate(D); !s.ok()) return s;
    if (absl::Status s = options.Validate(); !s.ok()) return s;
    return std::make_unique<DoubleIntegratorSteering>(system, std::move(cost), options);
  }

  const System& system() const override { return system_; }
  const RunningCost& running_cost() const override { return cost_; }
  bool partial_is_exact() const override { return true; }
  bool supports_full() const override { return true; }
  const DoubleIntegratorSteeringOptions& options() const { return options_; }

  // Steer* gives up (returns false) on edges that would need more samples
  // than this (T > kMaxEdgeSamples * sample_dt); SegCost* still answers.
  static constexpr int kMaxEdgeSamples = 1 << 20;

  // Fixed-size entry points for callers that know the model (no conversion).
  double PffCost(const State& from, const Eigen::Vector2d& to, double* duration) const {
    return di::PffCost<D, 2>(from, to, r_, w_, duration);
  }
  double TpbvpCost(const State& from, const State& to, double* duration) const {
    return di::TpbvpCost<D>(from, to, r_, w_, duration);
  }

 private:
  double DoSegCostPartial(const StateVector& from, const Eigen::Vector2d& to,
                          double* duration) override {
    const State x0 = from;
    return di::PffCost<D, 2>(x0, to, r_, w_, duration);
  }
  void DoSegCostPartialBatch(const Eigen::Ref<const Eigen::MatrixXd>& from,
                             const Eigen::Vector2d& to,
                             Eigen::Ref<Eigen::VectorXd> costs) override {
    const Eigen::Index n = from.cols();
    if (last_batch_.from.cols() < n) {
      last_batch_.from.resize(2 * D, 2 * n);
      last_batch_.durations.resize(2 * n);
    }
    di::PffCostBatch<D>(from, to, r_, w_, costs, last_batch_.durations.data());
    for (Eigen::Index j = 0; j < n; ++j) {  // fixed-size column copies
      Eigen::Map<Eigen::Matrix<double, 2 * D, 1>>{last_batch_.from.col(j).data()} =
          Eigen::Map<const Eigen::Matrix<double, 2 * D, 1>>{from.col(j).data()};
    }
    last_batch_.costs.assign(costs.data(), costs.data() + n);
    last_batch_.to = to;
  }
  bool DoSteerPartial(const StateVector& from, const Eigen::Vector2d& to,
                      Edge* edge) override {
    const State x0 = from;
    // A planner steers to the target of its last batch from one of its
    // states (the best parent): take that column's J and T.
    if (const int j = last_batch_.Find(x0, to); j >= 0) {
      return Fill(di::SolvePffWithCost<D, 2>(x0, to, r_, w_, last_batch_.costs[j],
                                             last_batch_.durations[j]),
                  edge);
    }
    return Fill(di::SolvePff<D, 2>(x0, to, r_, w_), edge);
  }
  double DoSegCostFull(const StateVector& from, const StateVector& to,
                       double* duration) override {
    const State x0 = from, x1 = to;
    return di::TpbvpCost<D>(x0, x1, r_, w_, duration);
  }
  bool DoSteerFull(const StateVector& from, const StateVector& to, Edge* edge) override {
    const State x0 = from, x1 = to;
    return Fill(di::SolveTpbvp<D>(x0, x1, r_, w_), edge);
  }

  bool Fill(const di::Arc<D>& arc, Edge* edge) const {
    if (!arc.feasible()) return false;
    if (arc.duration > kMaxEdgeSamples * options_.sample_dt) return false;
    arc.Sample(options_.sample_dt, &edge->trajectory);
    edge->end_state = arc.to;
    edge->cost = arc.cost;
    edge->duration = arc.duration;
    edge->end_error = 0.0;
    EncodeArc(arc, options_.sample_dt, edge->sampler.params);
    edge->sampler.sample = &SampleEncodedArc;
    return true;
  }

  // The EdgeSampler encoding: from, to, u0, u1, duration, sample_dt.
  static constexpr int kArcParams = 6 * D + 2;
  static_assert(kArcParams <= EdgeSampler::kMaxParams, "arc parameters");
  static void EncodeArc(const di::Arc<D>& arc, double sample_dt, double* p) {
    Eigen::Map<State>{p} = arc.from;
    Eigen::Map<State>{p + 2 * D} = arc.to;
    Eigen::Map<Control>{p + 4 * D} = arc.u0;
    Eigen::Map<Control>{p + 5 * D} = arc.u1;
    p[6 * D] = arc.duration;
    p[6 * D + 1] = sample_dt;
  }
  // The same samples as Fill's arc.Sample (the arc's fields copied exactly).
  static void SampleEncodedArc(const double* p, Trajectory* out) {
    di::Arc<D> arc;
    arc.from = Eigen::Map<const State>(p);
    arc.to = Eigen::Map<const State>(p + 2 * D);
    arc.u0 = Eigen::Map<const Control>(p + 4 * D);
    arc.u1 = Eigen::Map<const Control>(p + 5 * D);
    arc.duration = p[6 * D];
    arc.cost = 0.0;  // feasible (Sample's check); the samples do not depend on it
    arc.Sample(p[6 * D + 1], out);
  }

  // The last SegCostPartialBatch: its states, target, costs and arrival
  // times (PffCost's bit for bit, so SolvePffWithCost from them is SolvePff's
  // arc). Capacity reused: no allocation once grown.
  struct LastBatch {
    Eigen::MatrixXd from;  // 2D x capacity; the first costs.size() columns
    Eigen::Vector2d to = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
    std::vector<double> costs, durations;

    // The column whose state is `x` bit for bit when `target` is `to`; -1 if none.
    int Find(const State& x, const Eigen::Vector2d& target) const {
      if (std::memcmp(target.data(), to.data(), sizeof(double) * 2) != 0) return -1;
      for (size_t j = 0; j < costs.size(); ++j) {
        if (std::memcmp(from.col(j).data(), x.data(), sizeof(double) * 2 * D) == 0) {
          return static_cast<int>(j);
        }
      }
      return -1;
    }
  };
  LastBatch last_batch_;

  const DoubleIntegrator<D>& system_;
  RunningCost cost_;
  DoubleIntegratorSteeringOptions options_;
  Control r_;  // cost_.control_weight, fixed-size
  double w_;   // cost_.time_weight
};

using DoubleIntegrator2DSteering = DoubleIntegratorSteering<2>;

}  // namespace kinoplan

#endif  // KINOPLAN_STEERING_DOUBLE_INTEGRATOR_STEERING_H_
