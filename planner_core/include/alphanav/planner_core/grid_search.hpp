// One best-first (A*) search on the grid, shared by AStarPlanner (A* and
// Dijkstra), cost_to_goal (Dijkstra backward over the whole map) and D* Lite's
// guided search. As nav2_smac_planner's AStarAlgorithm<NodeT>, the search is a
// template over what differs between them, so the loop is compiled once per
// user with every per-edge call inlined (no std::function, no virtual call).
//
// A Space (the template argument) provides:
//
//   using Cost;                                 g's type (double, or D* Lite's exact value)
//   static constexpr Cost kInfinity;
//   int width() const;                          [cells] to split a vertex into x, y
//   template <class F> void for_each_move(std::uint32_t u, int x, int y, F&& f) const;
//       f(v, step, vx, vy) for every move out of u at (x, y): step its cost
//   Cost add(Cost g, Cost step) const;
//   bool better(Cost a, Cost b) const;          a < b (b may be kInfinity)
//   Key key(Cost g, std::uint32_t v, int x, int y);   v's place in the open list
//       (k1 = f = g + h; k1 = ∞: v is not queued, it cannot reach the goal)
//   bool is_goal(std::uint32_t u, int x, int y);      asked of each vertex popped
//
// The heuristic must be consistent: a vertex is closed when popped and never
// reopened.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "alphanav/planner_core/costmap.hpp"
#include "alphanav/planner_core/indexed_heap.hpp"
#include "alphanav/planner_core/planner.hpp"
#include "alphanav/planner_core/zeroed_array.hpp"

namespace alphanav::planner_core {

/// One vertex of a search: what an expansion reads and writes, in 16 bytes.
/// All zero bytes: not reached by any search (stamps start at 1).
template <class Cost>
struct SearchNode {
  Cost g;                // from the search's start [the Space's cost units]
  std::uint32_t parent;  // the vertex g came through (valid once g is finite)
  std::uint32_t stamp;   // (search id << kFlagBits) | flags; another id: not reached yet
};

/// The per-cell state of one search at a time, reused across searches: each
/// is stamped with its id, so a search costs O(cells it touches), not O(map).
template <class Cost>
class GridSearchState {
 public:
  /// Flag bits of a node's stamp: kClosed is the search's; the others are for
  /// the user (D* Lite's guided search caches a test per vertex in them).
  static constexpr std::uint32_t kClosed = 1;
  static constexpr unsigned kFlagBits = 3;
  static constexpr std::uint32_t kMaxSearchId = (1u << (32 - kFlagBits)) - 1;

  /// Starts a new search over `cells` vertices; g of each is `infinity` until
  /// touched. (Re)allocates only when the map's size changed, as zero pages
  /// (zeroed_array.hpp): the first search faults in only what it reaches. With
  /// `record_touched`, touched() lists every vertex the search reaches (for a
  /// user that hands the search's result on, as D* Lite's first search does).
  void prepare(std::size_t cells, Cost infinity, bool record_touched = false) {
    record_touched_ = record_touched;
    touched_.clear();
    if (nodes_.size() != cells || pos_.size() != cells) {
      open_.clear();
      open_.rebind({nullptr});
      try {
        nodes_.reset(cells);
        pos_.reset(cells);
      } catch (...) {
        nodes_.reset(0);  // nothing half-made: the next prepare() allocates both again
        pos_.reset(0);
        throw;
      }
      open_.rebind({pos_.data()});
      search_id_ = 0;
    }
    infinity_ = infinity;
    open_.clear();
    if (++search_id_ > kMaxSearchId) {  // wrapped: stamps are ambiguous, clear once
      for (auto& n : nodes_) n.stamp = 0;
      search_id_ = 1;
    }
  }
  /// This search's node of v: g = infinity and no flags if v was not reached yet.
  SearchNode<Cost>& touch(std::uint32_t v) {
    SearchNode<Cost>& n = nodes_[v];
    if ((n.stamp >> kFlagBits) != search_id_) {
      n.stamp = search_id_ << kFlagBits;
      n.g = infinity_;
      if (record_touched_) touched_.push_back(v);
    }
    return n;
  }
  /// The vertices this search reached, in the order it reached them (empty
  /// unless prepare()d with record_touched).
  const std::vector<std::uint32_t>& touched() const { return touched_; }
  /// Whether this search reached v (else v's node is another search's).
  bool reached(std::uint32_t v) const { return (nodes_[v].stamp >> kFlagBits) == search_id_; }
  SearchNode<Cost>& node(std::uint32_t v) { return nodes_[v]; }
  const SearchNode<Cost>& node(std::uint32_t v) const { return nodes_[v]; }
  IndexedHeap& open() { return open_; }
  std::size_t size() const { return nodes_.size(); }

