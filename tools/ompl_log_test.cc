// compare --ompl_log writes OMPL's benchmark log format. The checker below
// is the format's grammar written from OMPL's documentation ("The benchmark
// logfile format", doc/markdown/benchmark.md, EBNF), line by line, with the
// counts it announces enforced (k planners, n properties, n fields per run
// measurement, k fields per progress sample, the number of runs), plus the
// one thing OMPL's own Benchmark writes that the EBNF leaves out: the
// property type ENUM (for "status"), which must name a declared enum.
//   1. OmplBenchmarkLog of a hand-made experiment passes, and broken
//      variants of it fail (the checker can fail).
//   2. //tools:compare --ompl_log on di_forest (fmt_pff_paper at one sample
//      count, kino_rrt_star and ompl_rrt anytime, 2 seeds, 0.3 s) writes a
//      file that passes, with one planner per series, one run per seed and a
//      progress table for the anytime planners.
#include "tools/ompl_log.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/match.h"
#include "gtest/gtest.h"

namespace kinoplan {
namespace {

const char* g_compare = nullptr;
const char* g_scenario = nullptr;

// The grammar's terminals.
bool IsInt(const std::string& s) {
  int64_t v;
  return absl::SimpleAtoi(s, &v);
}
bool IsFloat(const std::string& s) {
  double v;
  return !s.empty() && absl::SimpleAtod(s, &v) && std::isfinite(v);
}
bool IsNum(const std::string& s) { return IsInt(s) || IsFloat(s); }
bool IsData(const std::string& s) { return s.empty() || s == "inf" || s == "nan" || IsNum(s); }
bool NoWhitespace(const std::string& s) {
  return !s.empty() && s.find_first_of(" \t\r\n") == std::string::npos;
}

class LogChecker {
 public:
  explicit LogChecker(const std::string& text) {
    lines_ = absl::StrSplit(text, '\n');
    // Every line ends in EOL: the text ends with '\n', so the last piece is empty.
    ok_ = !text.empty() && text.back() == '\n';
    if (ok_) lines_.pop_back();
  }

  absl::Status Check() {
    if (!ok_) return Fail("the file does not end in EOL");
    // preamble ::= [version] experiment [exp_property_count exp_properties] hostname date
    //              setup [cpuinfo] random_seed time_limit memory_limit [num_runs]
    //              total_time [num_enums enums] num_planners;
    if (Peek().find(" version ") != std::string::npos && !absl::StartsWith(Peek(), "Experiment ")) {
      std::vector<std::string> w = absl::StrSplit(Next(), ' ');
      if (w.size() != 3 || !NoWhitespace(w[0]) || w[1] != "version" || !NoWhitespace(w[2])) {
        return Fail("version ::= library_name \" version \" version_number");
      }
    }
    if (!StripPrefix("Experiment ", &experiment_) || !NoWhitespace(experiment_)) {
      return Fail("experiment ::= \"Experiment \" experiment_name");
    }
    std::string count;
    if (EndsWithWords(Peek(), " experiment properties", &count)) {
      Next();
      if (!IsInt(count)) return Fail("exp_property_count ::= int \" experiment properties\"");
      for (int i = 0; i < std::stoi(count); ++i) {
        // exp_property ::= name property_type "=" num
        std::vector<std::string> kv = absl::StrSplit(Next(), '=');
        if (kv.size() != 2) return Fail("exp_property");
      }
    }
    std::string host, date;
    if (!StripPrefix("Running on ", &host) || !NoWhitespace(host)) return Fail("hostname");
    if (!StripPrefix("Starting at ", &date) || date.empty()) return Fail("date");
    if (absl::Status s = MultiLine("setup"); !s.ok()) return s;
    if (Peek() == "<<<|") {
      if (absl::Status s = MultiLine("cpuinfo"); !s.ok()) return s;
    }
    std::string v;
    if (!Suffixed(" is the random seed", &v) || !IsInt(v)) return Fail("random_seed");
    if (!Suffixed(" seconds per run", &v) || !IsFloat(v)) return Fail("time_limit");
    if (!Suffixed(" MB per run", &v) || !IsFloat(v)) return Fail("memory_limit");
    if (EndsWithWords(Peek(), " runs per planner", &v)) {
      Next();
      if (!IsInt(v)) return Fail("num_runs");
    }
    if (!Suffixed(" seconds spent to collect the data", &v) || !IsFloat(v)) {
      return Fail("total_time");
    }
    if (EndsWithWords(Peek(), " enum type", &v) || EndsWithWords(Peek(), " enum types", &v)) {
      Next();
      if (!IsNum(v)) return Fail("num_enums");
      for (int i = 0; i < std::stoi(v); ++i) {
        // enum ::= enum_name "|" enum_values
        std::vector<std::string> e = absl::StrSplit(Next(), '|');
        if (e.size() < 2 || !NoWhitespace(e[0])) return Fail("enum");
        for (size_t j = 1; j < e.size(); ++j) {
          if (e[j].empty()) return Fail("enum_value");
        }
        enums_.insert(e[0]);
      }
    }
    if (!Suffixed(" planners", &v) || !IsInt(v)) return Fail("num_planners");
    const int planners = std::stoi(v);
    if (planners < 1) return Fail("planners_data needs at least one planner_data");
    for (int p = 0; p < planners; ++p) {
      if (absl::Status s = PlannerData(); !s.ok()) return s;
    }
    if (at_ != lines_.size()) return Fail("text after the last planner_data");
    return absl::OkStatus();
  }

