// The changes D* Lite has not fed to its field yet: the current costs, and
// the cells where they may differ from the field's. Increases wait here while
// the guided search answers them; a cost that falls below the field's leaves
// for the field at once (flush_lowered), and everything does when the guided
// repair is off (flush).
#pragma once

#include <cstdint>
#include <vector>

#include "alphanav/planner_core/dstar_lite/exact_costs.hpp"
#include "alphanav/planner_core/incremental_planner.hpp"

namespace alphanav::planner_core::dstar {

class DeferredChanges {
 public:
  explicit DeferredChanges(const ExactCosts& exact) : exact_(exact) {}

  /// Starts over from `map` (the field's new costs): nothing deferred.
  void reset(const Costmap& map, CellFlags& flags);
  /// Writes `changes` into the current costs and lists each cell that now
  /// differs from `field_costs` (once). A change on a cell flagged with any of
  /// `watch` goes into `watched` too (cleared first). Cannot throw.
  void record(const std::vector<CellChange>& changes, const Costmap& field_costs, CellFlags& flags, std::uint8_t watch,
              std::vector<std::uint32_t>& watched);
  /// Every deferred cell's current cost that differs from `field_costs`, for
  /// the field to take; nothing is deferred after.
  const std::vector<CellChange>& flush(const Costmap& field_costs, CellFlags& flags);
  /// The deferred cells whose current entry weight is below the field's (a
  /// cost that fell, or a blocked cell that opened), for the field to take;
  /// the rest stay deferred (costs at least the field's: a lower bound still).
  const std::vector<CellChange>& flush_lowered(const Costmap& field_costs, CellFlags& flags);

  bool empty() const { return deferred_.empty(); }
  /// The current costs: the field's with every deferred change applied.
  const Costmap& costs() const { return current_; }
  /// Whether the field's step from (ux, uy) into v at (vx, vy) costs the same
  /// on the current costs: v not changed, and a diagonal's corner cells free now.
  ALPHANAV_HOT bool step_intact(const Costmap& field_costs, int ux, int uy, std::uint32_t v, int vx, int vy) const {
    if (current_.cells[v] != field_costs.cells[v]) return false;
    const detail::GridView now = exact_.view(current_);
    const auto width = static_cast<std::int64_t>(current_.width);
    return ux == vx || uy == vy || (now.free(std::int64_t{uy} * width + vx) && now.free(std::int64_t{vy} * width + ux));
  }

 private:
  ExactCosts exact_;
  Costmap current_;
  std::vector<std::uint32_t> deferred_;  // cells where current_ may differ from the field's
  std::vector<CellChange> flush_;
};

}  // namespace alphanav::planner_core::dstar
