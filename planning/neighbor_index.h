// Radius and nearest-neighbour queries on 2-D positions (the partial state):
// a uniform grid over a bounding box, incremental inserts.
//
//   NeighborIndex index(workspace_min, workspace_max, /*cell_size=*/r);
//   index.Insert(id, position);                // ids are the caller's (node or sample ids)
//   std::vector<int> out;
//   index.Radius(query, r, &out);              // every id with |p - query| <= r, ascending id
//   int nearest = index.Nearest(query);        // -1 when empty
//   index.Regrid(smaller_r);                   // same points, cells of about smaller_r
//
// Cost: a radius query visits the ceil(r / cell)-ring of cells around the
// query's cell, so with cell = r it is the 3x3 block: O(points in the block),
// independent of the total number of points. Positions outside the box are
// clamped to its border cells (still found, just in a border cell).
// Results are sorted by id so that planners iterate them deterministically:
// every cell is kept sorted by id (O(1) for ascending inserts, the planners'
// case), so a query merges the block's per-cell runs instead of sorting;
// when the ids are few (non-negative, a bitmap of ids 0 .. largest is at
// most (points in the block + 16) words of 32 bits, e.g. a planner's 1000
// samples) it marks them in that bitmap and reads it in order instead (no
// merge dependency chain).
// Either way the answer is the same.
// The answers never depend on the cell size (only their cost does), so a
// caller whose query radius shrinks as it inserts (RRT*) may Regrid at will.
#ifndef KINOPLAN_PLANNING_NEIGHBOR_INDEX_H_
#define KINOPLAN_PLANNING_NEIGHBOR_INDEX_H_

#include <vector>

#include <Eigen/Core>

namespace kinoplan {

class NeighborIndex {
 public:
  // `cell_size` > 0; choose it about equal to the typical query radius. A
  // size beyond the box (even +inf) is clamped to the box's larger side, and
  // any query radius, +inf included, is answered exactly.
  NeighborIndex(const Eigen::Vector2d& min, const Eigen::Vector2d& max, double cell_size);

  void Insert(int id, const Eigen::Vector2d& position);
  int size() const { return count_; }
  // Re-buckets the points into cells of about `cell_size` (> 0, as in the
  // constructor; O(size) when the cells change, nothing when they do not).
  void Regrid(double cell_size);
  // The cell size in use (after the constructor's clamping).
  double cell_size() const { return cell_; }

  // Clears `out` and fills it with the ids within distance r (closed ball),
  // sorted ascending.
  void Radius(const Eigen::Vector2d& query, double r, std::vector<int>* out) const;
  // The id of the nearest point (smallest id among ties); -1 when empty.
  int Nearest(const Eigen::Vector2d& query) const;

 private:
  struct Item {
    int id;
    Eigen::Vector2d p;
  };
  // A requested cell size clamped to the box's larger side, doubled until
  // the grid has at most 2^20 cells.
  double ClampedCell(double cell_size) const;
  // cell_ = cell, the grid's dimensions, cells_ empty.
  void Layout(double cell);
  int CellX(double x) const;
  int CellY(double y) const;
  const std::vector<Item>& Cell(int cx, int cy) const { return cells_[cy * nx_ + cx]; }

  Eigen::Vector2d min_;
  Eigen::Vector2d extent_;
  double cell_;
  int nx_, ny_;
  int count_ = 0;
  int min_id_ = 0, max_id_ = -1;  // over the inserted ids (max < min: none)
  std::vector<std::vector<Item>> cells_;
};

}  // namespace kinoplan

#endif  // KINOPLAN_PLANNING_NEIGHBOR_INDEX_H_
