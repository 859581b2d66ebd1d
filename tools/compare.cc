// //tools:compare — cost against planning time for several planners.
//
//   compare --scenario=FILE [--planners=NAME,...] --seeds=K --out=DIR
//           [--samples_list=250,500,1000,2000,4000] [--rrt_iterations=4000]
//
// --planners: names of planning/planner_registry.h (default: all of them).
// Sweeps planning effort: a planner that is not anytime (the FMT* family)
// runs once per seed and sample count; an anytime one (Kino-RRT*) runs once
// per seed for --rrt_iterations and contributes its anytime log.
// Writes DIR/compare.csv (planner, seed, samples, time_s, cost; cost empty
// when unsolved; for Kino-RRT* `samples` is the iteration of the
// improvement), DIR/compare.svg, and DIR/ratios.csv. Every solution passes
// the independent CheckSolution (a failure exits 1).
//
// Curves: for an FMT* variant, one point per sample count: median time and
// median cost over the seeds (unsolved = +inf; the median is shown when more
// than half the seeds solved), band = inter-quartile range of the cost.
// For Kino-RRT* and for the ratio table, a planner's cost AT TIME t for one
// seed is the cost of the best solution available by t: FMT*: the run with
// the largest sample count that finished by t; Kino-RRT*: its best solution
// logged by t. The median over seeds of that is compared, at each FMT*PFF
// point's median time, with FMT*PFF's median cost there (ratios.csv:
// other / FMT*PFF; > 1 means FMT*PFF is cheaper).
// Exit codes: 0 done, 2 bad input, 1 a solution failed the check.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "base/atomic_file.h"
#include "collision/scenario.h"
#include "planning/planner_registry.h"
#include "planning/solution_check.h"
#include "tools/flag_check.h"
#include "tools/plan_lib.h"
#include "tools/svg.h"

ABSL_FLAG(std::string, scenario, "", "scenario file");
ABSL_FLAG(std::string, planners, absl::StrJoin(kinoplan::PlannerNames(), ","),
          "comma-separated planners");
ABSL_FLAG(int, seeds, 10, "seeds 1..K");
ABSL_FLAG(std::string, samples_list, "250,500,1000,2000,4000", "FMT* sample counts");
ABSL_FLAG(int, rrt_iterations, 4000, "Kino-RRT* iterations per seed");
ABSL_FLAG(double, radius, 0.0, "connection radius for all planners (0 = the default rule)");
ABSL_FLAG(std::string, model_dir, "", "learned steering models (systems that need them)");
ABSL_FLAG(std::string, out, "", "output directory");

namespace kinoplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The planner the others are compared with (ratios.csv): the paper's.
constexpr char kReference[] = "fmt_pff";

int Bad(const std::string& m) {
  std::cerr << "error: " << m << "\n";
  return 2;
}

// Quantile q of values (inf allowed), nearest-rank on the sorted values with
// linear interpolation; inf if it falls on an inf.
double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return kInf;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos)), hi = static_cast<size_t>(std::ceil(pos));
  if (!std::isfinite(v[hi])) return kInf;
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

struct Run {
  int seed;
  int samples;
  double time_s;
  double cost;  // inf: unsolved
};

// Cost available by time t for one seed of a planner (header comment).
double CostAt(const std::vector<Run>& runs, bool anytime, int seed, double t) {
  double best = kInf;
  int best_n = -1;
  for (const Run& r : runs) {
    if (r.seed != seed || r.time_s > t) continue;
    if (anytime) {
      best = std::min(best, r.cost);
    } else if (r.samples > best_n) {
      best_n = r.samples;
      best = r.cost;
    }
  }
  return best;
}

double MedianAt(const std::vector<Run>& runs, bool anytime, int seeds, double t) {
  std::vector<double> v;
  for (int s = 1; s <= seeds; ++s) v.push_back(CostAt(runs, anytime, s, t));
  return Quantile(v, 0.5);
}

}  // namespace

