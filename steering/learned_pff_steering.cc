#include "steering/learned_pff_steering.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "absl/strings/str_cat.h"
#include "base/golden_section.h"
#include "dynamics/integrator.h"
#include "dynamics/trajectory.h"

namespace kinoplan {

absl::Status LearnedPffSteeringOptions::Validate() const {
  const auto bad = [](const char* field, const char* why) {
    return absl::InvalidArgumentError(
        absl::StrCat("learned PFF steering options: ", field, " ", why));
  };
  if (!(control_step > 0) || !std::isfinite(control_step)) {
    return bad("control_step", "must be finite and > 0");
  }
  if (substeps < 1) return bad("substeps", "must be >= 1");
  if (!(max_duration >= control_step) || !std::isfinite(max_duration)) {
    return bad("max_duration", "must be finite and >= control_step");
  }
  if (!(capture_radius >= 0)) return bad("capture_radius", "must be >= 0");
  if (!(patience > 0)) return bad("patience", "must be > 0");
  if (batch_capacity < 1) return bad("batch_capacity", "must be >= 1");
  if (inference != Inference::kFloat32 && inference != Inference::kFloat64) {
    return bad("inference", "must be kFloat32 or kFloat64");
  }
  if (kernel != MlpKernel::kAuto && kernel != MlpKernel::kPortable &&
      kernel != MlpKernel::kAvx2Fma && kernel != MlpKernel::kAvx512) {
    return bad("kernel", "must be auto, portable, avx2_fma or avx512");
  }
  if (kernel == MlpKernel::kAvx2Fma && !CpuHasAvx2Fma()) {
    return bad("kernel", "avx2_fma needs a CPU with AVX2 and FMA; this one lacks them");
  }
  if (kernel == MlpKernel::kAvx512 && !CpuHasAvx512()) {
    return bad("kernel", "avx512 needs a CPU with AVX-512F; this one lacks it");
  }
  return absl::OkStatus();
}

absl::StatusOr<std::unique_ptr<LearnedPffSteering>> LearnedPffSteering::Create(
    const KinematicCar& car, RunningCost cost, CarPffModels models,
    LearnedPffSteeringOptions options) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  if (absl::Status s = cost.Validate(car.control_dim()); !s.ok()) return s;
  const int dim = CarFeatureDim(models.features);
  if (models.controller.input_dim() != dim || models.controller.output_dim() != 2 ||
      models.cost_to_go.input_dim() != dim || models.cost_to_go.output_dim() != 2) {
    return absl::InvalidArgumentError(absl::StrCat(
        "learned PFF steering: models do not fit the \"", CarFeatureSetName(models.features),
        "\" features: controller ", models.controller.input_dim(), " -> ",
        models.controller.output_dim(), ", cost-to-go ", models.cost_to_go.input_dim(),
        " -> ", models.cost_to_go.output_dim(), ", expected ", dim, " -> 2"));
  }
  if (absl::Status s = models.controller.Validate(); !s.ok()) return s;
  if (absl::Status s = models.cost_to_go.Validate(); !s.ok()) return s;
  return std::unique_ptr<LearnedPffSteering>(
      new LearnedPffSteering(car, std::move(cost), std::move(models), options));
}

LearnedPffSteering::LearnedPffSteering(const KinematicCar& car, RunningCost cost,
                                       CarPffModels models, LearnedPffSteeringOptions options)
    : car_(car),
      cost_(std::move(cost)),
      models_(std::move(models)),
      options_(options),
      max_substep_(options.control_step / options.substeps),
      controller_ws_(models_.controller),
      cost_ws_(models_.cost_to_go),
      batch_ws_(models_.cost_to_go, options.batch_capacity),
      controller_f32_(models_.controller, options.kernel),
      cost_to_go_f32_(models_.cost_to_go, options.kernel),
      controller_f32_ws_(controller_f32_),
      cost_f32_ws_(cost_to_go_f32_),
      features_(CarFeatureDim(models_.features)),
      out_(2),
      batch_features_(CarFeatureDim(models_.features), options.batch_capacity),
      batch_out_(2, options.batch_capacity) {}

Eigen::Vector2d LearnedPffSteering::PolicyControl(const StateVector& state,
                                                  const Eigen::Vector2d& target) {
  const double theta = state[KinematicCar::kTheta];
  return PolicyControl(state.data(), std::cos(theta), std::sin(theta), target);
}

Eigen::Vector2d LearnedPffSteering::PolicyControl(const double* state, double c, double s,
                                                  const Eigen::Vector2d& target) {
  CarFeatures(models_.features, state, c, s, target, features_.data());
  if (options_.inference == LearnedPffSteeringOptions::Inference::kFloat32) {
    controller_f32_.Evaluate(features_.data(), &controller_f32_ws_, out_.data());
  } else {
    models_.controller.Evaluate(features_, &controller_ws_, out_);
  }
  return out_;
}

