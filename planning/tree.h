// The search tree shared by every planner: nodes with full state, partial
// state (position), true cost-to-come, parent, the steered edge from the
// parent, and children (for Kino-RRT*'s rewiring).
//
//   Tree tree;
//   int root = tree.AddRoot(system, start);
//   int a = tree.AddChild(system, root, std::move(edge));   // cost = root.cost + edge.cost
//   int b = tree.AddChildUnsampled(system, a, edge2);        // edge2.sampler kept, not its samples
//   Trajectory e = tree.EdgeTrajectory(b);                   // sampled again, bit for bit
//   tree.Reparent(system, a, other, std::move(edge2));      // costs of a's subtree follow
//   Trajectory path = tree.PathTo(a);                       // start -> a
//
// Invariants (checked): a node's cost-to-come is its parent's plus the true
// cost of its edge; the edge starts at the parent's state (to 1e-6) and the
// node's state is where the edge ended. A node added with
// AddChildUnsampled keeps its edge's closed form (Edge::sampler) and an empty
// edge.trajectory: read any node's edge samples through EdgeTrajectory()
// (for a closed-form steering, a planner's tree then allocates no samples).
// PathTo() concatenates the edges
// with Trajectory::Concatenate, so the result keeps the dynamics/trajectory.h
// convention: samples at least as dense as the edges' own (<= 0.05 s for the
// steering functions of this project), and at an edge boundary where the
// control jumps the sample appears twice (same t and x, control before and
// after).
#ifndef KINOPLAN_PLANNING_TREE_H_
#define KINOPLAN_PLANNING_TREE_H_

#include <vector>

#include <Eigen/Core>

#include "dynamics/system.h"
#include "dynamics/trajectory.h"
#include "dynamics/types.h"
#include "steering/steering.h"

namespace kinoplan {

struct TreeNode {
  StateVector state;                              // full state
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // partial state, System::Position(state)
  double cost = 0.0;                              // true cost-to-come from the root
  int parent = -1;                                // -1 for the root
  Edge edge;                                      // from the parent; empty for the root
  std::vector<int> children;                      // kept up to date by Tree
};

class Tree {
 public:
  Tree() = default;

  // Clears the tree and adds the root (node 0).
  int AddRoot(const System& system, const StateVector& state);
  // A new node at edge.end_state, child of `parent`.
  int AddChild(const System& system, int parent, Edge edge);
  // The same, but the node keeps `edge` without its samples (edge.sampler
  // must have a value; the caller's edge, checked like AddChild's, is left as
  // it is: scratch to reuse).
  int AddChildUnsampled(const System& system, int parent, const Edge& edge);
  // Moves `node` under `new_parent` with `edge` (which must end at the
  // node's state, to 1e-6) and lowers the costs of its whole subtree.
  // `new_parent` must not be in the subtree of `node`.
  void Reparent(const System& system, int node, int new_parent, Edge edge);

  // Moves the LEAF `node` under `new_parent` with `edge`; its state becomes
  // edge.end_state (for a goal node whose edge may end anywhere in the goal
  // region).
  void MoveLeaf(const System& system, int node, int new_parent, Edge edge);

  // Room for `nodes` nodes without reallocating (moving) the node array.
  void Reserve(int nodes) { nodes_.reserve(nodes); }

  int size() const { return static_cast<int>(nodes_.size()); }
  bool empty() const { return nodes_.empty(); }
  const TreeNode& node(int i) const { return nodes_[i]; }
  const std::vector<TreeNode>& nodes() const { return nodes_; }

  // The samples of the edge into `node` (node > 0): edge.trajectory, or,
  // for an unsampled node, edge.sampler's (the same bits).
  Trajectory EdgeTrajectory(int node) const;
  // The start-to-node trajectory; empty for the root.
  Trajectory PathTo(int node) const;
  // Nodes from the root to `node`, inclusive.
  std::vector<int> PathNodes(int node) const;
  // Whether `ancestor` is on the path root -> `node` (inclusive).
  bool IsAncestor(int ancestor, int node) const;

 private:
  void CheckEdge(const System& system, int parent, const Edge& edge) const;
  // Appends the node at edge.end_state under `parent` (edge checked).
  int Attach(const System& system, int parent, Edge edge);

  std::vector<TreeNode> nodes_;
};

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_TREE_H_
