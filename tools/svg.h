// SVG pictures of plans and of planner comparisons (plain text, no deps).
//
//   std::string svg = PlanSvg(scenario, *system, result);          // plan.svg
//   std::string cmp = CompareSvg("di_forest", curves);             // compare.svg
//
// PlanSvg draws like the paper's figures: the workspace, the obstacles as
// given (un-inflated), the samples, every tree edge as the polyline of its
// trajectory samples (the curves they are, not straight lines), the start,
// the goal disc (goal tolerance), and the solution in a strong colour (red;
// a refined solution in blue over the planner's dashed red one).
// CompareSvg: median cost against planning time per planner on a log time
// axis, with the inter-quartile band, legend and axis labels.
#ifndef KINOPLAN_TOOLS_SVG_H_
#define KINOPLAN_TOOLS_SVG_H_

#include <string>
#include <vector>

#include "collision/scenario.h"
#include "dynamics/system.h"
#include "planning/planner.h"

namespace kinoplan {

// `refined` (optional): the refined solution (planning/refine.h), drawn in
// blue over the planner's (then thinner, dashed).
std::string PlanSvg(const Scenario& scenario, const System& system, const PlannerResult& result,
                    const std::string& title, const Trajectory* refined = nullptr);

// One planner's curve: points in increasing time.
struct CompareCurve {
  std::string planner;
  std::vector<double> time_s;  // > 0 (log axis)
  std::vector<double> median, q25, q75;
};

std::string CompareSvg(const std::string& title, const std::vector<CompareCurve>& curves);

}  // namespace kinoplan

#endif  // KINOPLAN_TOOLS_SVG_H_
