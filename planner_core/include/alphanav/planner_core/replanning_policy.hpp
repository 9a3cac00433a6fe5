// The seed paper's Algorithm 1 as a pure class: on each request decide whether
// to plan from scratch, repair with only the changed cells, or reuse the rest
// of the previous path.
//
//   goal changed / map geometry changed / first request / policy "always"
//       → plan from scratch                                  (reason kInitial)
//   cells with |new − used| > diff_threshold
//       → D* Lite: feed exactly those cells (and the smaller changes in
//         their fringe), move start, repair (kReplan): its field takes the
//         lowered costs, its guided search answers on top of it
//         A*/Dijkstra: plan from scratch on the updated costs (kReplan)
//   nothing changed, robot within path_deviation_tolerance of the path
//       → the previous path from the waypoint closest to the robot (kReuse)
//   nothing changed, robot off the path → plan from the new start (kDeviation)
//
// "used" is what the planner last planned on, not the previous message: a
// slow drift below the threshold accumulates until it shows.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "alphanav/planner_core/incremental_planner.hpp"
#include "alphanav/planner_core/planner.hpp"
#include "alphanav/planner_core/snapshot_history.hpp"

namespace alphanav::planner_core {

enum class Reason { kInitial, kReplan, kReuse, kDeviation, kError };
const char* reason_name(Reason r);

struct PolicyConfig {
  Algorithm algorithm = Algorithm::kDStarLite;
  bool always_plan = false;               ///< policy "always": from scratch on every request
  int diff_threshold = 0;                 ///< [cost units] a cell changed when |new − used| > this
  double path_deviation_tolerance = 0.5;  ///< [m]
  /// Once a change above the threshold triggers a replan, also feed the cells
  /// near it that differ by less (its fringe, catch_up_radius), so the
  /// repaired path is exact on the costmap around the change. false feeds
  /// only the cells above the threshold (the paper's rule, planning on a
  /// slightly stale picture of the change's soft edge too).
  bool catch_up_below_threshold = true;
  /// [m] How far from a cell past the threshold the catch-up reaches: the
  /// fringe of a real change. Set it to the costmap's inflation_radius: every
  /// cost a new obstacle changes lies within that of the obstacle's own cells,
  /// which pass any threshold below lethal. Noise farther away stays unfed
  /// (the used costs stay within the threshold of the snapshot there, and a
  /// path is optimal on the used costs). Negative: the whole map, every cell
  /// that differs (the path exact on the snapshot itself; dear on a noisy
  /// costmap, where the noise's lowered costs all go through D* Lite's own
  /// repair: README, "On a noisy costmap").
  double catch_up_radius = 0.7;
  /// D* Lite repairs are usually far cheaper than a new search, but a change
  /// near the goal can cascade through most of the search tree. A repair that
  /// expands more than this many times the vertices of the last from-scratch
  /// plan is abandoned for a new plan (0: never), bounding the worst case.
  double repair_budget = 1.0;
  /// D* Lite answers a change that only raises costs with its guided search
  /// (a forward A* on the field's cost-to-goal) instead of repairing the field.
  bool guided_repair = true;
  /// repair_budget for the guided search. Its expansions stay below a new A*
  /// search's (its heuristic dominates the octile one), so finishing it is
  /// cheaper than the new plan; but the new plan renews the field, and the
  /// next change then finds it exact. Larger budgets (0: never) trade the
  /// percentiles for total event time (`bench replan --guided-budget`; README).
  double guided_budget = 1.0;
  /// D* Lite's first search covers paths up to this fraction dearer than the
  /// optimum (DStarLite::set_field_margin): slower first plans, faster repairs
  /// (the default's trade, measured with `bench replan --field-margin`, is in
  /// the README's planner_server parameters).
  double field_margin = 0.003;
  CostModel model;
  SearchLimits limits;
};

struct PolicyStats {
  Reason reason = Reason::kInitial;
  ErrorCode error = ErrorCode::kNone;
  std::string error_message;
  std::size_t changed_cells = 0;   ///< cells with |new − used| > diff_threshold
  std::size_t compared_cells = 0;  ///< cells the diff read: the map, or the window a SnapshotChange gave
  std::size_t fed_cells = 0;       ///< cells given to the planner (≥ changed_cells with catch-up)
  bool fallback = false;           ///< the repair exceeded repair_budget and was replaced by a new plan
  bool guided = false;             ///< D* Lite answered with its guided search (last_repair_guided)
  std::size_t expanded = 0;
  std::size_t updated = 0;
  double diff_us = 0, update_us = 0, search_us = 0, extract_us = 0;  ///< [µs]
  double path_cost = 0.0;                                            ///< CostModel units; 0 on error
  double path_length = 0.0;                                          ///< [m]
  double total_us() const { return diff_us + update_us + search_us + extract_us; }
};

struct PolicyResult {
  GridPath path;  ///< empty on error
  PolicyStats stats;
};

class ReplanningPolicy {
 public:
  explicit ReplanningPolicy(PolicyConfig config);
  /// One planning request on a costmap snapshot. `goal_tolerance` [m] as
  /// GetPlan's tolerance. Never throws PlannerError: errors come back in
  /// stats (reason kError) with an empty path, and the next request starts over.
  ///
  /// `change` (optional) is what the snapshot's producer knows: it is
  /// revision change->revision and equals change->base_revision outside
  /// change->window. When the base is exact_revision(), the used costs equal
  /// the snapshot outside the window, and the diff reads only the window;
  /// otherwise it reads the whole map. A wrong window is a wrong answer: it
  /// must hold every cell that differs.
  ///
  /// `cancel` (optional) is asked by this request's searches instead of
  /// config.limits.cancel (an action's goal canceled mid-plan); a search it
  /// stops is error kCancelled, and the next request starts over.
  PolicyResult request(const Costmap& map, Cell start, Cell goal, double goal_tolerance = 0.0,
                       const SnapshotChange* change = nullptr, const CancelCheck* cancel = nullptr);
  /// Forgets the previous request (next one plans from scratch).
  void reset();
  /// The revision of the snapshot the used costs equal byte for byte, but
  /// for the noise a fringe's catch-up left out (in a box the policy keeps and
  /// reads again): the last one planned on from scratch or caught up with
  /// (catch_up_below_threshold, or threshold 0) that came with a
  /// SnapshotChange. nullopt when none.
  std::optional<std::uint64_t> exact_revision() const { return exact_revision_; }
  const PolicyConfig& config() const { return config_; }
  /// The costs the last plan used (empty before the first).
  const Costmap& used() const { return used_; }

