// How costs become edge weights (NavFn's translation, as the shared benchmarks
// use): 8-connected moves, no corner cutting, a step into cell v costs
// len · (neutral_cost + cost_factor · c(v)), len 1 or √2. 253/254 are blocked;
// 255 is cost 253 when allow_unknown, else blocked. Leaving a cell never
// depends on its own cost, so a robot standing in an obstacle can get out.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "alphanav/planner_core/costmap.hpp"

namespace alphanav::planner_core {

constexpr double kSqrt2 = 1.4142135623730950488;

/// The octile distance between two cells as its steps: the shortest
/// 8-connected route on an empty grid takes `diagonal` diagonal steps and
/// `straight` cardinal ones. Every planner's heuristic is built from it.
struct OctileSteps {
  int straight;
  int diagonal;
};
inline OctileSteps octile_steps(Cell a, Cell b) {
  const int dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y);
  const int mn = dx < dy ? dx : dy, mx = dx < dy ? dy : dx;
  return {mx - mn, mn};
}
/// The octile distance [cells]: straight + √2 · diagonal.
inline double octile_length(Cell a, Cell b) {
  const OctileSteps s = octile_steps(a, b);
  return s.straight + kSqrt2 * s.diagonal;
}

struct CostModel {
  double neutral_cost = 50.0;  ///< cost of one cell length through free space
  double cost_factor = 0.8;    ///< extra cost per unit of the costmap value
  bool allow_unknown = true;   ///< 255 traversable (as 253) or blocked

  /// Per-cost-value entry weight; infinity = blocked. Built once per model.
  std::array<double, 256> weights() const {
    std::array<double, 256> w{};
    for (int c = 0; c < 256; ++c) {
      if (c == cost::kInscribed || c == cost::kLethal || (c == cost::kUnknown && !allow_unknown)) {
        w[static_cast<std::size_t>(c)] = INFINITY;
      } else {
        const int eff = c == cost::kUnknown ? cost::kInscribed : c;
        w[static_cast<std::size_t>(c)] = neutral_cost + cost_factor * eff;
      }
    }
    return w;
  }
  /// Admissible, consistent heuristic between cells: neutral_cost · octile.
  double heuristic(Cell a, Cell b) const { return neutral_cost * octile_length(a, b); }
  bool operator==(const CostModel& o) const {
    return neutral_cost == o.neutral_cost && cost_factor == o.cost_factor && allow_unknown == o.allow_unknown;
  }
};

/// The 8 moves, cardinal first; diagonal k (4..7) needs sides kSide[k][0..1].
struct Moves {
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  static constexpr double kLen[8] = {1, 1, 1, 1, kSqrt2, kSqrt2, kSqrt2, kSqrt2};
};

}  // namespace alphanav::planner_core
