// D* Lite's per-edge arithmetic, shared by its two files (the repair and the
// guided search). Private: included only by them.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "alphanav/planner_core/dstar_lite.hpp"

// Inlined into the loops (GCC declined on its own: each was a call per edge
// in the profile).
#define ALPHANAV_HOT [[gnu::always_inline]] inline

namespace alphanav::planner_core {

namespace dstar_detail {
// A value's a and b stay below 2^31, so adding two never carries between them.
inline constexpr std::uint64_t kTopBits = 0x8000000080000000ULL;
[[noreturn]] inline void throw_overflow(double scale) {
  throw InvalidMap("path costs on this map exceed D* Lite's exact range (2^31 units of 1/" +
                   std::to_string(static_cast<int>(scale)) + ")");
}

inline std::string cell_text(Cell c) {
  return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
}

}  // namespace dstar_detail

ALPHANAV_HOT double DStarLite::value(Value v) {
  if (v == kInf) return INFINITY;
  return static_cast<double>(static_cast<std::uint32_t>(v)) + static_cast<double>(v >> 32) * kSqrt2;
}

ALPHANAV_HOT DStarLite::Value DStarLite::add(Value a, Value b) const {
  if (a == kInf || b == kInf) return kInf;
  const Value sum = a + b;
  if ((sum & dstar_detail::kTopBits) != 0) dstar_detail::throw_overflow(scale_);
  return sum;
}

ALPHANAV_HOT DStarLite::Value DStarLite::step(std::uint32_t into, bool diagonal) const {
  const Value w = units_[map_.cells[into]];
  return diagonal ? w << 32 : w;
}

// The same step on the current costs (the guided search's).
ALPHANAV_HOT DStarLite::Value DStarLite::step_now(std::uint32_t into, bool diagonal) const {
  const Value w = units_[current_.cells[into]];
  return diagonal ? w << 32 : w;
}

ALPHANAV_HOT DStarLite::Value DStarLite::heuristic(Cell a, Cell b) const {
  const OctileSteps steps = octile_steps(a, b);
  return neutral_units_ * static_cast<Value>(steps.straight) +
         ((neutral_units_ * static_cast<Value>(steps.diagonal)) << 32);
}

ALPHANAV_HOT Key DStarLite::key(const Node& n, int x, int y) const {
  Value m = kInf;
  if (n.stamp == search_id_) m = value(n.g) <= value(n.rhs) ? n.g : n.rhs;
  if (m == kInf) return {INFINITY, INFINITY};
  const Value h = heuristic(start_, {x, y});
  // k1 rounds once, from exact integers: equal sums give equal keys.
  const std::int64_t a =
      static_cast<std::int64_t>(m & 0xffffffffu) + static_cast<std::int64_t>(h & 0xffffffffu) + km_a_;
  const std::int64_t b = static_cast<std::int64_t>(m >> 32) + static_cast<std::int64_t>(h >> 32) + km_b_;
  return {static_cast<double>(a) + static_cast<double>(b) * kSqrt2, value(m)};
}

}  // namespace alphanav::planner_core