  /// The cells from `from` back along the parents to `to`, in that order
  /// reversed (to first, from last), appended to `out`; `width` [cells] of the map.
  void append_path(std::uint32_t to, std::uint32_t from, int width, std::vector<Cell>& out) const {
    const std::size_t first = out.size();
    const auto w = static_cast<std::uint32_t>(width);
    for (std::uint32_t i = from;; i = nodes_[i].parent) {
      out.push_back({static_cast<int>(i % w), static_cast<int>(i / w)});
      if (i == to) break;
    }
    std::reverse(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
  }

 private:
  ZeroedArray<SearchNode<Cost>> nodes_;
  // Heap positions apart from the nodes: every sift step writes some, and a
  // compact array keeps those writes in cache.
  ZeroedArray<std::int32_t> pos_;
  IndexedHeap open_;
  std::uint32_t search_id_ = 0;
  Cost infinity_{};
  bool record_touched_ = false;
  std::vector<std::uint32_t> touched_;
};

/// Best-first search from `start` (at start_x, start_y) until a popped vertex
/// is_goal() or the open list runs out; `state` must be prepare()d. Returns
/// the goal vertex popped, or `kNoGoal`. Counts in `stats` an expansion per
/// vertex expanded (the goal's pop is not one) and an update per g lowered;
/// `budget` is checked once per expansion (throws Timeout). A start whose key
/// is ∞ is not searched from.
inline constexpr std::uint32_t kNoGoal = ~std::uint32_t{0};

template <class Space>
std::uint32_t best_first_search(Space& space, GridSearchState<typename Space::Cost>& state, std::uint32_t start,
                                int start_x, int start_y, const SearchBudget& budget, SearchStats& stats) {
  using Cost = typename Space::Cost;
  IndexedHeap& open = state.open();
  const auto width = static_cast<std::uint32_t>(space.width());
  {
    SearchNode<Cost>& ns = state.touch(start);
    ns.g = Cost{0};
    const Key ks = space.key(Cost{0}, start, start_x, start_y);
    if (ks.k1 == INFINITY) return kNoGoal;
    open.push(start, ks);
  }
  while (!open.empty()) {
    const std::uint32_t u = open.pop();
    const int ux = static_cast<int>(u % width), uy = static_cast<int>(u / width);
    SearchNode<Cost>& nu = state.node(u);
    nu.stamp |= GridSearchState<Cost>::kClosed;
    if (space.is_goal(u, ux, uy)) return u;
    ++stats.expanded;
    budget.check(stats.expanded);
    const Cost gu = nu.g;
    space.for_each_move(u, ux, uy, [&](std::uint32_t v, Cost step, int vx, int vy) {
      SearchNode<Cost>& nv = state.touch(v);
      if ((nv.stamp & GridSearchState<Cost>::kClosed) != 0) return;
      const Cost gv = space.add(gu, step);
      if (!space.better(gv, nv.g)) return;
      const Key kv = space.key(gv, v, vx, vy);
      if (kv.k1 == INFINITY) return;
      nv.g = gv;
      nv.parent = u;
      ++stats.updated;
      open.push_or_update(v, kv);
    });
  }
  return kNoGoal;
}

}  // namespace alphanav::planner_core
