// D* Lite's exact costs, shared by its parts (the field, the deferred changes,
// the kept field path, the guided search).
//
// Every step weight is an integer number of 1/scale units (scale 5 for
// NavFn's 50 + 0.8·c), so a cost is a + b·√2 with integers a (cardinal steps)
// and b (diagonal steps), packed in one uint64. Two paths of equal cost then
// have bit-equal values: no rounding noise for a search to re-expand on, or
// for a repair to mistake for a cost increase and propagate. Values are
// ordered by double(a) + double(b)·√2, which orders distinct values correctly
// while a, b < 2^24 (their gap, ≥ 1/(2√2·b), dwarfs one rounding) and to
// within a rounding beyond. Compiled with -ffp-contract=off (planner_core's
// CMakeLists): a fused multiply-add in some places and not others would break
// "equal costs, equal doubles".
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "alphanav/planner_core/cost_model.hpp"
#include "alphanav/planner_core/costmap.hpp"
#include "alphanav/planner_core/errors.hpp"
#include "alphanav/planner_core/grid_moves.hpp"
#include "alphanav/planner_core/zeroed_array.hpp"

// Inlined into the loops (GCC declined on its own: each was a call per edge
// in the profile).
#define ALPHANAV_HOT [[gnu::always_inline]] inline
// The same for a lambda handed to a grid_moves.hpp loop (after its parameter list).
#define ALPHANAV_LAMBDA_HOT __attribute__((always_inline))

namespace alphanav::planner_core::dstar {

/// a + b·√2 in 1/scale units: a in the low, b in the high 32 bits.
using Value = std::uint64_t;
inline constexpr Value kInf = ~Value{0};

/// The value as a double [1/scale units]; ∞ for kInf.
ALPHANAV_HOT double value(Value v) {
  if (v == kInf) return INFINITY;
  return static_cast<double>(static_cast<std::uint32_t>(v)) + static_cast<double>(v >> 32) * kSqrt2;
}

inline std::string cell_text(Cell c) {
  return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
}

/// A CostModel's weights in exact units.
class ExactCosts {
 public:
  /// Throws std::invalid_argument if the model's neutral_cost and cost_factor
  /// are not both multiples of 1/1000, or a step weight is too large.
  explicit ExactCosts(const CostModel& model);

  /// [CostModel units] per unit: a value / scale() is a cost.
  double scale() const { return scale_; }
  /// The CostModel's entry weight by cost value (∞ = blocked), for GridView.
  const std::array<double, 256>& weights() const { return weights_; }
  detail::GridView view(const Costmap& costs) const {
    return {costs.cells.data(), weights_.data(), costs.width, costs.height};
  }

  /// a + b; kInf if either is. Throws InvalidMap past the exact range.
  ALPHANAV_HOT Value add(Value a, Value b) const {
    if (a == kInf || b == kInf) return kInf;
    const Value sum = a + b;
    // A value's a and b stay below 2^31, so adding two never carries between them.
    if ((sum & 0x8000000080000000ULL) != 0) throw_overflow();
    return sum;
  }
  /// The step into cell `into` on `costs`: its entry weight, on a diagonal times √2.
  ALPHANAV_HOT Value step(const Costmap& costs, std::uint32_t into, bool diagonal) const {
    const Value w = units_[costs.cells[into]];
    return diagonal ? w << 32 : w;
  }
  /// neutral_cost · octile distance: the consistent heuristic, exactly.
  ALPHANAV_HOT Value heuristic(Cell a, Cell b) const {
    const OctileSteps steps = octile_steps(a, b);
    return neutral_units_ * static_cast<Value>(steps.straight) +
           ((neutral_units_ * static_cast<Value>(steps.diagonal)) << 32);
  }

 private:
  [[noreturn]] void throw_overflow() const;
  std::array<double, 256> weights_;
  std::array<std::uint32_t, 256> units_{};  // entry weight in 1/scale units by cost value
  double scale_ = 1.0;
  std::uint32_t neutral_units_ = 0;
};

/// One byte per cell, shared by the parts that flag cells (one array, so a
/// change's bookkeeping touches one cache line per cell): kDeferred is
/// DeferredChanges', kFieldPathCell and kFieldPathCorner FieldPathCache's.
struct CellFlags {
  static constexpr std::uint8_t kDeferred = 1;         // listed as deferred
  static constexpr std::uint8_t kFieldPathCell = 2;    // on the kept field path
  static constexpr std::uint8_t kFieldPathCorner = 4;  // a corner of one of its diagonal steps
  static constexpr std::uint8_t kOnFieldPath = kFieldPathCell | kFieldPathCorner;
  ZeroedArray<std::uint8_t> bits;  // zero pages until touched
  void clear(std::uint32_t cell, std::uint8_t flags) { bits[cell] &= static_cast<std::uint8_t>(~flags); }
};

}  // namespace alphanav::planner_core::dstar