KinematicCar::Control LearnedPffSteering::HeldControl(const KinematicCar::State& x, double c,
                                                      double s, const Eigen::Vector2d& to,
                                                      double h) {
  const Eigen::Vector2d raw = PolicyControl(x.data(), c, s, to);
  const Bounds& b = car_.bounds();
  // Keep v in [v_lo, v_hi] over the hold: v(t) = v + a t is linear in t.
  const double v = x[KinematicCar::kV];
  double a = raw[KinematicCar::kAccel];
  if (std::isfinite(b.state_upper[KinematicCar::kV])) {
    a = std::min(a, (b.state_upper[KinematicCar::kV] - v) / h);
  }
  if (std::isfinite(b.state_lower[KinematicCar::kV])) {
    a = std::max(a, (b.state_lower[KinematicCar::kV] - v) / h);
  }
  // System::ClampControl's max-then-min, on scalars.
  const auto clamp = [&](double value, int i) {
    return std::min(std::max(value, b.control_lower[i]), b.control_upper[i]);
  };
  KinematicCar::Control u;
  u[KinematicCar::kOmega] = clamp(raw[KinematicCar::kOmega], KinematicCar::kOmega);
  u[KinematicCar::kAccel] = clamp(a, KinematicCar::kAccel);
  return u;
}

KinematicCar::State LearnedPffSteering::Propagate(const KinematicCar::State& x, double c,
                                                  double s, const KinematicCar::Control& u,
                                                  double h, double* c_end,
                                                  double* s_end) const {
  // The step count of Resimulate(system, traj, max_substep_).
  const int steps = std::max(1, static_cast<int>(std::ceil(h / max_substep_ - 1e-9)));
  // Rk4Integrate(car_, x, u, u, h, steps) on fixed-size types, with sin and
  // cos by angle addition (dynamics/kinematic_car.h: within 1e-12 of it);
  // c, s: the cos and sin of x's heading.
  return KinematicCar::Rk4Hold(x, c, s, u, h, steps, c_end, s_end);
}

double LearnedPffSteering::DoSegCostPartial(const StateVector& from, const Eigen::Vector2d& to,
                                            double* duration) {
  CarFeatures(models_.features, from.data(), to, features_.data());
  if (options_.inference == LearnedPffSteeringOptions::Inference::kFloat32) {
    cost_to_go_f32_.Evaluate(features_.data(), &cost_f32_ws_, out_.data());
  } else {
    models_.cost_to_go.Evaluate(features_, &cost_ws_, out_);
  }
  if (duration != nullptr) *duration = std::max(0.0, out_[1]);
  return std::max(0.0, out_[0]);
}

void LearnedPffSteering::DoSegCostPartialBatch(const Eigen::Ref<const Eigen::MatrixXd>& from,
                                               const Eigen::Vector2d& to,
                                               Eigen::Ref<Eigen::VectorXd> costs) {
  const Eigen::Index n = from.cols();
  const Eigen::Index cap = batch_ws_.capacity();
  for (Eigen::Index lo = 0; lo < n; lo += cap) {
    const Eigen::Index len = std::min(cap, n - lo);
    for (Eigen::Index i = 0; i < len; ++i) {
      CarFeatures(models_.features, from.col(lo + i).data(), to,
                  batch_features_.col(i).data());
    }
    if (options_.inference == LearnedPffSteeringOptions::Inference::kFloat32) {
      cost_to_go_f32_.EvaluateBatch(batch_features_.leftCols(len), &cost_f32_ws_,
                                    batch_out_.leftCols(len));
    } else {
      models_.cost_to_go.EvaluateBatch(batch_features_.leftCols(len), &batch_ws_,
                                       batch_out_.leftCols(len));
    }
    costs.segment(lo, len) = batch_out_.row(0).head(len).transpose().cwiseMax(0.0);
  }
}

