// Where costmap snapshots differ: what a costmap's producer knows (Nav2
// publishes it as the bounds of costmap_updates), kept so the replanning
// policy's diff reads only the cells that may have changed.
//
// Revisions are the producer's numbers for its snapshots, increasing. The
// policy remembers the revision its used costs equal byte for byte
// (ReplanningPolicy::exact_revision); since() answers with the box, relative
// to that revision, outside which the newest snapshot is known equal to it.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>

#include "alphanav/planner_core/costmap.hpp"

namespace alphanav::planner_core {

/// Snapshot `revision` equals snapshot `base_revision` outside `window`.
struct SnapshotChange {
  std::uint64_t revision = 0;
  std::uint64_t base_revision = 0;
  CellBox window;  ///< [cells] inclusive; empty: the two are equal
};

/// The smallest box holding every cell where a and b differ (empty when they
/// are equal). Both must have the same size; throws std::invalid_argument
/// otherwise. Reads both maps once, a row at a time with memcmp.
CellBox differing_box(const Costmap& a, const Costmap& b);
/// The smallest box holding both; an empty box adds nothing.
CellBox box_union(const CellBox& a, const CellBox& b);

class SnapshotHistory {
 public:
  /// Keeps the last `capacity` revisions (older bases get no answer).
  explicit SnapshotHistory(std::size_t capacity = 256);
  /// A new snapshot, differing from the previous one only inside `window`
  /// [cells]. The first snapshot after clear() (or one whose geometry
  /// changed: the caller says so with clear()) has no predecessor: its window
  /// is not used. Throws std::invalid_argument unless revisions increase.
  void add(std::uint64_t revision, const CellBox& window);
  /// How the newest snapshot differs from `base`: the union of the windows
  /// after it. When base is nullopt or not kept, only the newest revision is
  /// known (base_revision = revision, an empty window): the policy then reads
  /// the whole map, and learns the revision. Throws std::logic_error when
  /// nothing was added.
  SnapshotChange since(std::optional<std::uint64_t> base) const;
  /// Whether `base` is kept (since() can relate the newest snapshot to it).
  bool knows(std::uint64_t base) const;
  std::optional<std::uint64_t> newest() const;
  void clear() { entries_.clear(); }

 private:
  struct Entry {
    std::uint64_t revision;
    CellBox window;  // vs the entry before it
  };
  /// The entry of `revision`, or end().
  std::deque<Entry>::const_iterator find(std::uint64_t revision) const;
  std::size_t capacity_;
  std::deque<Entry> entries_;
};

}  // namespace alphanav::planner_core