  const std::string& experiment() const { return experiment_; }
  // Planner name -> {runs, has progress}.
  std::map<std::string, std::pair<int, bool>> planners;
  // Planner name -> run measurements (fields).
  std::map<std::string, std::vector<std::vector<std::string>>> runs;

 private:
  // planner_data ::= planner_name EOL int " common properties" EOL planner_properties
  //   int " properties for each run" EOL run_properties int " runs" EOL run_measurements
  //   [int "progress properties for each run" EOL progress_properties int " runs" EOL
  //   progress_measurements] "." EOL;
  absl::Status PlannerData() {
    const std::string name = Next();
    if (!NoWhitespace(name) || name == ".") return Fail("planner_name");
    std::string v;
    if (!Suffixed(" common properties", &v) || !IsInt(v)) return Fail("common properties");
    for (int i = 0; i < std::stoi(v); ++i) {
      // planner_property ::= property_name " = " property_value
      const std::string line = Next();
      const size_t eq = line.find(" = ");
      if (eq == std::string::npos || eq == 0 || !NoWhitespace(line.substr(eq + 3))) {
        return Fail("planner_property");
      }
    }
    if (!Suffixed(" properties for each run", &v) || !IsInt(v)) return Fail("run properties count");
    const int properties = std::stoi(v);
    if (properties < 1) return Fail("run_properties needs a property");
    for (int i = 0; i < properties; ++i) {
      if (absl::Status s = Property(); !s.ok()) return s;
    }
    if (!Suffixed(" runs", &v) || !IsInt(v)) return Fail("runs");
    const int nruns = std::stoi(v);
    for (int r = 0; r < nruns; ++r) {
      // run_measurement ::= data "; " | data "; " run_measurement
      const std::string line = Next();
      if (!absl::EndsWith(line, "; ")) return Fail("run_measurement must end in \"; \"");
      std::vector<std::string> fields = absl::StrSplit(line.substr(0, line.size() - 2), "; ");
      if (static_cast<int>(fields.size()) != properties) {
        return Fail(absl::StrCat("run_measurement: ", fields.size(), " fields for ", properties,
                                 " properties"));
      }
      for (const std::string& f : fields) {
        if (!IsData(f)) return Fail(absl::StrCat("data: \"", f, "\""));
      }
      runs[name].push_back(fields);
    }
    bool progress = false;
    if (EndsWithWords(Peek(), " progress properties for each run", &v)) {
      Next();
      progress = true;
      if (!IsInt(v)) return Fail("progress properties count");
      const int pp = std::stoi(v);
      if (pp < 1) return Fail("progress_properties needs a property");
      for (int i = 0; i < pp; ++i) {
        if (absl::Status s = Property(); !s.ok()) return s;
      }
      if (!Suffixed(" runs", &v) || !IsInt(v)) return Fail("progress runs");
      if (std::stoi(v) != nruns) return Fail("progress runs != runs");
      for (int r = 0; r < std::stoi(v); ++r) {
        // progress_measurement ::= prog_run_data | prog_run_data ";" progress_measurement
        // prog_run_data ::= data "," | data "," prog_run_data
        const std::string line = Next();
        if (line.empty() || line.back() != ';') return Fail("progress_measurement must end in ';'");
        const std::vector<std::string> samples =
            absl::StrSplit(line.substr(0, line.size() - 1), ';');
        for (const std::string& sample : samples) {
          if (sample.empty() || sample.back() != ',') return Fail("prog_run_data must end in ','");
          std::vector<std::string> data = absl::StrSplit(sample.substr(0, sample.size() - 1), ',');
          if (static_cast<int>(data.size()) != pp) return Fail("prog_run_data field count");
          for (const std::string& d : data) {
            if (!IsData(d)) return Fail(absl::StrCat("progress data: \"", d, "\""));
          }
        }
      }
    }
    if (Next() != ".") return Fail("planner_data must end in \".\"");
    planners[name] = {nruns, progress};
    return absl::OkStatus();
  }

