#include "steering/trajectory_refiner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "base/check.h"
#include "steering/obstacle_clearance.h"

namespace kinoplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

absl::Status Bad(const std::string& what) {
  return absl::InvalidArgumentError(absl::StrCat("refinement: ", what));
}

// The position's entries of the stacked (x, u), sorted as PathConstraint
// wants them, and where x and y are in that order.
struct PositionVars {
  std::vector<int> vars;
  int ix = 0, iy = 1;
  explicit PositionVars(const System& s) {
    const auto& p = s.position_indices();
    vars = {std::min(p[0], p[1]), std::max(p[0], p[1])};
    ix = p[0] < p[1] ? 0 : 1;
    iy = 1 - ix;
  }
  Eigen::Vector2d Of(const double* v) const { return {v[ix], v[iy]}; }
  // Writes a gradient over (x, y) into the sorted order.
  void Put(const Eigen::Vector2d& g, double* out) const {
    out[ix] = g.x();
    out[iy] = g.y();
  }
};

// lo + margin <= p <= hi - margin at every point (linear).
class WorkspaceConstraint final : public PathConstraint {
 public:
  WorkspaceConstraint(const PositionVars& pv, Eigen::Vector2d lo, Eigen::Vector2d hi)
      : pv_(pv), lo_(std::move(lo)), hi_(std::move(hi)) {}
  int num_rows() const override { return 2; }
  const std::vector<int>& variables() const override { return pv_.vars; }
  void Bounds(int, double* lower, double* upper) const override {
    pv_.Put(lo_, lower);
    pv_.Put(hi_, upper);
  }
  void Evaluate(int, const double* v, double* g) const override {
    g[0] = v[0];
    g[1] = v[1];
  }
  void Jacobian(int, const double*, double* J) const override {
    J[0] = 1.0, J[1] = 0.0, J[2] = 0.0, J[3] = 1.0;
  }
  void WeightedHessian(int, const double*, const double*, double* H) const override {
    std::fill(H, H + 4, 0.0);
  }

 private:
  const PositionVars& pv_;
  Eigen::Vector2d lo_, hi_;
};

// A quadratic |p - c|^2 in [lower, upper], at the points in `imposed`: a
// goal region kept in (upper = its radius squared, at the last point).
class SquaredDistanceConstraint final : public PathConstraint {
 public:
  SquaredDistanceConstraint(const PositionVars& pv, Eigen::Vector2d c, double lower,
                            double upper, std::vector<char> imposed)
      : pv_(pv), c_(std::move(c)), lower_(lower), upper_(upper), imposed_(std::move(imposed)) {}
  int num_rows() const override { return 1; }
  const std::vector<int>& variables() const override { return pv_.vars; }
  bool ImposedAt(int point, int) const override { return imposed_[point] != 0; }
  void Bounds(int, double* lower, double* upper) const override {
    *lower = lower_;
    *upper = upper_;
  }
  void Evaluate(int, const double* v, double* g) const override {
    *g = (pv_.Of(v) - c_).squaredNorm();
  }
  void Jacobian(int, const double* v, double* J) const override {
    pv_.Put(2.0 * (pv_.Of(v) - c_), J);
  }
  void WeightedHessian(int, const double*, const double* w, double* H) const override {
    H[0] = H[3] = 2.0 * w[0];
    H[1] = H[2] = 0.0;
  }

 private:
  const PositionVars& pv_;
  Eigen::Vector2d c_;
  double lower_, upper_;
  std::vector<char> imposed_;
};

// Positions at the collocation points of a guess (knots and midpoints, in
// point order).
std::vector<Eigen::Vector2d> PointPositions(const System& s, const CollocationGuess& g) {
  const int N = static_cast<int>(g.x.size()) - 1;
  std::vector<Eigen::Vector2d> out;
  for (int k = 0; k <= N; ++k) {
    out.push_back(s.Position(g.x[k]));
    if (k < N) {
      out.push_back(g.xm.empty() ? s.Position(0.5 * (g.x[k] + g.x[k + 1]))
                                 : s.Position(g.xm[k]));
    }
  }
  return out;
}

