// steer: the optimal free-final-time steering between two states, as one
// JSON line.
//
//   bazel run //tools:steer -- --system=double_integrator_2d --mode=full
//       --from=0,0,1,0 --to=3,4,0,0 [--control_weight=1,1] [--time_weight=1]
//   {"cost":...,"tf":...,"final_state":[px,py,vx,vy]}
//
//   --mode=pff --to=px,py      final velocity free (PFF); final_state is the
//                              end state the controller chose.
//
// cost is the integral of time_weight + u'Ru (R = diag(control_weight)) along
// the optimal trajectory, tf its arrival time (0 when already there).
// Exit codes: 0 success; 2 bad arguments (unknown system, mode or flag, wrong
// number of components, non-numbers, NaN/inf, non-positive weights,
// positional arguments), message on stderr; 3 no solution.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "absl/strings/string_view.h"
#include "dynamics/double_integrator.h"
#include "dynamics/running_cost.h"
#include "nlohmann/json.hpp"
#include "steering/double_integrator_steering.h"
#include "steering/steering.h"
#include "tools/cli.h"
#include "tools/flag_values.h"

// Strings throughout, parsed here, so that every bad value exits 2.
ABSL_FLAG(std::string, system, "", "system to steer; only double_integrator_2d");
ABSL_FLAG(std::string, mode, "", "full (fixed final state) or pff (final velocity free)");
ABSL_FLAG(std::string, from, "", "start state px,py,vx,vy");
ABSL_FLAG(std::string, to, "", "target: px,py,vx,vy (full) or px,py (pff)");
ABSL_FLAG(std::string, control_weight, "1,1", "diag(R): r1,r2, each > 0");
ABSL_FLAG(std::string, time_weight, "1", "w_t > 0, the cost per second");

namespace kinoplan {
namespace {

struct Request {
  bool full = true;
  StateVector from;
  std::vector<double> to;
  RunningCost cost;
};

absl::StatusOr<Request> ParseRequest() {
  Request req;
  const std::string system = absl::GetFlag(FLAGS_system);
  if (system != DoubleIntegrator2D::Name()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--system: unknown system '", system, "' (supported: ", DoubleIntegrator2D::Name(), ")"));
  }
  const std::string mode = absl::GetFlag(FLAGS_mode);
  if (mode != "full" && mode != "pff") {
    return absl::InvalidArgumentError(
        absl::StrCat("--mode: must be full or pff, got '", mode, "'"));
  }
  req.full = mode == "full";
  absl::StatusOr<std::vector<double>> from =
      ParseNumberList("from", absl::GetFlag(FLAGS_from), {4});
  if (!from.ok()) return from.status();
  req.from = Eigen::Map<const Eigen::Vector4d>(from->data());
  absl::StatusOr<std::vector<double>> to =
      ParseNumberList("to", absl::GetFlag(FLAGS_to), {req.full ? size_t{4} : size_t{2}});
  if (!to.ok()) return to.status();
  req.to = *to;
  absl::StatusOr<std::vector<double>> r =
      ParseNumberList("control_weight", absl::GetFlag(FLAGS_control_weight), {2});
  if (!r.ok()) return r.status();
  absl::StatusOr<std::vector<double>> w =
      ParseNumberList("time_weight", absl::GetFlag(FLAGS_time_weight), {1});
  if (!w.ok()) return w.status();
  for (int i = 0; i < 2; ++i) {
    if (!((*r)[i] > 0.0)) {
      return absl::InvalidArgumentError(
          absl::StrCat("--control_weight: entry ", i + 1, " must be > 0, got ", (*r)[i]));
    }
  }
  if (!((*w)[0] > 0.0)) {
    // w_t = 0 is a valid running cost but has no optimal arrival time.
    return absl::InvalidArgumentError(absl::StrCat(
        "--time_weight: must be > 0 (with 0 there is no optimal final time), got ", (*w)[0]));
  }
  req.cost.time_weight = (*w)[0];
  req.cost.control_weight = Eigen::Map<const Eigen::Vector2d>(r->data());
  return req;
}

int Run(int argc, char** argv) {
  ToolSpec spec;
  spec.usage =
      "steer --system=double_integrator_2d --mode=full|pff --from=px,py,vx,vy "
      "--to=px,py[,vx,vy] [--control_weight=r1,r2] [--time_weight=w]";
  spec.required = {"system", "mode", "from", "to"};
  InitTool(argc, argv, spec);
  absl::StatusOr<Request> req = ParseRequest();
  if (!req.ok()) {
    return BadInput(req.status().message());
  }
  const DoubleIntegrator2D di;
  DoubleIntegrator2DSteering steer(di, req->cost);
  Edge edge;
  bool ok = false;
  if (req->full) {
    const StateVector to = Eigen::Map<const Eigen::Vector4d>(req->to.data());
    ok = steer.SteerFull(req->from, to, &edge);
  } else {
    ok = steer.SteerPartial(req->from, Eigen::Vector2d(req->to[0], req->to[1]), &edge);
  }
  if (!ok || !std::isfinite(edge.cost)) {
    return NoSolution("the steering found no trajectory");
  }
  nlohmann::ordered_json out;
  out["cost"] = edge.cost;
  out["tf"] = edge.duration;
  out["final_state"] = std::vector<double>(edge.end_state.data(),
                                           edge.end_state.data() + edge.end_state.size());
  std::cout << out.dump() << std::endl;
  return 0;
}

}  // namespace
}  // namespace kinoplan

int main(int argc, char** argv) { return kinoplan::Run(argc, argv); }