  // property ::= property_name " " property_type; property_type ::= BOOLEAN | INTEGER |
  // REAL (and ENUM, which OMPL's Benchmark writes for a declared enum).
  absl::Status Property() {
    const std::string line = Next();
    const size_t sp = line.rfind(' ');
    if (sp == std::string::npos || sp == 0) return Fail("property ::= property_name \" \" type");
    const std::string type = line.substr(sp + 1), name = line.substr(0, sp);
    if (type == "ENUM") {
      if (enums_.count(name) == 0) return Fail(absl::StrCat("ENUM property \"", name, "\" undeclared"));
    } else if (type != "BOOLEAN" && type != "INTEGER" && type != "REAL") {
      return Fail(absl::StrCat("property_type \"", type, "\""));
    }
    return absl::OkStatus();
  }

  // multi_line_string ::= "<<<|" EOL strings "|>>>" EOL; strings: at least one.
  absl::Status MultiLine(const char* what) {
    if (Next() != "<<<|") return Fail(absl::StrCat(what, ": \"<<<|\""));
    int n = 0;
    while (at_ < lines_.size() && lines_[at_] != "|>>>") {
      ++at_;
      ++n;
    }
    if (at_ == lines_.size()) return Fail(absl::StrCat(what, ": no \"|>>>\""));
    ++at_;
    if (n == 0) return Fail(absl::StrCat(what, ": strings needs a line"));
    return absl::OkStatus();
  }

  std::string Peek() const { return at_ < lines_.size() ? lines_[at_] : std::string("\x01"); }
  std::string Next() { return at_ < lines_.size() ? lines_[at_++] : std::string("\x01"); }
  bool StripPrefix(const std::string& prefix, std::string* rest) {
    const std::string line = Next();
    if (!absl::StartsWith(line, prefix)) return false;
    *rest = line.substr(prefix.size());
    return true;
  }
  static bool EndsWithWords(const std::string& line, const std::string& suffix, std::string* head) {
    if (!absl::EndsWith(line, suffix) || line.size() == suffix.size()) return false;
    *head = line.substr(0, line.size() - suffix.size());
    return true;
  }
  bool Suffixed(const std::string& suffix, std::string* head) {
    return EndsWithWords(Next(), suffix, head);
  }
  absl::Status Fail(const std::string& what) const {
    return absl::InvalidArgumentError(absl::StrCat("line ", at_, ": ", what));
  }

