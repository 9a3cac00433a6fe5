#include "alphanav/planner_core/dstar_lite.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace alphanav::planner_core {

using dstar::cell_text;
using dstar::CellFlags;

DStarLite::DStarLite(CostModel model)
    : IncrementalPlanner(model),
      exact_(model),
      field_(exact_),
      deferred_(exact_),
      field_path_(exact_),
      guided_(exact_, search_state_) {}

void DStarLite::set_field_margin(double margin) {
  if (!(margin >= 0.0 && margin <= 10.0))
    throw std::invalid_argument("D* Lite field_margin must be in [0, 10] (got " + std::to_string(margin) + ")");
  field_margin_ = margin;
}

void DStarLite::keep_field_path() {
  if (guided_enabled_) field_path_.keep(field_, deferred_, cell_flags_);
}

GridPath DStarLite::plan_from_scratch(const Costmap& map, Cell start, Cell goal, const SearchLimits& limits) {
  check_request(map, start, goal);
  stats_ = {};
  planned_ = false;
  // Nothing deferred from the last plan (its flags cleared while the array
  // still has the old map's size).
  deferred_.reset(map, cell_flags_);
  if (cell_flags_.bits.size() != map.size()) {
    cell_flags_.bits.reset(map.size());
    field_path_.forget();
  }
  guided_next_ = guided_answer_ = field_repair_next_ = false;
  request_start_ = start;
  // On past the start, in key order: the ellipse of paths within the margin.
  field_.plan(map, start, goal, field_margin_, limits, stats_, search_state_);
  planned_ = true;    // a field to repair: a plan() that threw left none
  keep_field_path();  // the path, and what a guided search looks up later
  return path();
}

void DStarLite::repair(const SearchLimits& limits) {
  if (guided_next_) {
    guided_answer_ = true;
    if (field_repair_next_) {
      // One budget for both: the guided search checks the expansions in
      // stats_, which count the repair's too.
      field_.compute(limits, stats_);
      field_repair_next_ = false;
    }
    keep_field_path();
    guided_.search(field_, deferred_, field_path_, request_start_, limits, stats_);
  } else {
    field_.compute(limits, stats_);
    keep_field_path();
  }
}

void DStarLite::apply(const std::vector<CellChange>& changes, Cell new_start) {
  if (!planned_) throw NoPath("D* Lite update() before plan()");
  const Costmap& field_costs = field_.costs();
  if (!field_costs.contains(new_start))
    throw StartOutsideMap("start cell " + cell_text(new_start) + " is outside the map");
  stats_ = {};
  guided_next_ = guided_answer_ = field_repair_next_ = false;
  request_start_ = new_start;
  // Recorded before anything can throw: the current costs and the deferred
  // list stay in step.
  deferred_.record(changes, field_costs, cell_flags_, CellFlags::kOnFieldPath, field_path_hits_);
  // Before anything can throw too: a refused request's changes stay deferred,
  // and the kept path must know the steps they broke.
  field_path_.note_changes(field_, deferred_, cell_flags_, field_path_hits_);
  const Costmap& now = deferred_.costs();
  const std::uint32_t goal = field_.goal_index();
  if (weights_[now.cells[goal]] == INFINITY)
    throw GoalOccupied("the goal cell became blocked (cost " + std::to_string(now.cells[goal]) + ")");
  if (guided_enabled_) {
    // The field takes what got cheaper than it holds, through D* Lite's own
    // repair (a lowering wave from those cells); what got dearer stays
    // deferred. The field's costs are then a lower bound on the current ones
    // again, and the guided search answers on top of the repaired field.
    const std::vector<CellChange>& lowered = deferred_.flush_lowered(field_costs, cell_flags_);
    field_repair_next_ = !lowered.empty();
    if (field_repair_next_) field_.change(lowered, new_start, stats_);
    guided_next_ = true;
    return;
  }
  // The field catches up with every deferred cell.
  field_.change(deferred_.flush(field_costs, cell_flags_), new_start, stats_);
}

double DStarLite::potential(Cell c) const {
  if (!field_.costs().contains(c)) throw std::out_of_range("cell " + cell_text(c) + " is outside the map");
  return dstar::value(field_.g(static_cast<std::uint32_t>(field_.costs().index(c)))) / exact_.scale();
}

GridPath DStarLite::path() const {
  if (guided_answer_) {
    if (guided_.path().cells.empty())
      throw NoPath("no path from " + cell_text(request_start_) + " to " + cell_text(field_.goal()));
    return guided_.path();
  }
  if (field_.g(field_.start_index()) == dstar::kInf)
    throw NoPath("no path from " + cell_text(field_.start()) + " to " + cell_text(field_.goal()));
  GridPath out;
  out.cells.push_back(field_.start());
  out.cost = dstar::value(field_path_.walk(field_, field_.start_index(), field_.start(), out.cells)) / exact_.scale();
  return out;
}

}  // namespace alphanav::planner_core
