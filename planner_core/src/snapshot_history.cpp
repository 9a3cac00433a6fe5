#include "alphanav/planner_core/snapshot_history.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace alphanav::planner_core {

CellBox differing_box(const Costmap& a, const Costmap& b) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("differing_box: maps of " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                                " and " + std::to_string(b.width) + "x" + std::to_string(b.height) + " cells");
  CellBox box;
  const auto w = static_cast<std::size_t>(a.width);
  for (int y = 0; y < a.height; ++y) {
    const std::uint8_t* ra = a.cells.data() + static_cast<std::size_t>(y) * w;
    const std::uint8_t* rb = b.cells.data() + static_cast<std::size_t>(y) * w;
    if (std::memcmp(ra, rb, w) == 0) continue;
    int first = 0, last = a.width - 1;
    while (ra[first] == rb[first]) ++first;
    while (ra[last] == rb[last]) --last;
    if (box.empty()) {
      box = {first, y, last, y};
    } else {
      box.x0 = std::min(box.x0, first);
      box.x1 = std::max(box.x1, last);
      box.y1 = y;
    }
  }
  return box;
}

CellBox box_union(const CellBox& a, const CellBox& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

SnapshotHistory::SnapshotHistory(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {}

void SnapshotHistory::add(std::uint64_t revision, const CellBox& window) {
  if (!entries_.empty() && revision <= entries_.back().revision)
    throw std::invalid_argument("snapshot revision " + std::to_string(revision) + " does not follow " +
                                std::to_string(entries_.back().revision));
  entries_.push_back({revision, window});
  while (entries_.size() > capacity_) entries_.pop_front();
}

std::deque<SnapshotHistory::Entry>::const_iterator SnapshotHistory::find(std::uint64_t revision) const {
  const auto it = std::lower_bound(entries_.begin(), entries_.end(), revision,
                                   [](const Entry& e, std::uint64_t r) { return e.revision < r; });
  return it != entries_.end() && it->revision == revision ? it : entries_.end();
}

bool SnapshotHistory::knows(std::uint64_t base) const {
  return find(base) != entries_.end();
}

SnapshotChange SnapshotHistory::since(std::optional<std::uint64_t> base) const {
  if (entries_.empty()) throw std::logic_error("SnapshotHistory::since: no snapshot added yet");
  const std::uint64_t newest = entries_.back().revision;
  // The base must be kept: its window relates it to an older snapshot, the
  // ones after it relate each to the one before.
  const auto it = base ? find(*base) : entries_.end();
  if (it == entries_.end()) return {newest, newest, {}};
  SnapshotChange change{newest, *base, {}};
  for (auto e = std::next(it); e != entries_.end(); ++e) change.window = box_union(change.window, e->window);
  return change;
}

std::optional<std::uint64_t> SnapshotHistory::newest() const {
  if (entries_.empty()) return std::nullopt;
  return entries_.back().revision;
}

}  // namespace alphanav::planner_core
