// alphanav plan: one plan on a map file, printed (and optionally drawn).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "alphanav/json/json_writer.hpp"
#include "alphanav/planner_core/astar.hpp"
#include "alphanav/planner_core/dstar_lite.hpp"
#include "bench_support.hpp"
#include "commands.hpp"

namespace alphanav::cli {

using json::JsonWriter;

using namespace planner_core;

int plan_command(const Args& args) {
  const Options o(args,
                  {"--map", "--start", "--goal", "--algo", "--png", "--robot-radius", "--inflation-radius",
                   "--cost-scaling-factor", "--tolerance"},
                  {"--cells", "--no-inflation", "--json"});
  const std::string map_path = o.require("--map");
  const bool yaml = std::filesystem::path(map_path).extension() == ".yaml";
  const Costmap map =
      yaml && !o.has("--no-inflation") ? inflated_map(map_path, inflation_from(o)) : map_io::load_any_map(map_path);
  const Algorithm algo = parse_algorithm(o.get("--algo", "dstar_lite"));
  // Moving AI maps have no metric frame: their coordinates are always cells.
  const bool cells = o.has("--cells") || !yaml;
  auto to_cell = [&](const char* name) {
    const auto [x, y] = o.pair(name);
    if (cells) {
      if (x != std::floor(x) || y != std::floor(y))
        throw UsageError(std::string(name) + ": cell coordinates must be integers");
      return Cell{static_cast<int>(x), static_cast<int>(y)};
    }
    const auto c = map.world_to_cell(x, y);
    if (!c)
      throw UsageError(std::string(name) + " " + o.get(name, "") + " [m] is outside the map (" +
                       std::to_string(map.origin_x) + ", " + std::to_string(map.origin_y) + ") + " +
                       std::to_string(map.width * map.resolution) + " x " +
                       std::to_string(map.height * map.resolution) + " m");
    return *c;
  };
  const Cell start = to_cell("--start");
  Cell goal = to_cell("--goal");
  goal = resolve_goal(map, {}, goal, o.number("--tolerance", 0.0) / map.resolution);
  std::unique_ptr<Planner> planner;
  if (algo == Algorithm::kDStarLite)
    planner = std::make_unique<DStarLite>();
  else
    planner = std::make_unique<AStarPlanner>(CostModel{}, algo == Algorithm::kAStar);
  const auto t0 = BenchClock::now();
  const GridPath path = planner->plan(map, start, goal);
  const double us = micros(t0, BenchClock::now());
  const double length_m = path.length_cells() * map.resolution;
  if (o.has("--json")) {
    JsonWriter j(std::cout);
    j.begin_object()
        .field("map", map_path)
        .field("algo", algorithm_name(algo))
        .field("cost", path.cost)
        .field("length_cells", path.length_cells())
        .field("length_m", length_m)
        .field("expanded", planner->stats().expanded)
        .field("us", us)
        .key("path")
        .begin_array();
    for (const auto& c : path.cells) j.begin_array().value(c.x).value(c.y).end_array();
    j.end_array().end_object();
    std::cout << "\n";
  } else {
    std::printf("%s: cost %.3f, length %.3f cells (%.3f m), %zu poses, %zu cells expanded, %.1f us\n",
                algorithm_name(algo), path.cost, path.length_cells(), length_m, path.cells.size(),
                planner->stats().expanded, us);
  }
  if (o.has("--png")) {
    map_io::write_png(o.get("--png", ""), map_io::render_costmap(map, path.cells));
    if (!o.has("--json")) std::printf("drawn: %s\n", o.get("--png", "").c_str());
  }
  return 0;
}

}  // namespace alphanav::cli