  std::vector<std::string> lines_;
  size_t at_ = 0;
  bool ok_ = false;
  std::string experiment_;
  std::set<std::string> enums_;
};

OmplLogExperiment Example() {
  OmplLogExperiment e;
  e.version = "0.1.0";
  e.name = "di_forest";
  e.host = "host";
  e.date = "2026-12-15 12:00:00 UTC";
  e.setup = "kinoplan compare\nscenario x.json\n";
  e.time_limit_s = 1.5;
  e.memory_limit_mb = 4096;
  e.runs_per_planner = 2;
  e.total_time_s = 3.25;
  OmplLogPlanner& a = e.planners.emplace_back();
  a.name = "fmt_pff+refine";
  a.anytime = true;
  a.common = {{"samples", "250"}};
  OmplLogRun solved;
  solved.time_s = 1.5;
  solved.solved = true;
  solved.status = kOmplStatusExactSolution;
  solved.best_cost = 12.5;
  solved.correct = true;
  solved.iterations = 2000;
  solved.progress = {{0.1, 10, 14.0}, {0.4, 20, 12.5}, {1.5, 20, 12.5}};
  OmplLogRun unsolved;
  unsolved.time_s = 1.5;
  unsolved.status = kOmplStatusTimeout;
  unsolved.best_cost = INFINITY;
  unsolved.iterations = 99;
  unsolved.progress = {{1.5, 99, INFINITY}};
  a.runs = {solved, unsolved};
  OmplLogPlanner& b = e.planners.emplace_back();
  b.name = "fmt_n500";
  b.runs = {solved};
  b.runs[0].progress.clear();
  return e;
}

TEST(OmplLogTest, AHandMadeExperimentFollowsTheGrammar) {
  const std::string text = OmplBenchmarkLog(Example());
  LogChecker c(text);
  ASSERT_TRUE(c.Check().ok()) << c.Check() << "\n" << text;
  EXPECT_EQ(c.experiment(), "di_forest");
  EXPECT_EQ(c.planners.at("fmt_pff_refine"), std::make_pair(2, true));  // name sanitised
  EXPECT_EQ(c.planners.at("fmt_n500"), std::make_pair(1, false));
  // time; solved; status; best cost; correct solution; iterations
  EXPECT_EQ(c.runs.at("fmt_pff_refine")[0],
            (std::vector<std::string>{"1.5", "1", "6", "12.5", "1", "2000"}));
  EXPECT_EQ(c.runs.at("fmt_pff_refine")[1],
            (std::vector<std::string>{"1.5", "0", "4", "inf", "", "99"}));
}

TEST(OmplLogTest, TheCheckerRefusesBrokenLogs) {
  const std::string good = OmplBenchmarkLog(Example());
  const auto broken = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    t.replace(at, from.size(), to);
    return LogChecker(t).Check();
  };
  EXPECT_FALSE(broken("\n.\n", "\n").ok());                          // no end of planner
  EXPECT_FALSE(broken("1; 2000; \n", "1; \n").ok());                 // too few fields
  EXPECT_FALSE(broken("2 planners", "3 planners").ok());             // a planner missing
  EXPECT_FALSE(broken("status ENUM", "status STRING").ok());         // unknown type
  EXPECT_FALSE(broken("1 enum type\n", "0 enum type\n").ok());       // ENUM undeclared
  EXPECT_FALSE(broken("12.5,;1.5", "12.5;1.5").ok());                // prog_run_data without ','
  EXPECT_FALSE(broken("Experiment di_forest", "Experiment di forest").ok());
  EXPECT_FALSE(broken(" seconds per run", " s per run").ok());
  EXPECT_FALSE(LogChecker(good.substr(0, good.size() - 1)).Check().ok());  // no final EOL
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(OmplLogTest, CompareWritesALogThatFollowsTheGrammar) {
  ASSERT_NE(g_compare, nullptr);
  const std::string dir = std::string(std::getenv("TEST_TMPDIR")) + "/cmp";
  const std::string log = dir + "/di_forest.log";
  const std::string cmd = absl::StrCat(
      g_compare, " --scenario=", g_scenario,
      " --planners=fmt_pff_paper,kino_rrt_star,ompl_rrt --seeds=2 --samples_list=200"
      " --time_limit=0.3 --out=",
      dir, " --ompl_log=", log, " 2>", dir, ".stderr");
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n" << ReadAll(dir + ".stderr");
  const std::string text = ReadAll(log);
  LogChecker c(text);
  const absl::Status s = c.Check();
  ASSERT_TRUE(s.ok()) << s << "\n" << text;
  EXPECT_EQ(c.experiment(), "di_forest");
  ASSERT_EQ(c.planners.size(), 3u);
  EXPECT_EQ(c.planners.at("fmt_pff_paper_n200"), std::make_pair(2, false));
  EXPECT_EQ(c.planners.at("kino_rrt_star"), std::make_pair(2, true));
  EXPECT_EQ(c.planners.at("ompl_rrt"), std::make_pair(2, true));
  for (const auto& [name, rs] : c.runs) {
    for (const std::vector<std::string>& r : rs) {
      if (r[1] == "1") {  // solved: exact, a finite cost, passed the independent check
        EXPECT_EQ(r[2], "6") << name;
        EXPECT_TRUE(IsFloat(r[3])) << name;
        EXPECT_EQ(r[4], "1") << name;
      }
    }
  }
}

}  // namespace
}  // namespace kinoplan

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  if (argc >= 3) {
    kinoplan::g_compare = argv[1];
    kinoplan::g_scenario = argv[2];
  }
  return RUN_ALL_TESTS();
}
