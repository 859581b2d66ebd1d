#include "tools/ompl_log.h"

#include <cctype>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "base/check.h"

namespace kinoplan {
namespace {

std::string Num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return absl::StrFormat("%.17g", v);
}

bool HasWhitespace(const std::string& s) {
  for (unsigned char c : s) {
    if (std::isspace(c)) return true;
  }
  return false;
}

}  // namespace

std::string OmplLogName(const std::string& name) {
  std::string out = name;
  for (char& c : out) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
  }
  return out;
}

std::string OmplBenchmarkLog(const OmplLogExperiment& e) {
  KINOPLAN_CHECK(!HasWhitespace(e.name) && !e.name.empty()) << e.name;
  std::string out;
  absl::StrAppend(&out, "kinoplan version ", e.version.empty() ? "0" : e.version, "\n");
  absl::StrAppend(&out, "Experiment ", e.name, "\n");
  absl::StrAppend(&out, "0 experiment properties\n");
  absl::StrAppend(&out, "Running on ", e.host.empty() ? "UNKNOWN" : e.host, "\n");
  absl::StrAppend(&out, "Starting at ", e.date, "\n");
  absl::StrAppend(&out, "<<<|\n", e.setup.empty() ? "kinoplan compare\n" : e.setup, "|>>>\n");
  absl::StrAppend(&out, e.seed, " is the random seed\n");
  absl::StrAppend(&out, Num(e.time_limit_s), " seconds per run\n");
  absl::StrAppend(&out, Num(e.memory_limit_mb), " MB per run\n");
  absl::StrAppend(&out, e.runs_per_planner, " runs per planner\n");
  absl::StrAppend(&out, Num(e.total_time_s), " seconds spent to collect the data\n");
  absl::StrAppend(&out, "1 enum type\n");
  absl::StrAppend(&out,
                  "status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|"
                  "Timeout|Approximate solution|Exact solution|Crash|Abort\n");
  absl::StrAppend(&out, e.planners.size(), " planners\n");
  for (const OmplLogPlanner& p : e.planners) {
    absl::StrAppend(&out, OmplLogName(p.name), "\n");
    absl::StrAppend(&out, p.common.size(), " common properties\n");
    for (const auto& [k, v] : p.common) {
      KINOPLAN_CHECK(!HasWhitespace(k) && !HasWhitespace(v) && !k.empty() && !v.empty())
          << k << " = " << v;
      absl::StrAppend(&out, k, " = ", v, "\n");
    }
    absl::StrAppend(&out, "6 properties for each run\n", "time REAL\n", "solved BOOLEAN\n",
                    "status ENUM\n", "best cost REAL\n", "correct solution BOOLEAN\n",
                    "iterations INTEGER\n");
    absl::StrAppend(&out, p.runs.size(), " runs\n");
    for (const OmplLogRun& r : p.runs) {
      absl::StrAppend(&out, Num(r.time_s), "; ", r.solved ? 1 : 0, "; ", r.status, "; ",
                      Num(r.solved ? r.best_cost : INFINITY), "; ",
                      r.solved ? (r.correct ? "1" : "0") : "", "; ", r.iterations, "; \n");
    }
    if (p.anytime) {
      absl::StrAppend(&out, "3 progress properties for each run\n", "time REAL\n",
                      "iterations INTEGER\n", "best cost REAL\n");
      absl::StrAppend(&out, p.runs.size(), " runs\n");
      for (const OmplLogRun& r : p.runs) {
        KINOPLAN_CHECK(!r.progress.empty()) << p.name << ": a run without progress samples";
        for (const OmplLogProgress& g : r.progress) {
          absl::StrAppend(&out, Num(g.time_s), ",", g.iterations, ",", Num(g.best_cost), ",;");
        }
        absl::StrAppend(&out, "\n");
      }
    }
    absl::StrAppend(&out, ".\n");
  }
  return out;
}

}  // namespace kinoplan