// The state at time `time` by linear interpolation between samples.
StateVector StateAt(const Trajectory& traj, double time) {
  if (time <= traj.t.front()) return traj.x.front();
  if (time >= traj.t.back()) return traj.x.back();
  const auto it = std::upper_bound(traj.t.begin(), traj.t.end(), time);
  const int i = static_cast<int>(it - traj.t.begin()) - 1;  // t[i] <= time < t[i + 1]
  const double h = traj.t[i + 1] - traj.t[i];
  const double s = h > 0 ? (time - traj.t[i]) / h : 0.0;
  return traj.x[i] + s * (traj.x[i + 1] - traj.x[i]);
}

}  // namespace

IpoptCollocationOptions TrajectoryRefinerOptions::DefaultIpoptOptions() {
  IpoptCollocationOptions o;
  o.max_iterations = 500;
  o.max_cpu_seconds = 10.0;
  o.tolerance = 1e-9;
  // The first round starts from a feasible (planned) trajectory: a smaller
  // barrier than Ipopt's 0.1 saves a third of its iterations (measured on
  // the shipped plans: 28 -> 18 on di_forest, 21 -> 15 on car_forest;
  // 1e-3 was no better and changed di_forest's local optimum).
  o.mu_init = 0.01;
  return o;
}

absl::Status TrajectoryRefinerOptions::Validate() const {
  auto bad = [](const std::string& what) {
    return absl::InvalidArgumentError(absl::StrCat("TrajectoryRefinerOptions: ", what));
  };
  if (!(interval_duration > 0) || !std::isfinite(interval_duration)) {
    return bad(absl::StrCat("interval_duration = ", interval_duration, " must be finite and > 0"));
  }
  if (intervals_per_edge < 0) return bad("intervals_per_edge must be >= 0");
  if (min_intervals < 2 || max_intervals < min_intervals || max_intervals > 10000) {
    return bad(absl::StrCat("need 2 <= min_intervals <= max_intervals <= 10000, got ",
                            min_intervals, ", ", max_intervals));
  }
  if (max_rounds < 1) return bad("max_rounds must be >= 1");
  if (!(round_tolerance >= 0)) return bad("round_tolerance must be >= 0");
  if (!(near_distance > 0)) return bad("near_distance must be > 0");
  if (!(state_bound_margin >= 0) || !std::isfinite(state_bound_margin)) {
    return bad("state_bound_margin must be finite and >= 0");
  }
  if (!(tf_min_factor > 0 && tf_min_factor <= 1)) return bad("tf_min_factor must be in (0, 1]");
  if (!(tf_max_factor >= 1) || !std::isfinite(tf_max_factor)) {
    return bad("tf_max_factor must be finite and >= 1");
  }
  return ipopt.Validate();
}

CollocationGuess ResampleTrajectory(const Trajectory& traj, int intervals) {
  KINOPLAN_CHECK(traj.size() >= 2 && intervals >= 1);
  const double t0 = traj.t.front(), T = traj.duration();
  const double h = T / intervals;
  CollocationGuess g;
  g.name = "initial";
  g.tf = T;
  for (int k = 0; k <= intervals; ++k) {
    const double t = k == intervals ? traj.t.back() : t0 + k * h;
    g.x.push_back(StateAt(traj, t));
    g.u.push_back(ControlAt(traj, t));
    if (k < intervals) g.xm.push_back(StateAt(traj, t0 + (k + 0.5) * h));
  }
  return g;
}

absl::StatusOr<std::unique_ptr<TrajectoryRefiner>> TrajectoryRefiner::Create(
    const System& system, RunningCost cost, TrajectoryRefinerOptions options) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  if (!system.has_second_derivatives()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "TrajectoryRefiner: ", system.name(), " has no second derivatives (System capability)"));
  }
  IpoptCollocationOptions o = options.ipopt;
  o.exact_hessian = true;
  o.max_sample_spacing = std::min(o.max_sample_spacing, 0.05);
  o.bound_tolerance = std::min(o.bound_tolerance, 1e-9);
  o.max_end_error = std::min(o.max_end_error, 1e-6);
  o.random_guesses = 0;
  options.ipopt = o;
  absl::StatusOr<std::unique_ptr<IpoptCollocation>> solver =
      IpoptCollocation::Create(system, cost, o);
  if (!solver.ok()) return solver.status();
  return std::unique_ptr<TrajectoryRefiner>(new TrajectoryRefiner(
      system, std::move(cost), std::move(options), *std::move(solver)));
}

