// Learned PFF steering for the kinematic car: a neural controller rolled out
// with RK4 (SteerPartial) and a neural cost-to-go (SegCostPartial).
//
//   KinematicCar car(bounds);                          // the scenario's limits
//   absl::StatusOr<CarPffModels> models = LoadCarPffModels("models/car");
//   absl::StatusOr<std::unique_ptr<LearnedPffSteering>> steer =
//       LearnedPffSteering::Create(car, cost, *models);
//   Edge edge;
//   (*steer)->SteerPartial(x0, target, &edge);   // edge.cost: true integral
//   double J = (*steer)->SegCostPartial(x0, target);   // network estimate
//
// ## SteerPartial: the rollout
// The controller u = pi(features(x, target)) (learning/car_model.h) is
// sampled every `control_step` seconds and held constant over the step
// (zero-order hold); the state is integrated with `substeps` RK4 steps per
// control step. Controls are clamped to the system's control bounds, and the
// acceleration further to [(v_lo - v)/h, (v_hi - v)/h] so that the speed (linear
// in t under the hold) stays within the speed bounds over the whole step.
// The rollout stops
//  - when the position error to the target grows again after a new least
//    error within `capture_radius` was reached (the car passed its closest
//    point; the start itself does not count, as a car near the target may
//    have to move away first), or
//  - after `patience` seconds without a new least error, or at `max_duration`;
// and the edge is cut at the knot of least error. With `refine_end` the last
// hold interval is then shortened (or the next one started) to the time of
// least error on it: on the interval after the best knot when the car still
// closes in on the target there (d/dt |p - target|^2 < 0), else on the one
// before it, and on the other one only if that finds no smaller error;
// found by Brent's method (base/golden_section.h) on the squared error,
// to 1e-6 s.
//
// Deviation (issue 11; from the golden-section search on both intervals
// before it, not from the paper): what: one interval (the derivative's sign
// says which) and Brent's method instead of the golden section on both.
// Why: the two searches took about 50 RK4 holds per rollout, as many as the
// rollout itself. Effect: a handful of evaluations per rollout; the chosen
// end time moves within the 1e-6 s tolerance: car plans' costs change by
// < 1e-7 relative (car_forest, car_walls, fmt_pff_paper / fmt_pff, 1000
// samples, seeds 1-3), eval_controller unchanged (100 % within 0.3, median
// cost ratio 1.00018).
//
// The trajectory follows dynamics/trajectory.h exactly: samples at every
// control step, a duplicated sample (same t and x) where the held control
// changes, so that Resimulate(car, edge.trajectory, control_step / substeps)
// reproduces the states (the same RK4 steps; within 1e-9), and
// TrajectoryCost(cost, edge.trajectory) == edge.cost, the true cost. The
// heading is left unwrapped along the trajectory (so edges concatenate).
// end_error = |position(end_state) - target|: the steering is inexact
// (partial_is_exact() is false) and offers no full-state steering.
//
// ## SegCostPartial
// max(0, J) of the cost-to-go network (an estimate of the optimal cost);
// `duration` gets its time-to-go output. The batched form evaluates the
// network once per block of `batch_capacity` candidates.
//
// ## Inference (issue 11; deviation from the float64 evaluation before it)
// What: with `inference` = kFloat32 (the default) both networks run as
// float32 copies made at Create (learning/mlp_f32.h: AVX-512, else AVX2 +
// FMA chosen at run time when the CPU has them, so the portable default
// build gets them too); kFloat64 keeps Mlp::Evaluate, bit for bit the
// steering before.
// Why: the controller pass is most of a rollout and the cost-to-go most of
// the rest of the car's planning time.
// Effect (shipped models): network outputs within 6e-6 of their std
// (learning/mlp_f32_test); 300 rollouts over the training ranges (each
// kernel the CPU runs: 900 on an AVX-512 CPU) keep their sample counts,
// costs within 3.1e-7 (relative), end states within 8.9e-7, cost-to-go
// within 1.8e-6 (relative) of float64
// (Float32RolloutsMatchFloat64); eval_controller (1000 starts) unchanged:
// 100 % within 0.3, median cost ratio 1.00018 (1.00018 before); the car
// plans' costs change by <= 1e-7 relative (every planner x 2 sample counts x 2 radii x 3 seeds on the four shipped scenarios; README).
// Speed (default build, CPU-time medians of 5, one core, load 4-6,
// 2026-12-15): controller pass 2.23 -> 0.31 us (portable kernel 0.80 us), a
// 2.6 s rollout 153 -> 34 us with Rk4Hold (below), car_forest
// fmt_pff_paper at 1000 samples 112 -> 26.6 ms (learning/mlp_benchmark,
// planning/planner_benchmark BM_Car).
//
// The rollout integrates each hold with KinematicCar::Rk4Hold: the same RK4
// steps as Rk4Integrate, sin and cos by angle addition (deviation: positions
// within 1.8e-15 of Rk4StepFixed per hold; dynamics/kinematic_car.h). The
// cos and sin of a knot's heading are computed once, for both the features
// and the hold from it: libm's at the start, after that the ones Rk4Hold
// rotated to the end of the hold before (deviation: within 3e-14 of libm's;
// no libm call per hold where |omega h / 2| <= 0.02, against three sincos
// before; the refinement reuses the knot's).
//
// The 2.6 s rollout of learning/mlp_benchmark (BM_Rollout, 53 holds,
// default build, CPU time, one core), after the AVX-512 kernel, these
// shared cos and sin, the one-sided Brent refinement and fixed-size knots
// (issue 11): 15.9 us against main's 28.1 us, medians of 8 alternating runs
// at load 5.2 (main measured 26.1 us at load 1); by kernel at load 5-5.6:
// AVX-512 17.8, AVX2 21.2, portable 45.0 us (float64 170 us).
#ifndef KINOPLAN_STEERING_LEARNED_PFF_STEERING_H_
#define KINOPLAN_STEERING_LEARNED_PFF_STEERING_H_

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "dynamics/kinematic_car.h"
#include "dynamics/running_cost.h"
#include "learning/car_model.h"
#include "learning/mlp.h"
#include "learning/mlp_f32.h"
#include "steering/steering.h"

