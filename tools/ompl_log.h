// compare's runs in the log format of OMPL's ompl::tools::Benchmark (the
// text ompl_benchmark_statistics.py turns into the SQLite database Planner
// Arena reads; grammar: OMPL's "The benchmark logfile format", doc/markdown/
// benchmark.md).
//
//   OmplLogExperiment e;
//   e.name = "di_forest";  e.time_limit_s = 10;  e.runs_per_planner = 5;  ...
//   OmplLogPlanner& p = e.planners.emplace_back();
//   p.name = "ompl_sst";  p.anytime = true;
//   p.runs.push_back({/*time_s=*/10.0, /*solved=*/true, ...});
//   std::string text = OmplBenchmarkLog(e);   // write it to FILE
//
// What is written (one experiment = one scenario, one run = one seed):
//  - the preamble: "kinoplan version V", "Experiment NAME", "0 experiment
//    properties", "Running on HOST", "Starting at DATE", the setup as a
//    <<<| ... |>>> block, the seed of the first run, the time limit, the
//    memory limit (MB), the runs per planner, the total time, and the one
//    enum OMPL's Benchmark declares, "status" (ompl::base::PlannerStatus
//    0-8, value 8 named "Abort"; OMPL 1.5.2's own asString() gives
//    "Unknown status" for it);
//  - per planner: its name (characters outside [A-Za-z0-9_] become '_',
//    e.g. fmt_pff+refine -> fmt_pff_refine), its common properties
//    ("name = value", no whitespace in either), the run properties
//    "time REAL" (the run's planning time, s), "solved BOOLEAN", "status
//    ENUM" (6 Exact solution, 4 Timeout, 8 Abort = no solution),
//    "best cost REAL" (the final cost; "inf" when unsolved), "correct
//    solution BOOLEAN" (passed planning/solution_check.h; empty when
//    unsolved) and "iterations INTEGER"; then, for an anytime planner, the
//    progress table "time REAL", "iterations INTEGER", "best cost REAL" with
//    one sample per improvement of the run's anytime log and a last sample
//    at the run's end (so every run has one, "inf" before a solution; the
//    caller provides them, checked); a planner ends with ".".
// Numbers are written with %.17g (round-trip), inf as "inf".
#ifndef KINOPLAN_TOOLS_OMPL_LOG_H_
#define KINOPLAN_TOOLS_OMPL_LOG_H_

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace kinoplan {

// ompl::base::PlannerStatus values used here.
inline constexpr int kOmplStatusTimeout = 4;
inline constexpr int kOmplStatusExactSolution = 6;
inline constexpr int kOmplStatusAbort = 8;

struct OmplLogProgress {
  double time_s = 0.0;
  int64_t iterations = 0;
  double best_cost = 0.0;
};

struct OmplLogRun {
  double time_s = 0.0;
  bool solved = false;
  int status = kOmplStatusAbort;
  double best_cost = 0.0;  // +inf when unsolved
  bool correct = false;    // the independent check passed (written only when solved)
  int64_t iterations = 0;
  std::vector<OmplLogProgress> progress;  // anytime planners
};

struct OmplLogPlanner {
  std::string name;
  std::vector<std::pair<std::string, std::string>> common;  // no whitespace
  bool anytime = false;  // write the progress table
  std::vector<OmplLogRun> runs;
};

struct OmplLogExperiment {
  std::string version;  // kinoplan's
  std::string name;     // the scenario's
  std::string host;
  std::string date;
  std::string setup;    // lines, each ending in '\n'
  uint64_t seed = 1;
  double time_limit_s = 0.0;
  double memory_limit_mb = 0.0;
  int runs_per_planner = 0;
  double total_time_s = 0.0;
  std::vector<OmplLogPlanner> planners;
};

// `name` with every character outside [A-Za-z0-9_] replaced by '_'.
std::string OmplLogName(const std::string& name);

std::string OmplBenchmarkLog(const OmplLogExperiment& experiment);

}  // namespace kinoplan

#endif  // KINOPLAN_TOOLS_OMPL_LOG_H_
