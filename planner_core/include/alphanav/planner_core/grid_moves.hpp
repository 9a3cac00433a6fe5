// Successor and predecessor enumeration on the 8-connected, no-corner-cutting
// grid. Inlined into the searches: these loops are where the time goes, so
// they take the cell's coordinates and hand out the neighbour's (no division).
#pragma once

#include <cmath>
#include <cstdint>

#include "alphanav/planner_core/cost_model.hpp"

namespace alphanav::planner_core::detail {

struct GridView {
  const std::uint8_t* costs;
  const double* weights;  // entry weight by cost value; inf = blocked
  int width;
  int height;
  bool free(std::int64_t i) const { return weights[costs[i]] != INFINITY; }
  double weight(std::int64_t i) const { return weights[costs[i]]; }
};

/// Calls f(j, step_cost, jx, jy) for every legal move i → j; i is at (x, y).
template <class F>
inline void for_each_successor(const GridView& g, std::uint32_t i, int x, int y, F&& f) {
  const int W = g.width;
  const std::int64_t ii = i;
  const bool e = x + 1 < W && g.free(ii + 1);
  const bool w = x > 0 && g.free(ii - 1);
  const bool n = y + 1 < g.height && g.free(ii + W);
  const bool s = y > 0 && g.free(ii - W);
  if (e) f(static_cast<std::uint32_t>(ii + 1), g.weight(ii + 1), x + 1, y);
  if (w) f(static_cast<std::uint32_t>(ii - 1), g.weight(ii - 1), x - 1, y);
  if (n) f(static_cast<std::uint32_t>(ii + W), g.weight(ii + W), x, y + 1);
  if (s) f(static_cast<std::uint32_t>(ii - W), g.weight(ii - W), x, y - 1);
  if (e && n && g.free(ii + W + 1))
    f(static_cast<std::uint32_t>(ii + W + 1), kSqrt2 * g.weight(ii + W + 1), x + 1, y + 1);
  if (w && n && g.free(ii + W - 1))
    f(static_cast<std::uint32_t>(ii + W - 1), kSqrt2 * g.weight(ii + W - 1), x - 1, y + 1);
  if (e && s && g.free(ii - W + 1))
    f(static_cast<std::uint32_t>(ii - W + 1), kSqrt2 * g.weight(ii - W + 1), x + 1, y - 1);
  if (w && s && g.free(ii - W - 1))
    f(static_cast<std::uint32_t>(ii - W - 1), kSqrt2 * g.weight(ii - W - 1), x - 1, y - 1);
}

template <class F>
inline void for_each_successor(const GridView& g, std::uint32_t i, F&& f) {
  const auto W = static_cast<std::uint32_t>(g.width);
  for_each_successor(g, i, static_cast<int>(i % W), static_cast<int>(i / W),
                     [&](std::uint32_t j, double c, int, int) { f(j, c); });
}

/// Calls f(p, step_cost, px, py) for every legal move p → i; i is at (x, y).
/// A move into i exists only if i is traversable; p itself may be blocked (a
/// robot may leave an obstacle).
template <class F>
inline void for_each_predecessor(const GridView& g, std::uint32_t i, int x, int y, F&& f) {
  const double wi = g.weight(i);
  if (wi == INFINITY) return;
  const int W = g.width;
  const std::int64_t ii = i;
  const bool has_e = x + 1 < W, has_w = x > 0, has_n = y + 1 < g.height, has_s = y > 0;
  if (has_e) f(static_cast<std::uint32_t>(ii + 1), wi, x + 1, y);
  if (has_w) f(static_cast<std::uint32_t>(ii - 1), wi, x - 1, y);
  if (has_n) f(static_cast<std::uint32_t>(ii + W), wi, x, y + 1);
  if (has_s) f(static_cast<std::uint32_t>(ii - W), wi, x, y - 1);
  // The diagonal from p = i + (dx, dy) into i cuts the cells i + (dx, 0) and i + (0, dy).
  const bool e = has_e && g.free(ii + 1), w = has_w && g.free(ii - 1);
  const bool n = has_n && g.free(ii + W), s = has_s && g.free(ii - W);
  const double wd = kSqrt2 * wi;
  if (e && n) f(static_cast<std::uint32_t>(ii + W + 1), wd, x + 1, y + 1);
  if (w && n) f(static_cast<std::uint32_t>(ii + W - 1), wd, x - 1, y + 1);
  if (e && s) f(static_cast<std::uint32_t>(ii - W + 1), wd, x + 1, y - 1);
  if (w && s) f(static_cast<std::uint32_t>(ii - W - 1), wd, x - 1, y - 1);
}

template <class F>
inline void for_each_predecessor(const GridView& g, std::uint32_t i, F&& f) {
  const auto W = static_cast<std::uint32_t>(g.width);
  for_each_predecessor(g, i, static_cast<int>(i % W), static_cast<int>(i / W),
                       [&](std::uint32_t j, double c, int, int) { f(j, c); });
}

/// Calls f(j) for each of the (up to 8) in-bounds neighbours of i.
template <class F>
inline void for_each_neighbour(int width, int height, std::uint32_t i, F&& f) {
  const int x = static_cast<int>(i % static_cast<std::uint32_t>(width));
  const int y = static_cast<int>(i / static_cast<std::uint32_t>(width));
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if ((dx == 0 && dy == 0) || x + dx < 0 || y + dy < 0 || x + dx >= width || y + dy >= height) continue;
      f(static_cast<std::uint32_t>((y + dy) * width + (x + dx)));
    }
}

}  // namespace alphanav::planner_core::detail