namespace kinoplan {

struct LearnedPffSteeringOptions {
  double control_step = 0.05;   // zero-order-hold period of the controller [s]
  int substeps = 5;             // RK4 steps per control step
  double max_duration = 15.0;   // time cap of a rollout [s]
  double capture_radius = 0.1;  // within this error, stop as soon as the error grows [m]
  double patience = 8.0;        // stop after this long without a new least error [s]
  bool refine_end = true;       // cut the last interval at the time of least error
  int batch_capacity = 64;      // candidates per batched cost-to-go product
  // Network arithmetic (see "Inference" above): float32 copies of both
  // networks (learning/mlp_f32.h), or the stored float64 models as they are.
  enum class Inference { kFloat64, kFloat32 };
  Inference inference = Inference::kFloat32;
  MlpKernel kernel = MlpKernel::kAuto;  // the float32 kernel; kAvx2Fma needs the CPU's support

  absl::Status Validate() const;
};

class LearnedPffSteering final : public Steering {
 public:
  // `car` must outlive the steering. InvalidArgument on bad options, a cost
  // of the wrong dimension, or models that do not fit the car's features.
  static absl::StatusOr<std::unique_ptr<LearnedPffSteering>> Create(
      const KinematicCar& car, RunningCost cost, CarPffModels models,
      LearnedPffSteeringOptions options = {});

  const System& system() const override { return car_; }
  const RunningCost& running_cost() const override { return cost_; }
  bool partial_is_exact() const override { return false; }
  bool supports_full() const override { return false; }

  const CarPffModels& models() const { return models_; }
  const LearnedPffSteeringOptions& options() const { return options_; }

  // The controller's (unclamped) control at `state` for `target`.
  Eigen::Vector2d PolicyControl(const StateVector& state, const Eigen::Vector2d& target);

 private:
  LearnedPffSteering(const KinematicCar& car, RunningCost cost, CarPffModels models,
                     LearnedPffSteeringOptions options);

  double DoSegCostPartial(const StateVector& from, const Eigen::Vector2d& to,
                          double* duration) override;
  void DoSegCostPartialBatch(const Eigen::Ref<const Eigen::MatrixXd>& from,
                             const Eigen::Vector2d& to,
                             Eigen::Ref<Eigen::VectorXd> costs) override;
  bool DoSteerPartial(const StateVector& from, const Eigen::Vector2d& to, Edge* edge) override;

  // PolicyControl of state[0..4) with c, s = cos and sin of its heading.
  Eigen::Vector2d PolicyControl(const double* state, double c, double s,
                                const Eigen::Vector2d& target);
  // The bounded, held control at `x` (heading cos c, sin s) for one step of length h.
  KinematicCar::Control HeldControl(const KinematicCar::State& x, double c, double s,
                                    const Eigen::Vector2d& to, double h);
  // Integrates the hold u over [0, h] in ceil(h / max_substep) RK4 steps (as
  // Resimulate); c, s: cos and sin of x's heading; c_end, s_end (optional):
  // those of the end state's, rotated along (KinematicCar::Rk4Hold).
  KinematicCar::State Propagate(const KinematicCar::State& x, double c, double s,
                                const KinematicCar::Control& u, double h,
                                double* c_end = nullptr, double* s_end = nullptr) const;

  const KinematicCar& car_;
  RunningCost cost_;
  CarPffModels models_;
  LearnedPffSteeringOptions options_;
  double max_substep_;
  // Scratch.
  MlpWorkspace controller_ws_;
  MlpWorkspace cost_ws_;
  MlpBatchWorkspace batch_ws_;
  // The float32 copies (Inference::kFloat32) and their scratch.
  MlpF32 controller_f32_, cost_to_go_f32_;
  MlpF32Workspace controller_f32_ws_, cost_f32_ws_;
  Eigen::VectorXd features_, out_;
  Eigen::MatrixXd batch_features_, batch_out_;
  std::vector<double> knot_t_;          // rollout knots: times,
  // Fixed-size types: a StateVector copy is a memmove call (Eigen's copy of
  // a bounded dynamic vector), 4 % of a rollout.
  std::vector<KinematicCar::State> knot_x_;    // states,
  std::vector<KinematicCar::Control> knot_u_;  // the controls held from them,
  std::vector<double> knot_cos_, knot_sin_;  // and the cos and sin of their headings
};

}  // namespace kinoplan

#endif  // KINOPLAN_STEERING_LEARNED_PFF_STEERING_H_
