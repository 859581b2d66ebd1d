// The FMT* loop of planning/fmt_star.h (Janson et al.'s FMT*, lazy
// collision checking) over a drawn sample set, as a part other planners
// reuse (FmtStar, FmtPff's batches):
//
//   SampleSet samples(problem, *GoalTarget(problem));   // + DrawSamples(...)
//   FmtSearch search(options, problem, samples, r, deadline, &result);
//   search.Run();   // result: tree, status, message, goal_node, anytime (+1 entry), stats
//
// V_unvisited / V_open / V_closed are the per-sample status, the open heap
// orders by cost-to-come (ties: smallest sample id), and the steps are the
// lines of the loop in fmt_star.h: Expand(z) (for each unvisited y near z:
// BestOpenParent(y), then connect.h's TryConnect), NextZ. Run() stops at the
// first goal connection (kSolved), an empty open set (kNoSolution, or
// kTimedOut after the deadline) or the deadline (kTimedOut, checked before
// every expansion). It writes result->tree, status, message, goal_node, one
// anytime entry when solved, and adds to result->stats (samples and radius
// are the caller's).
#ifndef KINOPLAN_PLANNING_FMT_SEARCH_H_
#define KINOPLAN_PLANNING_FMT_SEARCH_H_

#include <cstdint>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

#include "absl/strings/str_format.h"
#include "planning/connect.h"
#include "planning/fmt_star.h"
#include "planning/planner.h"
#include "planning/problem.h"
#include "planning/sample_set.h"
#include "planning/tree.h"

namespace kinoplan {

// One FMT* search over a drawn sample set (Janson et al.'s loop, header):
// V_unvisited / V_open / V_closed as the per-sample status, the open heap,
// the tree, and the paper's lines as the steps below.
class FmtSearch {
 public:
  FmtSearch(const FmtStarOptions& options, const PlanningProblem& problem,
            const SampleSet& samples, double r, const internal::Deadline& deadline, PlannerResult* result)
      : problem_(problem),
        samples_(samples),
        r_(r),
        deadline_(deadline),
        result_(result),
        tree_(result->tree),
        near_(*problem.collision, samples, r, &result->stats),
        connect_(problem, options.steer_tolerance, options.collision_resolution_s,
                 &result->stats),
        parents_(problem.system->state_dim()),
        status_(samples.size(), Status::kUnvisited),
        node_of_(samples.size(), -1) {}

  // Expansions so far (deterministic).
  int64_t expansions() const { return expansions_; }

  // z = start; repeat: expand z; open += new nodes, close z, z = least-cost
  // open node; until the goal is a node, open is empty or time is up.
  void Run() {
    tree_.Reserve(samples_.size());
    node_of_[SampleSet::kStart] = tree_.AddRoot(*problem_.system, problem_.start);
    status_[SampleSet::kStart] = Status::kOpen;
    int z = SampleSet::kStart;
    while (true) {
      if (deadline_.Expired()) return TimedOut();
      deadline_.Progress("expanding", expansions_, static_cast<int64_t>(node_of_.size()));
      ++expansions_;
      if (Expand(z)) return Solved();
      if (!NextZ(&z)) return deadline_.Expired() ? TimedOut() : Exhausted();
    }
  }

 private:
  enum class Status : char { kUnvisited, kOpen, kClosed };

  // For each unvisited y near z: x* = its best open parent; connect x* -> y;
  // a connected y joins the new-open set. True when y was the goal.
  bool Expand(int z) {
    new_open_.clear();
    for (int y : near_.Near(z)) {
      if (status_[y] != Status::kUnvisited) continue;
      const int parent = BestOpenParent(y);
      if (parent < 0) continue;
      if (connect_.TryConnect(tree_.node(parent), samples_.Target(y), &edge_) !=
          ConnectOutcome::kConnected) {
        continue;
      }
      // A closed-form edge stays unsampled in the tree (edge_'s samples are
      // scratch for the next connection); the others move in.
      if (edge_.sampler.has_value()) {
        node_of_[y] = tree_.AddChildUnsampled(*problem_.system, parent, edge_);
      } else {
        node_of_[y] = tree_.AddChild(*problem_.system, parent, std::move(edge_));
        edge_ = Edge();
      }
      new_open_.push_back(y);
      if (y == SampleSet::kGoal) return true;
    }
    return false;
  }

  // argmin over open x within r of y of cost(x) + SegCost(x, y), as a tree
  // node (the smallest sample id among ties); -1 when none can steer to y.
  int BestOpenParent(int y) {
    // Branch-free (open or not is a coin flip for the branch predictor):
    // every neighbour's node is written, the count advances for open ones.
    const std::vector<int>& near = near_.Near(y);
    candidates_.resize(near.size());
    size_t open = 0;
    for (int x : near) {
      candidates_[open] = node_of_[x];
      open += status_[x] == Status::kOpen;
    }
    candidates_.resize(open);
    if (candidates_.empty()) return -1;  // cannot happen for y near z (z is open)
    parents_.Rank(tree_, candidates_, samples_.Target(y), &connect_);
    const int j = parents_.Best();
    return j < 0 ? -1 : parents_.node(j);
  }

  // open += new-open; close z; *z = the open node of least cost-to-come
  // (ties: smallest sample id). False when open is empty. Every node is
  // pushed once, when it opens, and popped once, when it becomes z.
  bool NextZ(int* z) {
    for (int y : new_open_) {
      status_[y] = Status::kOpen;
      open_.push({tree_.node(node_of_[y]).cost, y});
    }
    status_[*z] = Status::kClosed;
    if (open_.empty()) return false;
    *z = open_.top().second;
    open_.pop();
    return true;
  }

  void Solved() {
    const int goal = node_of_[SampleSet::kGoal];
    const double cost = tree_.node(goal).cost;
    ++result_->stats.goal_connections;
    result_->goal_node = goal;
    result_->status = PlannerStatus::kSolved;
    result_->anytime.push_back({deadline_.elapsed_s(), expansions_, cost});
    result_->message = absl::StrFormat("solved: cost %.6g, %d nodes, %d expansions, r = %.4g",
                                       cost, tree_.size(), expansions_, r_);
  }
  void TimedOut() {
    result_->status = PlannerStatus::kTimedOut;
    result_->message =
        absl::StrFormat("time limit %.3g s reached after %d expansions, goal not reached",
                        deadline_.limit_s(), expansions_);
  }
  void Exhausted() {
    result_->status = PlannerStatus::kNoSolution;
    result_->message = absl::StrFormat(
        "the open set emptied after %d expansions (%d of %d samples reached, "
        "r = %.4g); the goal is unreachable at this sampling",
        expansions_, tree_.size() - 1, samples_.size() - 2, r_);
  }

  const PlanningProblem& problem_;
  const SampleSet& samples_;
  const double r_;
  const internal::Deadline& deadline_;
  PlannerResult* result_;
  Tree& tree_;
  SampleNeighborhoods near_;
  Connector connect_;
  ParentRanking parents_;
  std::vector<Status> status_;
  std::vector<int> node_of_;  // tree node of each sample, -1 while unvisited
  // Open set: least cost-to-come first, ties by sample id (deterministic).
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open_;
  std::vector<int> new_open_, candidates_;
  Edge edge_;
  int64_t expansions_ = 0;
};

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_FMT_SEARCH_H_
