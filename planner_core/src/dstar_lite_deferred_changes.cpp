#include "alphanav/planner_core/dstar_lite/deferred_changes.hpp"

namespace alphanav::planner_core::dstar {

void DeferredChanges::reset(const Costmap& map, CellFlags& flags) {
  current_ = map;
  for (const std::uint32_t i : deferred_) flags.clear(i, CellFlags::kDeferred);
  deferred_.clear();
}

void DeferredChanges::record(const std::vector<CellChange>& changes, const Costmap& field_costs, CellFlags& flags,
                             std::uint8_t watch, std::vector<std::uint32_t>& watched) {
  watched.clear();
  // An event's changes are a box of rows: each row's lines in three arrays
  // are cold misses, which a prefetch some changes ahead overlaps.
  constexpr std::size_t kAhead = 48;
  for (std::size_t k = 0; k < changes.size(); ++k) {
    const CellChange& change = changes[k];
    if (k + kAhead < changes.size()) {
      const std::uint32_t ahead = changes[k + kAhead].index;
      __builtin_prefetch(&current_.cells[ahead], 1);
      __builtin_prefetch(&field_costs.cells[ahead], 0);
      __builtin_prefetch(&flags.bits[ahead], 1);
    }
    current_.cells[change.index] = change.cost;
    std::uint8_t& cell_flags = flags.bits[change.index];
    if ((cell_flags & watch) != 0) watched.push_back(change.index);
    if (change.cost != field_costs.cells[change.index] && (cell_flags & CellFlags::kDeferred) == 0) {
      cell_flags |= CellFlags::kDeferred;  // once: a cell that keeps changing is listed once
      deferred_.push_back(change.index);
    }
  }
}

const std::vector<CellChange>& DeferredChanges::flush(const Costmap& field_costs, CellFlags& flags) {
  flush_.clear();
  for (const std::uint32_t i : deferred_) {
    flags.clear(i, CellFlags::kDeferred);
    if (field_costs.cells[i] == current_.cells[i]) continue;
    flush_.push_back({i, current_.cells[i]});
  }
  deferred_.clear();
  return flush_;
}

const std::vector<CellChange>& DeferredChanges::flush_lowered(const Costmap& field_costs, CellFlags& flags) {
  flush_.clear();
  const auto& weights = exact_.weights();
  std::size_t kept = 0;
  for (const std::uint32_t i : deferred_) {
    const std::uint8_t now = current_.cells[i], field = field_costs.cells[i];
    if (now != field && !(weights[now] < weights[field])) {
      deferred_[kept++] = i;  // dearer (or as dear) than the field holds: still deferred
      continue;
    }
    flags.clear(i, CellFlags::kDeferred);
    if (now != field) flush_.push_back({i, now});
  }
  deferred_.resize(kept);
  return flush_;
}

}  // namespace alphanav::planner_core::dstar