 private:
  // `limits`: this request's (the configured ones with its cancel check).
  PolicyResult plan_from_scratch(const Costmap& map, Cell start, Cell goal, Reason reason, PolicyStats stats,
                                 const SearchLimits& limits);
  PolicyResult replan(Cell start, Reason reason, const std::vector<CellChange>& changes, PolicyStats stats,
                      const SearchLimits& limits);
  /// The number of cells in `box` differing by more than `threshold` from the
  /// used costs; `out` gets those cells, or, with `catch_up` and any such
  /// cell, every cell that differs in their fringe (catch_up_radius; a
  /// negative one: the whole box). Sets unfed_ when it feeds.
  std::size_t diff(const Costmap& map, const CellBox& box, int threshold, bool catch_up, std::vector<CellChange>& out);
  /// The catch-up of the fringe: appends to `out` the cells of the differing
  /// chunks (pending_chunks_) that differ by 1..threshold and lie within
  /// `radius` [cells] of a cell `out` holds (one past the threshold); unfed_
  /// gets the box of what differs and is left out.
  void catch_up_fringe(const Costmap& map, int threshold, int radius, std::vector<CellChange>& out);
  void finish(PolicyResult& result, double resolution);
  /// Keeps `path` as the one to reuse, with its cost from every waypoint on.
  void remember(const GridPath& path);

  /// The one planner, whichever kind it is.
  Planner& planner() { return incremental_ ? *incremental_ : *from_scratch_; }

  PolicyConfig config_;
  // Exactly one is set: a planner that repairs (D* Lite) or one that plans anew.
  std::unique_ptr<IncrementalPlanner> incremental_;
  std::unique_ptr<Planner> from_scratch_;
  bool has_previous_ = false;
  Costmap used_;
  Cell goal_{};
  GridPath previous_;
  std::vector<double> remaining_cost_;  // cost from previous_.cells[i] to the goal
  std::size_t progress_ = 0;            // index in previous_ the robot was last matched to
  std::size_t scratch_expansions_ = 0;  // of the last from-scratch plan
  std::vector<CellChange> changes_;
  bool identical_ = false;                  // the last diff found no byte differing
  std::vector<int> row_lo_, row_hi_;        // per row: the fringe's x extent [cells] (lo > hi: none)
  std::vector<int> change_lo_, change_hi_;  // per row: the x extent of the cells past the threshold
  // [begin, end) of the last diff's chunks that differ, but only below the threshold
  std::vector<std::pair<std::size_t, std::size_t>> pending_chunks_;
  std::optional<std::uint64_t> exact_revision_;
  // Where the used costs may differ from exact_revision_'s snapshot: the
  // noise the fringe's catch-up left out (empty: nowhere).
  CellBox unfed_;
};

}  // namespace alphanav::planner_core
