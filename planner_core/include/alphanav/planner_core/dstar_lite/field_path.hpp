// The field's path from its start to the goal, kept while the field stays as
// it was (Field::version): walking it would cost a guided search that expands
// nothing a walk of the whole path, twice (the intact test and the path's
// tail), with two cache misses per cell; a lookup is a hash probe per step. Used by the guided search
// only (built only with the guided repair on).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "alphanav/planner_core/dstar_lite/deferred_changes.hpp"
#include "alphanav/planner_core/dstar_lite/exact_costs.hpp"
#include "alphanav/planner_core/dstar_lite/field.hpp"

namespace alphanav::planner_core::dstar {

class FieldPathCache {
 public:
  explicit FieldPathCache(const ExactCosts& exact) : exact_(exact) {}

  /// Forgets the kept path and its flags (for a new flag array, all clear).
  void forget();
  /// Walks (once per field version) the field's path from its start to the
  /// goal and flags its cells and diagonals' corners; checks it against the
  /// deferred changes when built on a field that has some.
  void keep(const Field& field, const DeferredChanges& deferred, CellFlags& flags);
  /// After DeferredChanges::record(): the kept path's steps that `hits` (the
  /// changes on cells it flagged, CellFlags::kOnFieldPath) broke.
  void note_changes(const Field& field, const DeferredChanges& deferred, const CellFlags& flags,
                    const std::vector<std::uint32_t>& hits);
  /// Whether vertex s is on the kept path; if so, `intact` says whether the
  /// field's path from it crosses no deferred change.
  bool find(std::uint32_t s, bool& intact) const {
    const auto it = index_.find(s);
    if (it == index_.end()) return false;
    intact = it->second >= intact_from_;
    return true;
  }
  /// Appends the field's path from s (at c) to the goal to `out` (s itself
  /// not), through the kept one where they meet; returns its cost on the
  /// field's costs. Throws NoPath if the field's path does not reach the goal.
  Value walk(const Field& field, std::uint32_t s, Cell c, std::vector<Cell>& out) const;

 private:
  /// The test the guided search's intact() makes, step by step: sets intact_from_.
  void scan(const Field& field, const DeferredChanges& deferred);

  ExactCosts exact_;
  std::uint64_t version_ = ~std::uint64_t{0};               // the field's version it was walked on
  std::vector<std::uint32_t> cells_;                        // the field's start … the goal
  std::vector<Value> rest_;                                 // cost on the field's costs from cells_[i] to the goal
  std::unordered_map<std::uint32_t, std::uint32_t> index_;  // vertex → i
  // The walk from cells_[i] is intact iff i >= intact_from_: kept up to date
  // by note_changes() from the changes on cells it flagged.
  std::size_t intact_from_ = 0;
  std::vector<std::uint32_t> marked_;  // cells flagged kOnFieldPath
  std::vector<Cell> coords_;           // cells_' coordinates (built by the walk, so no division per cell)
};

}  // namespace alphanav::planner_core::dstar
