#include "steering/obstacle_clearance.h"

#include <cmath>
#include <limits>
#include <utility>

#include "base/check.h"

namespace kinoplan {

namespace {
using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxPathVariables, 1>;
using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                          kMaxPathVariables, kMaxPathVariables>;
}  // namespace

// g = d(p) - M(F, tf) over v = (x, u, tf), with F = |f_p(x, u)|^2 and
// M = S - r, S = sqrt(a + w), a = (r + m)^2, w = F T, T = tf^2 / (16 N^2).
struct ObstacleClearance::Terms {
  double g = 0.0;
  Vec grad;  // dg/dv
  Mat hess;  // d2g/dv2 (when asked)
};

ObstacleClearance::ObstacleClearance(const System& system, const InflatedObstacle& obstacle,
                                     double margin, int intervals, bool chord_margin,
                                     std::vector<char> imposed)
    : system_(system),
      obstacle_(obstacle),
      margin_(margin),
      intervals_(intervals),
      chord_(chord_margin),
      imposed_(std::move(imposed)) {
  KINOPLAN_CHECK(intervals_ >= 1 && margin_ >= 0 &&
                 static_cast<int>(imposed_.size()) == 2 * intervals_ + 1);
  KINOPLAN_CHECK(!chord_ || system_.has_second_derivatives())
      << system_.name() << ": the chord margin needs second derivatives";
  const int P = system_.state_dim() + system_.control_dim();
  KINOPLAN_CHECK(P + 1 <= kMaxPathVariables);
  for (int i = 0; i <= P; ++i) vars_.push_back(i);
}

void ObstacleClearance::Bounds(int, double* lower, double* upper) const {
  *lower = 0.0;
  *upper = std::numeric_limits<double>::infinity();
}

double ObstacleClearance::Margin(double speed, double tf) const {
  if (!chord_) return margin_;
  const double r = obstacle_.radius, a = (r + margin_) * (r + margin_);
  const double s = speed * tf / (2.0 * intervals_);
  return std::sqrt(a + 0.25 * s * s) - r;
}

void ObstacleClearance::LinearizeAt(const std::vector<Eigen::Vector2d>& where) {
  KINOPLAN_CHECK(where.size() == imposed_.size());
  at_ = where;
  linear_.assign(where.size(), DistanceDerivatives{});
  for (size_t j = 0; j < where.size(); ++j) {
    if (imposed_[j]) linear_[j] = obstacle_.SignedDistance(where[j]);
  }
}

ObstacleClearance::Terms ObstacleClearance::Compute(int point, const double* v,
                                                    bool second) const {
  const int n = system_.state_dim(), m = system_.control_dim(), P = n + m;
  const std::array<int, 2>& pi = system_.position_indices();
  const StateVector x = Eigen::Map<const Eigen::VectorXd>(v, n);
  const ControlVector u = Eigen::Map<const Eigen::VectorXd>(v + n, m);
  const double tf = v[P];
  Terms t;
  const Eigen::Vector2d p(x[pi[0]], x[pi[1]]);
  DistanceDerivatives d;
  if (linear_.empty()) {
    d = obstacle_.SignedDistance(p);
  } else {
    d = linear_[point];
    d.value += d.gradient.dot(p - at_[point]);
    d.hessian.setZero();
  }
  // g = d(p) - M(v), each with its derivatives over v. (A disc as |p -
  // c|^2 >= (R + M)^2, the same set, was measured slower: di_walls 26
  // instead of 20 Ipopt iterations, car_walls 21 instead of 18; di_forest
  // 17 instead of 27.)
  Terms M;
  M.g = margin_;
  M.grad.setZero(P + 1);
  if (second) M.hess.setZero(P + 1, P + 1);
  if (chord_) ChordMarginTerms(x, u, tf, second, &M);
  t.g = d.value - M.g;
  t.grad = -M.grad;
  if (second) t.hess = -M.hess;
  for (int a = 0; a < 2; ++a) {
    t.grad[pi[a]] += d.gradient[a];
    for (int b = 0; b < 2 && second; ++b) t.hess(pi[a], pi[b]) += d.hessian(a, b);
  }
  return t;
}

// M = S - r, S = sqrt(a + w), a = (r + m)^2, w = F T, F = |f_p(x, u)|^2,
// T = tf^2 / (16 N^2), and its derivatives over v = (x, u, tf).
void ObstacleClearance::ChordMarginTerms(const StateVector& x, const ControlVector& u,
                                         double tf, bool second, Terms* M) const {
  const int n = system_.state_dim(), m = system_.control_dim(), P = n + m;
  const std::array<int, 2>& pi = system_.position_indices();
  const StateVector f = system_.Derivative(x, u);
  StateJacobian A;
  ControlJacobian B;
  system_.Jacobians(x, u, &A, &B);
  Eigen::Matrix<double, 2, Eigen::Dynamic, Eigen::ColMajor, 2, kMaxPointDim> Jp(2, P);
  Eigen::Vector2d fp;
  for (int a = 0; a < 2; ++a) {
    fp[a] = f[pi[a]];
    Jp.block(a, 0, 1, n) = A.row(pi[a]);
    Jp.block(a, n, 1, m) = B.row(pi[a]);
  }
  const double F = fp.squaredNorm();
  const double N2 = static_cast<double>(intervals_) * intervals_;
  const double T = tf * tf / (16.0 * N2), dT = tf / (8.0 * N2), d2T = 1.0 / (8.0 * N2);
  const double r = obstacle_.radius, a0 = (r + margin_) * (r + margin_);
  const double S = std::sqrt(a0 + F * T);
  M->g = S - r;
  const Vec dF = 2.0 * (Jp.transpose() * fp);
  Vec dw(P + 1);
  dw.head(P) = T * dF;
  dw[P] = F * dT;
  M->grad = dw / (2.0 * S);
  if (!second) return;
  // d2F = 2 Jp' Jp + 2 sum_a fp_a d2 f_pa, the latter the system's weighted
  // Hessian with weights fp on the position rows.
  StateVector mu = StateVector::Zero(n);
  mu[pi[0]] = fp[0];
  mu[pi[1]] = fp[1];
  PointHessian W;
  system_.WeightedHessian(x, u, mu, &W);
  Mat d2w = Mat::Zero(P + 1, P + 1);
  d2w.topLeftCorner(P, P) = T * 2.0 * (Jp.transpose() * Jp + W);
  d2w.block(0, P, P, 1) = dT * dF;
  d2w.block(P, 0, 1, P) = dT * dF.transpose();
  d2w(P, P) = F * d2T;
  // d2M = d2w / (2S) - dw dw' / (4 S^3).
  M->hess = d2w / (2.0 * S) - dw * dw.transpose() / (4.0 * S * S * S);
}

void ObstacleClearance::Evaluate(int point, const double* v, double* g) const {
  *g = Compute(point, v, false).g;
}

void ObstacleClearance::Jacobian(int point, const double* v, double* jacobian) const {
  const Terms t = Compute(point, v, false);
  for (int i = 0; i < t.grad.size(); ++i) jacobian[i] = t.grad[i];
}

void ObstacleClearance::WeightedHessian(int point, const double* v, const double* w,
                                        double* hessian) const {
  const Terms t = Compute(point, v, true);
  const int V = static_cast<int>(t.grad.size());
  for (int a = 0; a < V; ++a)
    for (int b = 0; b < V; ++b) hessian[a * V + b] = w[0] * t.hess(a, b);
}

}  // namespace kinoplan
