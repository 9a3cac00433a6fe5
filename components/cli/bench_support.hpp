// Shared pieces of the `alphanav bench` and `plan` commands.
#pragma once

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "alphanav/costmap_2d/inflation.hpp"
#include "alphanav/map_io/map_io.hpp"
#include "options.hpp"

namespace alphanav::cli {

using BenchClock = std::chrono::steady_clock;
inline double micros(BenchClock::time_point t0, BenchClock::time_point t1) {
  return std::chrono::duration<double, std::micro>(t1 - t0).count();
}

/// q-quantile (0..1) of `v` by nearest rank; 0 for an empty set.
inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(rank, v.size() - 1)];
}

/// Inflation options shared by the commands (Nav2 bringup defaults).
inline costmap_2d::InflationParams inflation_from(const Options& o) {
  costmap_2d::InflationParams p;
  p.inscribed_radius = o.number("--robot-radius", 0.22);
  p.inflation_radius = o.number("--inflation-radius", 0.7);
  p.cost_scaling_factor = o.number("--cost-scaling-factor", 3.0);
  if (!(p.inscribed_radius >= 0) || !(p.inflation_radius >= p.inscribed_radius) || !(p.cost_scaling_factor > 0))
    throw UsageError("inflation options: need 0 <= --robot-radius <= --inflation-radius and --cost-scaling-factor > 0");
  return p;
}

/// A map_server map as the planner sees it: static layer inflated.
inline planner_core::Costmap inflated_map(const std::string& yaml, const costmap_2d::InflationParams& p) {
  const planner_core::Costmap source = map_io::to_costmap(map_io::load_occupancy_map(yaml));
  costmap_2d::Inflator inflator(p, source.resolution);
  planner_core::Costmap out;
  inflator.inflate(source, out);
  return out;
}

}  // namespace alphanav::cli
