// Nav2's inflation (InflationLayer::computeCost) on an exact Euclidean
// distance transform, as shared/benchmarks/nav2_maps/README.md specifies:
//   d = distance [cells] from a cell centre to the nearest LETHAL centre
//   d == 0 → 254;  d·res ≤ inscribed_radius → 253;
//   d ≤ ceil(inflation_radius / res) → (uint8)(252·exp(−csf·(d·res − inscribed)))
//   result = max(old, inflated); UNKNOWN is overwritten only if inflated ≥ 253.
#pragma once

#include <cstdint>
#include <vector>

#include "alphanav/costmap_2d/grid.hpp"

namespace alphanav::costmap_2d {

struct InflationParams {
  double inscribed_radius = 0.22;    ///< [m] robot_radius
  double inflation_radius = 0.7;     ///< [m]
  double cost_scaling_factor = 3.0;  ///< [1/m]
};

class Inflator {
 public:
  /// The cost table holds one entry per squared distance up to the radius: a radius
  /// is capped so that it stays within 16 Mi entries.
  static constexpr int kMaxRadiusCells = 4096;
  /// Throws std::invalid_argument naming the parameter for a non-finite or
  /// non-positive value, or a radius over kMaxRadiusCells cells.
  Inflator(InflationParams params, double resolution);
  /// Inflates the whole of `source` (static + obstacle costs) into `out`.
  void inflate(const Costmap& source, Costmap& out);
  /// Re-inflates only what a change of `source` inside `changed` can affect:
  /// `out` must hold the inflation of the previous source. Returns the box of
  /// `out` that was rewritten.
  CellBox reinflate(const Costmap& source, const CellBox& changed, Costmap& out);
  /// The inflation radius in cells (how far a lethal cell reaches).
  int radius_cells() const { return radius_cells_; }

 private:
  void inflate_region(const Costmap& source, const CellBox& write, Costmap& out);
  std::uint8_t cost_at_sq_distance(std::int64_t d2) const;
  InflationParams params_;
  double resolution_;
  int radius_cells_;
  std::vector<std::uint8_t> table_;            // cost by squared distance, d2 ≤ radius²
  std::vector<std::int64_t> col_, f_, out1d_;  // EDT scratch
  std::vector<int> v_;
  std::vector<double> z_;
  std::vector<std::int64_t> d2_;
};

}  // namespace alphanav::costmap_2d