bool LearnedPffSteering::DoSteerPartial(const StateVector& from, const Eigen::Vector2d& to,
                                        Edge* edge) {
  const double h = options_.control_step;
  // |position - to|: the car's position is (x, y) (System::Position without
  // its size check; the same arithmetic).
  const auto error = [&](const KinematicCar::State& x) {
    const double dx = x[KinematicCar::kX] - to[0], dy = x[KinematicCar::kY] - to[1];
    return std::sqrt(dx * dx + dy * dy);
  };
  // Knots of the rollout: time, state, the cos and sin of its heading, and
  // the control held from there. The start's cos and sin come from libm,
  // every later knot's from the rotations of the RK4 hold that ends there
  // (KinematicCar::Rk4Hold's cos_end, sin_end: within 3e-14 of libm's); the
  // features and the hold from a knot use both.
  std::vector<double>& t = knot_t_;
  std::vector<KinematicCar::State>& xs = knot_x_;
  std::vector<KinematicCar::Control>& us = knot_u_;
  std::vector<double>& cs = knot_cos_;
  std::vector<double>& sn = knot_sin_;
  t.assign(1, 0.0);
  xs.assign(1, KinematicCar::State(from));
  cs.assign(1, std::cos(from[KinematicCar::kTheta]));
  sn.assign(1, std::sin(from[KinematicCar::kTheta]));
  us.clear();
  double best = error(from);
  int best_k = 0;
  for (int k = 0;; ++k) {
    if (best == 0.0) break;  // already there: the edge is the single start sample
    if (t[k] >= options_.max_duration - 1e-9) break;
    const double t_next = (k + 1) * h;
    const double hk = t_next - t[k];
    us.push_back(HeldControl(xs[k], cs[k], sn[k], to, hk));
    double c_next, s_next;
    xs.push_back(Propagate(xs[k], cs[k], sn[k], us[k], hk, &c_next, &s_next));
    cs.push_back(c_next);
    sn.push_back(s_next);
    t.push_back(t_next);
    if (!xs.back().allFinite()) return false;
    const double e = error(xs.back());
    if (e < best) {
      best = e;
      best_k = k + 1;
    } else if (best_k > 0 && best <= options_.capture_radius) {
      break;  // passed the closest point (a start near the target may first move away)
    }
    if (t_next - t[best_k] >= options_.patience) break;
  }

  // Refinement: the time of least error on the hold interval after the best
  // knot when the car still closes in on the target there, d/dt |p - to|^2 =
  // 2 v (p - to) . (cos th, sin th) < 0, else on the interval before it; the
  // other interval only if that finds no smaller error. Brent's method on
  // the squared error (smooth where the error has a kink at 0).
  int end_k = best_k;         // last full knot kept
  double tail = 0.0;          // length of a partial interval after knot end_k
  KinematicCar::State tail_state;
  if (options_.refine_end) {
    // The least error after holding us[k] from xs[k] for (0, h]; improves
    // (best, end_k, tail, tail_state) when it is below best.
    const auto search = [&](int k) {
      const double c = cs[k], s = sn[k];
      double least_sq = std::numeric_limits<double>::infinity(), least_len = 0.0;
      KinematicCar::State least_x;
      const auto f = [&](double sigma) {
        const double len = (t[k] + sigma) - t[k];
        if (!(len > 0)) return error(xs[k]) * error(xs[k]);
        const KinematicCar::State y = Propagate(xs[k], c, s, us[k], len);
        const double dx = y[KinematicCar::kX] - to[0], dy = y[KinematicCar::kY] - to[1];
        const double sq = dx * dx + dy * dy;
        if (sq < least_sq) {
          least_sq = sq;
          least_len = len;
          least_x = y;
        }
        return sq;
      };
      BrentMinimize(f, 0.0, t[k + 1] - t[k], /*abs_tol=*/1e-6, /*max_evaluations=*/40);
      if (least_len > 0 && std::sqrt(least_sq) < best) {
        best = std::sqrt(least_sq);  // == error(least_x)
        end_k = k;
        tail = least_len;
        tail_state = least_x;
        return true;
      }
      return false;
    };
    const KinematicCar::State& xb = xs[best_k];
    const double closing = xb[KinematicCar::kV] * ((xb[KinematicCar::kX] - to[0]) * cs[best_k] +
                                                   (xb[KinematicCar::kY] - to[1]) * sn[best_k]);
    const bool has_after = best_k < static_cast<int>(us.size()), has_before = best_k >= 1;
    if (closing < 0) {
      if (!(has_after && search(best_k)) && has_before) search(best_k - 1);
    } else {
      if (!(has_before && search(best_k - 1)) && has_after) search(best_k);
    }
  }

  // The trajectory under the convention: a duplicated sample where the held
  // control changes.
  Trajectory& tr = edge->trajectory;
  tr.clear();
  const bool has_tail = tail > 0;
  // At most two samples per knot and the tail: one allocation per vector
  // (growing by doubling was 11 % of the car's planning time).
  tr.reserve(2 * (end_k + 1) + 1);
  for (int k = 0; k <= end_k; ++k) {
    if (k > 0) tr.Append(t[k], xs[k], us[k - 1]);
    const bool continues = k < end_k || has_tail;
    if (continues && (k == 0 || us[k] != us[k - 1])) {
      tr.Append(t[k], xs[k], us[k]);
    } else if (k == 0) {
      tr.Append(t[0], xs[0], us.empty() ? KinematicCar::Control::Zero() : us[0]);
    }
  }
  if (has_tail) tr.Append(t[end_k] + tail, tail_state, us[end_k]);
  edge->end_state = tr.x.back();
  edge->cost = TrajectoryCost(cost_, tr);
  edge->duration = tr.t.back();
  edge->end_error = error(edge->end_state);
  return true;
}

}  // namespace kinoplan