TrajectoryRefiner::TrajectoryRefiner(const System& system, RunningCost cost,
                                     TrajectoryRefinerOptions options,
                                     std::unique_ptr<IpoptCollocation> solver)
    : system_(system),
      cost_(std::move(cost)),
      options_(std::move(options)),
      solver_(std::move(solver)) {}

TrajectoryRefiner::~TrajectoryRefiner() = default;

void TrajectoryRefiner::set_stop_request(std::function<bool()> stop) {
  solver_->set_stop_request(std::move(stop));
}

int TrajectoryRefiner::MeshIntervals(double duration, int edges) const {
  const double by_time = std::ceil(duration / options_.interval_duration);
  const double by_edges = static_cast<double>(options_.intervals_per_edge) * std::max(0, edges);
  const double n = std::max(by_time, by_edges);
  return static_cast<int>(std::clamp(std::isfinite(n) ? n : 0.0,
                                     static_cast<double>(options_.min_intervals),
                                     static_cast<double>(options_.max_intervals)));
}

absl::Status TrajectoryRefiner::ValidateInput(const RefinementProblem& p,
                                              const Trajectory& initial) const {
  const int n = system_.state_dim();
  if (p.start.size() != n || !p.start.allFinite()) {
    return Bad(absl::StrCat("problem.start must have ", n, " finite entries (has ",
                            p.start.size(), ")"));
  }
  if (absl::Status s = ValidateTrajectory(system_, initial); !s.ok()) {
    return Bad(absl::StrCat("initial trajectory: ", s.message()));
  }
  if (initial.size() < 2 || !(initial.duration() > 0)) {
    return Bad("initial trajectory: needs at least 2 samples and a positive duration");
  }
  const double gap = (initial.x[0] - p.start).cwiseAbs().maxCoeff();
  if (!(gap <= 1e-9)) {
    return Bad(absl::StrFormat(
        "initial trajectory: x[0] is not problem.start (max difference %.3g)", gap));
  }
  if (!p.workspace_min.allFinite() || !p.workspace_max.allFinite() ||
      !(p.workspace_min.array() < p.workspace_max.array()).all()) {
    return Bad("problem.workspace_min / workspace_max must be finite with min < max");
  }
  for (size_t i = 0; i < p.obstacles.size(); ++i) {
    const InflatedObstacle& o = p.obstacles[i];
    const bool ok = std::isfinite(o.radius) && o.radius >= 0 &&
                    (o.kind == InflatedObstacle::Kind::kDisc
                         ? o.center.allFinite()
                         : (o.lo.allFinite() && o.hi.allFinite() &&
                            (o.lo.array() <= o.hi.array()).all()));
    if (!ok) return Bad(absl::StrCat("problem.obstacles[", i, "] is not finite or malformed"));
  }
  if (p.goal_state.has_value()) {
    if (p.goal_state->size() != n || !p.goal_state->allFinite()) {
      return Bad(absl::StrCat("problem.goal_state must have ", n, " finite entries"));
    }
  } else if (!p.goal_position.allFinite() || !std::isfinite(p.goal_tolerance) ||
             p.goal_tolerance < 0) {
    return Bad("problem.goal_position must be finite and goal_tolerance finite and >= 0");
  }
  if (!std::isfinite(p.safety_margin) || p.safety_margin < 0) {
    return Bad(absl::StrCat("problem.safety_margin = ", p.safety_margin, " must be finite, >= 0"));
  }
  if (p.edges < 0) return Bad("problem.edges must be >= 0");
  if (p.intervals != 0 && (p.intervals < 2 || p.intervals > 10000)) {
    return Bad(absl::StrCat("problem.intervals = ", p.intervals, " must be 0 or in [2, 10000]"));
  }
  return absl::OkStatus();
}