int CompareMain(int argc, char** argv) {
  absl::SetProgramUsageMessage(
      absl::StrCat("compare --scenario=FILE --planners=", absl::StrJoin(PlannerNames(), ","),
                   " --seeds=K --out=DIR"));
  CheckFlagsOrExit2(argc, argv);
  absl::ParseCommandLine(argc, argv);
  const std::string scenario_path = ResolveUserPath(absl::GetFlag(FLAGS_scenario));
  const std::string out = ResolveUserPath(absl::GetFlag(FLAGS_out));
  if (scenario_path.empty()) return Bad("--scenario is required");
  if (out.empty()) return Bad("--out is required");
  const int seeds = absl::GetFlag(FLAGS_seeds);
  if (seeds < 1) return Bad(absl::StrCat("--seeds: must be >= 1, got ", seeds));
  const int rrt_iterations = absl::GetFlag(FLAGS_rrt_iterations);
  if (rrt_iterations < 1) return Bad("--rrt_iterations: must be >= 1");
  std::vector<int> sample_counts;
  for (absl::string_view s : absl::StrSplit(absl::GetFlag(FLAGS_samples_list), ',')) {
    int n;
    if (!absl::SimpleAtoi(s, &n) || n < 1) {
      return Bad(absl::StrCat("--samples_list: \"", s, "\" is not a positive integer"));
    }
    sample_counts.push_back(n);
  }
  std::sort(sample_counts.begin(), sample_counts.end());
  std::vector<std::string> planners = absl::StrSplit(absl::GetFlag(FLAGS_planners), ',');
  for (const std::string& p : planners) {
    PlanRequest r;
    r.planner = p;
    if (absl::Status s = r.Validate(); !s.ok()) {
      return Bad(absl::StrCat("--planners: ", s.message()));
    }
  }
  absl::StatusOr<Scenario> scenario = LoadScenario(scenario_path);
  if (!scenario.ok()) return Bad(std::string(scenario.status().message()));
  absl::StatusOr<std::unique_ptr<PlanningSetup>> setup =
      MakeToolSetup(*scenario, absl::GetFlag(FLAGS_model_dir));
  if (!setup.ok()) return Bad(std::string(setup.status().message()));

  std::map<std::string, std::vector<Run>> runs;
  std::string csv = "planner,seed,samples,time_s,cost\n";
  for (const std::string& planner : planners) {
    const bool anytime = FindPlanner(planner)->anytime;
    for (int seed = 1; seed <= seeds; ++seed) {
      const std::vector<int> counts = anytime ? std::vector<int>{rrt_iterations} : sample_counts;
      for (int n : counts) {
        PlanRequest req;
        req.planner = planner;
        req.config.samples = n;
        req.config.seed = seed;
        req.config.radius = absl::GetFlag(FLAGS_radius);
        absl::StatusOr<std::unique_ptr<Planner>> p = MakePlanner(req);
        if (!p.ok()) return Bad(std::string(p.status().message()));
        const PlannerResult r = (*p)->Solve((*setup)->problem(), req.MakeTermination());
        if (r.status == PlannerStatus::kInvalidInput) return Bad(r.message);
        if (r.solved()) {
          const absl::Status check =
              CheckSolution((*setup)->problem(), (*setup)->exact_checker(), r.solution, r.cost);
          if (!check.ok()) {
            std::cerr << "BUG: " << planner << " seed " << seed << " n " << n << ": "
                      << check.message() << "\n";
            return 1;
          }
        }
        if (anytime) {
          for (const AnytimeEntry& e : r.anytime) {
            runs[planner].push_back({seed, static_cast<int>(e.iteration), e.time_s, e.cost});
            absl::StrAppendFormat(&csv, "%s,%d,%d,%.6f,%.9g\n", planner, seed, e.iteration,
                                  e.time_s, e.cost);
          }
          if (r.anytime.empty()) {
            absl::StrAppendFormat(&csv, "%s,%d,%d,%.6f,\n", planner, seed, n, r.stats.total_s);
          }
        } else {
          runs[planner].push_back({seed, n, r.stats.total_s, r.solved() ? r.cost : kInf});
          if (r.solved()) {
            absl::StrAppendFormat(&csv, "%s,%d,%d,%.6f,%.9g\n", planner, seed, n,
                                  r.stats.total_s, r.cost);
          } else {
            absl::StrAppendFormat(&csv, "%s,%d,%d,%.6f,\n", planner, seed, n, r.stats.total_s);
          }
        }
        std::fprintf(stderr, "%s seed %d n %d: %s cost %.5g in %.4f s\n", planner.c_str(), seed,
                     n, PlannerStatusName(r.status), r.cost, r.stats.total_s);
      }
    }
  }

  // Curves.
  std::vector<CompareCurve> curves;
  std::map<std::string, std::vector<std::pair<double, double>>> fmt_points;  // (time, cost)
  double t_lo = kInf, t_hi = 0;
  for (const auto& [planner, rs] : runs) {
    for (const Run& r : rs) {
      t_lo = std::min(t_lo, r.time_s);
      t_hi = std::max(t_hi, r.time_s);
    }
  }
  for (const std::string& planner : planners) {
    const std::vector<Run>& rs = runs[planner];
    CompareCurve c;
    c.planner = planner;
    if (FindPlanner(planner)->anytime) {
      double first = kInf, last = 0;
      for (const Run& r : rs) {
        first = std::min(first, r.time_s);
        last = std::max(last, r.time_s);
      }
      if (!rs.empty()) {
        for (int k = 0; k <= 60; ++k) {
          const double t = first * std::pow(last / first, k / 60.0);
          std::vector<double> v;
          for (int s = 1; s <= seeds; ++s) v.push_back(CostAt(rs, true, s, t));
          c.time_s.push_back(t);
          c.median.push_back(Quantile(v, 0.5));
          c.q25.push_back(Quantile(v, 0.25));
          c.q75.push_back(Quantile(v, 0.75));
        }
      }
    } else {
      for (int n : sample_counts) {
        std::vector<double> times, costs;
        for (const Run& r : rs) {
          if (r.samples != n) continue;
          times.push_back(r.time_s);
          costs.push_back(r.cost);
        }
        c.time_s.push_back(Quantile(times, 0.5));
        c.median.push_back(Quantile(costs, 0.5));
        c.q25.push_back(Quantile(costs, 0.25));
        c.q75.push_back(Quantile(costs, 0.75));
        fmt_points[planner].push_back({c.time_s.back(), c.median.back()});
      }
    }
    curves.push_back(c);
  }

  // Ratio table at FMT*PFF's points.
  std::string ratios = absl::StrCat("samples,time_s,", kReference, "_median_cost");
  for (const std::string& p : planners) {
    if (p != kReference) {
      absl::StrAppend(&ratios, ",", p, "_median_cost,", p, "_over_", kReference);
    }
  }
  ratios += "\n";
  bool claim = true;
  if (runs.count(kReference)) {
    std::printf("%-8s %-10s %-12s", "samples", "time_s", kReference);
    for (const std::string& p : planners) {
      if (p != kReference) std::printf(" %-14s %-8s", p.c_str(), "ratio");
    }
    std::printf("\n");
    for (size_t k = 0; k < sample_counts.size(); ++k) {
      const auto [t, c] = fmt_points[kReference][k];
      if (!std::isfinite(c)) continue;
      absl::StrAppendFormat(&ratios, "%d,%.6f,%.6g", sample_counts[k], t, c);
      std::printf("%-8d %-10.4f %-12.5g", sample_counts[k], t, c);
      for (const std::string& p : planners) {
        if (p == kReference) continue;
        const double o = MedianAt(runs[p], FindPlanner(p)->anytime, seeds, t);
        const double ratio = o / c;
        if (!(ratio > 1)) claim = false;
        absl::StrAppendFormat(&ratios, ",%.6g,%.4f", o, ratio);
        std::printf(" %-14.5g %-8.3f", o, ratio);
      }
      ratios += "\n";
      std::printf("\n");
    }
    std::printf("claim (FMT*PFF median below every other planner's at every FMT*PFF point): %s\n",
                claim ? "holds" : "FAILS");
  }

  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) return Bad(absl::StrCat("--out: cannot create ", out, ": ", ec.message()));
  const std::string title = absl::StrFormat("%s: cost vs planning time, %d seeds",
                                            scenario->name, seeds);
  for (const auto& [name, text] :
       std::vector<std::pair<std::string, std::string>>{{"compare.csv", csv},
                                                        {"ratios.csv", ratios},
                                                        {"compare.svg", CompareSvg(title, curves)}}) {
    if (absl::Status s = WriteFileAtomically(out + "/" + name, text); !s.ok()) {
      return Bad(std::string(s.message()));
    }
  }
  std::printf("wrote %s/compare.csv, compare.svg, ratios.csv\n", out.c_str());
  return 0;
}

}  // namespace kinoplan

int main(int argc, char** argv) { return kinoplan::CompareMain(argc, argv); }
