#include "planning/tree.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "base/check.h"

namespace kinoplan {
namespace {

// Edges must start where their parent is; Concatenate() checks 1e-9 of the
// stored samples, this is the same bound with room for the steering's own
// round-off in long edges.
constexpr double kContinuityTolerance = 1e-6;

}  // namespace

void Tree::CheckEdge(const System& system, int parent, const Edge& edge) const {
  KINOPLAN_CHECK(parent >= 0 && parent < size()) << parent;
  KINOPLAN_CHECK(!edge.trajectory.empty());
  KINOPLAN_CHECK(edge.end_state.size() == system.state_dim());
  KINOPLAN_CHECK(std::isfinite(edge.cost) && edge.cost >= 0) << edge.cost;
  const double gap =
      (edge.trajectory.x.front() - nodes_[parent].state).cwiseAbs().maxCoeff();
  KINOPLAN_CHECK(gap <= kContinuityTolerance) << "edge starts " << gap << " from its parent";
}

int Tree::AddRoot(const System& system, const StateVector& state) {
  KINOPLAN_CHECK(state.size() == system.state_dim());
  nodes_.clear();
  TreeNode root;
  root.state = state;
  root.position = system.Position(state);
  nodes_.push_back(std::move(root));
  return 0;
}

int Tree::AddChild(const System& system, int parent, Edge edge) {
  CheckEdge(system, parent, edge);
  return Attach(system, parent, std::move(edge));
}

int Tree::AddChildUnsampled(const System& system, int parent, const Edge& edge) {
  KINOPLAN_CHECK(edge.sampler.has_value()) << "an unsampled edge needs its sampler";
  CheckEdge(system, parent, edge);
  Edge kept;  // everything but the samples
  kept.end_state = edge.end_state;
  kept.cost = edge.cost;
  kept.duration = edge.duration;
  kept.end_error = edge.end_error;
  kept.sampler = edge.sampler;
  return Attach(system, parent, std::move(kept));
}

int Tree::Attach(const System& system, int parent, Edge edge) {
  TreeNode n;
  n.state = edge.end_state;
  n.position = system.Position(n.state);
  n.cost = nodes_[parent].cost + edge.cost;
  n.parent = parent;
  n.edge = std::move(edge);
  const int id = size();
  nodes_.push_back(std::move(n));
  nodes_[parent].children.push_back(id);
  return id;
}

void Tree::Reparent(const System& system, int node, int new_parent, Edge edge) {
  KINOPLAN_CHECK(node > 0 && node < size()) << node;
  CheckEdge(system, new_parent, edge);
  KINOPLAN_CHECK(!IsAncestor(node, new_parent)) << "reparenting would make a cycle";
  KINOPLAN_CHECK((edge.end_state - nodes_[node].state).cwiseAbs().maxCoeff() <=
                 kContinuityTolerance)
      << "rewiring edge does not end at the node";
  TreeNode& n = nodes_[node];
  std::vector<int>& siblings = nodes_[n.parent].children;
  siblings.erase(std::find(siblings.begin(), siblings.end(), node));
  n.parent = new_parent;
  // The node keeps its own state: its children's edges start there.
  n.edge = std::move(edge);
  nodes_[new_parent].children.push_back(node);
  // Costs of the subtree, iteratively (deep trees).
  std::vector<int> stack = {node};
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    TreeNode& m = nodes_[i];
    m.cost = nodes_[m.parent].cost + m.edge.cost;
    for (int c : m.children) stack.push_back(c);
  }
}

void Tree::MoveLeaf(const System& system, int node, int new_parent, Edge edge) {
  KINOPLAN_CHECK(node > 0 && node < size()) << node;
  KINOPLAN_CHECK(nodes_[node].children.empty()) << "MoveLeaf of a node with children";
  KINOPLAN_CHECK(new_parent != node);
  CheckEdge(system, new_parent, edge);
  TreeNode& n = nodes_[node];
  std::vector<int>& siblings = nodes_[n.parent].children;
  siblings.erase(std::find(siblings.begin(), siblings.end(), node));
  n.parent = new_parent;
  n.state = edge.end_state;
  n.position = system.Position(n.state);
  n.cost = nodes_[new_parent].cost + edge.cost;
  n.edge = std::move(edge);
  nodes_[new_parent].children.push_back(node);
}

std::vector<int> Tree::PathNodes(int node) const {
  KINOPLAN_CHECK(node >= 0 && node < size()) << node;
  std::vector<int> path;
  for (int i = node; i >= 0; i = nodes_[i].parent) {
    path.push_back(i);
    KINOPLAN_CHECK(static_cast<int>(path.size()) <= size()) << "cycle in the tree";
  }
  std::reverse(path.begin(), path.end());
  return path;
}

bool Tree::IsAncestor(int ancestor, int node) const {
  for (int i = node; i >= 0; i = nodes_[i].parent) {
    if (i == ancestor) return true;
  }
  return false;
}

Trajectory Tree::EdgeTrajectory(int node) const {
  KINOPLAN_CHECK(node > 0 && node < size()) << node;
  const Edge& edge = nodes_[node].edge;
  if (!edge.trajectory.empty()) return edge.trajectory;
  Trajectory out;
  edge.sampler.Sample(&out);
  return out;
}

Trajectory Tree::PathTo(int node) const {
  const std::vector<int> path = PathNodes(node);
  Trajectory out;
  for (size_t k = 1; k < path.size(); ++k) {
    const Trajectory e = EdgeTrajectory(path[k]);
    if (out.empty()) {
      out = e;
      // Start exactly at the root's state.
      out.x.front() = nodes_[path[0]].state;
    } else {
      out.Concatenate(e, kContinuityTolerance);
    }
  }
  return out;
}

}  // namespace kinoplan
