#include "planning/connection_radius.h"

#include <algorithm>

#include "planning/sampler.h"

namespace kinoplan {

ConnectionRadiusRule::ConnectionRadiusRule(const CollisionChecker& workspace, double fixed,
                                           double eta, double cap, int free_area_draws,
                                           std::optional<double> free_area)
    : fixed_(fixed), eta_(eta) {
  KINOPLAN_CHECK(fixed >= 0 && std::isfinite(fixed) && eta > 0 && cap > 0) << fixed << " " << cap;
  const Eigen::Vector2d extent = workspace.workspace_max() - workspace.workspace_min();
  const double diagonal = extent.norm();
  KINOPLAN_CHECK(diagonal > 0 && std::isfinite(diagonal)) << diagonal;
  cap_ = std::min(cap, diagonal);
  if (fixed == 0.0) {
    free_measure_ = FreeMeasureForRadius(
        free_area ? *free_area : EstimateFreeArea(workspace, free_area_draws), extent.prod(),
        free_area_draws);
  }
}

double ConnectionRadiusRule::Radius(int n) const {
  if (fixed_ > 0) return std::min(fixed_, cap_);
  return std::min(cap_, FmtConnectionRadius(2, std::max(n, 2), free_measure_, eta_));
}

}  // namespace kinoplan