absl::StatusOr<RefinementResult> TrajectoryRefiner::Refine(const RefinementProblem& p,
                                                           const Trajectory& initial) {
  if (absl::Status s = ValidateInput(p, initial); !s.ok()) return s;
  const double T0 = initial.duration();
  const int N = p.intervals > 0 ? p.intervals : MeshIntervals(T0, p.edges);
  const int num_points = 2 * N + 1;
  const PositionVars pv(system_);

  CollocationProblem cp;
  std::vector<std::unique_ptr<PathConstraint>> fixed;  // workspace and goal region
  const Eigen::Vector2d shrink = Eigen::Vector2d::Constant(p.safety_margin);
  fixed.push_back(std::make_unique<WorkspaceConstraint>(pv, p.workspace_min + shrink,
                                                        p.workspace_max - shrink));
  if (p.goal_state.has_value()) {
    cp = CollocationProblem::Full(system_, p.start, *p.goal_state);
  } else if (p.goal_tolerance == 0.0) {
    cp = CollocationProblem::Partial(system_, p.start, p.goal_position);
  } else {
    cp.initial_state = p.start;
    cp.terminal_state = StateVector::Zero(system_.state_dim());
    // The end position inside the goal disc, shrunk by what the re-integrated
    // end may differ from the collocation's (max_end_error is 1e-6 for a
    // fixed end; 1e-3 of the tolerance leaves three orders more).
    std::vector<char> last(num_points, 0);
    last.back() = 1;
    const double r = p.goal_tolerance * (1.0 - 1e-3);
    fixed.push_back(std::make_unique<SquaredDistanceConstraint>(pv, p.goal_position, -kInf,
                                                                r * r, std::move(last)));
  }
  cp.intervals = N;
  cp.tf_min = options_.tf_min_factor * T0;
  cp.tf_max = options_.tf_max_factor * T0;
  cp.state_bound_margin = options_.state_bound_margin;

  std::vector<const PathConstraint*> fixed_constraints;
  for (const auto& c : fixed) fixed_constraints.push_back(c.get());
  RefinementResult result;
  result.intervals = N;
  absl::StatusOr<Rounds> exact = RunRounds(p, fixed_constraints, initial,
                                           /*half_planes=*/options_.hold_homotopy, &cp, &result);
  if (!exact.ok()) return exact.status();
  std::optional<CollocationResult> best = std::move(exact->best);
  // The fallback (see "Obstacles" above).
  const double initial_cost = TrajectoryCost(cost_, initial);
  if (!options_.hold_homotopy && !p.obstacles.empty() &&
      (!best.has_value() || exact->tunnelled || best->cost > initial_cost)) {
    const std::string why = !best.has_value() ? result.message
                            : exact->tunnelled ? "it tunnels through an obstacle: " + exact->where
                                               : "the optimum costs more than the start";
    result.message.clear();
    absl::StatusOr<Rounds> held =
        RunRounds(p, fixed_constraints, initial, /*half_planes=*/true, &cp, &result);
    if (!held.ok()) return held.status();
    result.fallback = absl::StrCat("half-planes (signed distance: ", why, ")");
    if (held->best.has_value() && !held->tunnelled &&
        (!best.has_value() || exact->tunnelled || held->best->cost < best->cost)) {
      best = std::move(held->best);
    } else if (!best.has_value() || exact->tunnelled) {
      result.crosses = exact->tunnelled && held->tunnelled;
      best.reset();
      result.message = absl::StrCat(why, "; half-planes: ",
                                    held->tunnelled ? "tunnels too: " + held->where : result.message);
    }
  }
  if (best.has_value()) {
    result.converged = true;
    result.message.clear();
    result.trajectory = std::move(best->trajectory);
    result.cost = best->cost;
  }
  return result;
}

