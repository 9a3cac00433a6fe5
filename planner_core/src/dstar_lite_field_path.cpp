#include "alphanav/planner_core/dstar_lite/field_path.hpp"

namespace alphanav::planner_core::dstar {

void FieldPathCache::forget() {
  marked_.clear();
  version_ = ~std::uint64_t{0};
}

void FieldPathCache::keep(const Field& field, const DeferredChanges& deferred, CellFlags& flags) {
  if (version_ == field.version()) return;
  version_ = field.version();
  for (const std::uint32_t c : marked_) flags.clear(c, CellFlags::kOnFieldPath);
  marked_.clear();
  cells_.clear();
  rest_.clear();
  index_.clear();
  intact_from_ = 0;
  std::vector<Cell>& walked = coords_;
  walked.assign(1, field.start());
  if (field.g(field.start_index()) != kInf) {
    try {
      walk(field, field.start_index(), field.start(), walked);
    } catch (const NoPath&) {
      walked.clear();  // an inconsistent field: nothing to keep, every walk goes step by step
    }
  }
  if (walked.size() <= 1) return;
  const Costmap& costs = field.costs();
  const std::size_t n = walked.size();
  cells_.resize(n);
  rest_.assign(n, 0);
  index_.reserve(n);
  auto mark = [&](std::uint32_t c, std::uint8_t as) {
    if ((flags.bits[c] & CellFlags::kOnFieldPath) == 0) marked_.push_back(c);
    flags.bits[c] |= as;
  };
  for (std::size_t i = 0; i < n; ++i) {
    cells_[i] = static_cast<std::uint32_t>(costs.index(walked[i]));
    index_.emplace(cells_[i], static_cast<std::uint32_t>(i));
    mark(cells_[i], CellFlags::kFieldPathCell);
  }
  for (std::size_t i = n - 1; i-- > 0;) {
    const Cell a = walked[i], b = walked[i + 1];
    const bool diagonal = a.x != b.x && a.y != b.y;
    rest_[i] = exact_.add(rest_[i + 1], exact_.step(costs, cells_[i + 1], diagonal));
    if (diagonal) {  // the corner rule reads these two
      mark(static_cast<std::uint32_t>(costs.index({b.x, a.y})), CellFlags::kFieldPathCorner);
      mark(static_cast<std::uint32_t>(costs.index({a.x, b.y})), CellFlags::kFieldPathCorner);
    }
  }
  // Built on a field with deferred changes: no note_changes() saw them land on it.
  if (!deferred.empty()) scan(field, deferred);
}

void FieldPathCache::scan(const Field& field, const DeferredChanges& deferred) {
  const Costmap& costs = field.costs();
  // A broken step breaks the walk from any earlier vertex.
  intact_from_ = 0;
  for (std::size_t k = cells_.size(); k-- > 1;) {
    const Cell u = costs.cell_of(cells_[k - 1]), v = costs.cell_of(cells_[k]);
    if (!deferred.step_intact(costs, u.x, u.y, cells_[k], v.x, v.y)) {
      intact_from_ = k;
      break;
    }
  }
}

void FieldPathCache::note_changes(const Field& field, const DeferredChanges& deferred, const CellFlags& flags,
                                  const std::vector<std::uint32_t>& hits) {
  // Flags of another field's path: the path is rebuilt, and scanned, when next needed.
  if (version_ != field.version()) return;
  const Costmap& costs = field.costs();
  const Costmap& now = deferred.costs();
  // Only a step into a changed cell, or a diagonal past one that is now
  // blocked (whose other two cells are its 4-neighbours on the path), can
  // break: the corner rule asks only whether a corner is free. A step once broken
  // stays counted broken, even if its cell changes back: a walk then goes on
  // step by step, slower but as exact.
  auto check = [&](std::size_t k) {  // the step cells_[k − 1] → cells_[k]
    if (k == 0 || k >= cells_.size() || k <= intact_from_) return;
    const Cell u = costs.cell_of(cells_[k - 1]), v = costs.cell_of(cells_[k]);
    if (!deferred.step_intact(costs, u.x, u.y, cells_[k], v.x, v.y)) intact_from_ = k;
  };
  auto on_path = [&](std::int64_t c) -> std::int64_t {
    const auto it = index_.find(static_cast<std::uint32_t>(c));
    return it == index_.end() ? -1 : it->second;
  };
  const std::int64_t width = costs.width;
  for (const std::uint32_t c : hits) {
    const std::uint8_t cell_flags = flags.bits[c];
    if ((cell_flags & CellFlags::kFieldPathCell) != 0)
      if (const std::int64_t i = on_path(c); i >= 0) check(static_cast<std::size_t>(i));
    if ((cell_flags & CellFlags::kFieldPathCorner) == 0 || exact_.weights()[now.cells[c]] != INFINITY) continue;
    const Cell at = costs.cell_of(c);
    const std::int64_t around[4] = {at.x + 1 < costs.width ? c + 1 : -1, at.x > 0 ? c - 1 : -1,
                                    at.y + 1 < costs.height ? c + width : -1, at.y > 0 ? c - width : -1};
    for (const std::int64_t neighbour : around) {
      if (neighbour < 0) continue;
      if (const std::int64_t i = on_path(neighbour); i >= 0) {
        check(static_cast<std::size_t>(i));
        check(static_cast<std::size_t>(i) + 1);
      }
    }
  }
}

Value FieldPathCache::walk(const Field& field, std::uint32_t s, Cell c, std::vector<Cell>& out) const {
  const bool cached = version_ == field.version() && !cells_.empty();
  const Costmap& costs = field.costs();
  Value walked = 0;
  for (std::size_t n = 0; s != field.goal_index(); ++n) {
    if (cached) {
      // The field's path from a vertex is a function of the field: from one
      // on the kept path on, it is the kept path.
      if (const auto it = index_.find(s); it != index_.end()) {
        out.insert(out.end(), coords_.begin() + it->second + 1, coords_.end());
        return exact_.add(walked, rest_[it->second]);
      }
    }
    std::uint32_t next = s;
    int nx = c.x, ny = c.y;
    if (n >= costs.size() || !field.next(s, c.x, c.y, next, nx, ny))
      throw NoPath("path extraction from " + cell_text(c) + " did not reach the goal (inconsistent search)");
    walked = exact_.add(walked, exact_.step(costs, next, nx != c.x && ny != c.y));
    s = next;
    c = {nx, ny};
    out.push_back(c);
  }
  return walked;
}

}  // namespace alphanav::planner_core::dstar
