// D* Lite (Koenig & Likhachev 2002, the optimized version of Fig. 4): a
// backward search from the goal that, when cell costs change or the robot
// moves, repairs only the vertices whose cost-to-goal the change can affect.
//
//   plan(map, start, goal)       from scratch (takes a copy of the costs)
//   update(changes, new_start)   apply changed cells, move the start, repair
//   path()                       argmin(c + g) from the start, ≤ cells steps
//
// Keys are [min(g, rhs) + h(start, s) + km; min(g, rhs)], km accumulating the
// heuristic distance the start moved. Infinity saturates (IEEE inf + c = inf).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "alphanav/planner_core/indexed_heap.hpp"
#include "alphanav/planner_core/planner.hpp"

namespace alphanav::planner_core {

/// A cell whose cost changed: its index and its new cost.
struct CellChange {
  std::uint32_t index;
  std::uint8_t cost;
};

class DStarLite : public Planner {
 public:
  explicit DStarLite(CostModel model = {});
  Algorithm algorithm() const override { return Algorithm::kDStarLite; }

  GridPath plan(const Costmap& map, Cell start, Cell goal) override;
  /// Repairs after `changes` (new costs) and a start move; requires a previous
  /// plan(). Throws StartOutsideMap, NoPath, Timeout; stats() counts this repair.
  GridPath update(const std::vector<CellChange>& changes, Cell new_start);
  /// update() in its two phases, for callers that time them separately:
  /// apply() records the changes and the start move, repair() searches.
  void apply(const std::vector<CellChange>& changes, Cell new_start);
  void repair() { compute_shortest_path(); }
  /// Extracts the path from the current start; throws NoPath.
  GridPath path() const;

  bool has_plan() const { return planned_; }
  Cell goal() const { return goal_; }
  Cell start() const { return start_; }
  /// The costs the current search is consistent with.
  const Costmap& costs() const { return map_; }

 private:
  // One record per cell: what an expansion reads and writes sits together.
  struct Node {
    double g;
    double rhs;
    std::uint32_t stamp;  // == search_id_: g/rhs valid, else both infinity
  };
  static_assert(sizeof(Node) == 24, "Node must pack to 24 bytes");
  // Heap positions live apart from the nodes: every sift step writes some,
  // and a compact array keeps those writes in cache.
  std::vector<std::int32_t> pos_;

  Key key(const Node& n, int x, int y) const;
  Node& touch(std::uint32_t s);
  void update_vertex(std::uint32_t s, const Node& n, int x, int y);
  double min_successor(std::uint32_t s, int x, int y) const;
  void compute_shortest_path();
  double g(std::uint32_t s) const { return nodes_[s].stamp == search_id_ ? nodes_[s].g : INFINITY; }
  double rhs(std::uint32_t s) const { return nodes_[s].stamp == search_id_ ? nodes_[s].rhs : INFINITY; }

  Costmap map_;
  Cell start_, goal_;
  std::uint32_t s_start_ = 0, s_goal_ = 0;
  Cell last_;
  double km_ = 0.0;
  bool planned_ = false;
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> mark_;  // dedup of affected vertices per update
  std::uint32_t search_id_ = 0, mark_id_ = 0;
  IndexedHeap open_;
  std::vector<std::uint32_t> affected_;
};

}  // namespace alphanav::planner_core