absl::StatusOr<TrajectoryRefiner::Rounds> TrajectoryRefiner::RunRounds(
    const RefinementProblem& p, const std::vector<const PathConstraint*>& fixed,
    const Trajectory& initial, bool half_planes, CollocationProblem* cp,
    RefinementResult* result) {
  const int N = cp->intervals, num_points = 2 * N + 1;
  const CollocationGuess start = ResampleTrajectory(initial, N);
  CollocationGuess guess = start;
  // near[i][j]: obstacle i is imposed at point j. It starts with the points
  // near it in the initial trajectory and grows with those near it in any
  // round's solution (a union: the constraint set only grows).
  std::vector<std::vector<char>> near(p.obstacles.size(), std::vector<char>(num_points, 0));
  const auto add_near = [&](const std::vector<Eigen::Vector2d>& where) {
    for (size_t i = 0; i < p.obstacles.size(); ++i) {
      for (int j = 0; j < num_points; ++j) {
        if (p.obstacles[i].SignedDistance(where[j]).value < options_.near_distance) {
          near[i][j] = 1;
        }
      }
    }
  };
  add_near(PointPositions(system_, start));
  Rounds out;
  double previous_cost = std::numeric_limits<double>::infinity();
  for (int round = 0; round < options_.max_rounds; ++round) {
    // Each obstacle's clearance (steering/obstacle_clearance.h) at its
    // points, boxes linearised at the current positions with half_planes.
    const std::vector<Eigen::Vector2d> where = PointPositions(system_, guess);
    std::vector<std::unique_ptr<ObstacleClearance>> obstacles;
    for (size_t i = 0; i < p.obstacles.size(); ++i) {
      const InflatedObstacle& o = p.obstacles[i];
      if (std::find(near[i].begin(), near[i].end(), 1) == near[i].end()) continue;
      obstacles.push_back(std::make_unique<ObstacleClearance>(
          system_, o, p.safety_margin, N, options_.chord_margin, near[i]));
      if (half_planes && o.kind == InflatedObstacle::Kind::kRoundedBox) {
        obstacles.back()->LinearizeAt(where);
      }
    }
    cp->path_constraints = fixed;
    for (const auto& c : obstacles) cp->path_constraints.push_back(c.get());
    absl::StatusOr<CollocationResult> r = solver_->SolveFrom(*cp, {guess});
    if (!r.ok()) return r.status();
    ++result->rounds;
    for (const CollocationAttempt& a : r->attempts) result->iterations += a.iterations;
    if (!r->ok()) {
      result->message = absl::StrCat(half_planes ? "half-planes, " : "", "round ", round + 1,
                                     ": ", CollocationStatusName(r->status),
                                     r->message.empty() ? "" : ": ", r->message);
      break;
    }
    const double change = std::abs(r->cost - previous_cost) / std::max(1.0, std::abs(r->cost));
    previous_cost = r->cost;
    // Tunnelling: two neighbouring points on either side of an obstacle
    // (the points' margins hold, the path between them goes through it).
    // Violated: a point closer than half the margin to an obstacle not
    // imposed there.
    const std::vector<Eigen::Vector2d> now = PointPositions(system_, r->knots);
    bool violated = false, tunnelled = false;
    for (size_t i = 0; i < p.obstacles.size(); ++i) {
      const InflatedObstacle& o = p.obstacles[i];
      for (int j = 0; j < num_points; ++j) {
        violated |= !near[i][j] && o.SignedDistance(now[j]).value < 0.5 * p.safety_margin;
        if (!tunnelled && j + 1 < num_points && o.Tunnels(now[j], now[j + 1])) {
          tunnelled = true;
          out.where = absl::StrFormat(
              "points %d and %d, (%.3f, %.3f) -> (%.3f, %.3f), pass through obstacle %d", j, j + 1,
              now[j].x(), now[j].y(), now[j + 1].x(), now[j + 1].y(), static_cast<int>(i));
        }
      }
    }
    add_near(now);
    out.tunnelled = tunnelled;
    out.best.reset();
    // A violation first: points inside an obstacle not imposed on them also
    // make their segments look like tunnels.
    if (violated) {  // again from the (collision-free) start, with more constraints
      guess = start;
      out.tunnelled = false;
      result->message =
          absl::StrCat("after ", round + 1, " rounds a point is near an obstacle not imposed there");
      continue;
    }
    if (tunnelled) {
      out.best = *std::move(r);
      break;
    }
    result->message.clear();
    guess = r->knots;
    out.best = *std::move(r);
    // With half-planes (a linearisation) until the cost settles.
    if (!half_planes || change <= options_.round_tolerance) break;
  }
  return out;
}

}  // namespace kinoplan
