// alphanav bench movingai: a planner against a Moving AI scenario file.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "alphanav/json/json_writer.hpp"
#include "alphanav/planner_core/astar.hpp"
#include "alphanav/planner_core/dstar_lite.hpp"
#include "bench_support.hpp"
#include "commands.hpp"

namespace alphanav::cli {

using json::JsonWriter;

using namespace planner_core;

int bench_movingai(const Args& args) {
  const Options o(args, {"--map", "--scen", "--algo", "--every", "--last"}, {"--json"});
  const std::string map_path = o.require("--map");
  const std::string scen_path = o.get("--scen", map_path + ".scen");
  const Algorithm algo = parse_algorithm(o.get("--algo", "astar"));
  const long long every = o.integer("--every", 1);
  const long long last = o.integer("--last", 0);  // only the last N (the hardest) scenarios
  if (every < 1) throw UsageError("--every must be >= 1");
  const Costmap map = map_io::load_movingai_map(map_path);
  const auto scen = map_io::load_movingai_scen(scen_path);
  std::unique_ptr<Planner> planner;
  if (algo == Algorithm::kDStarLite)
    planner = std::make_unique<DStarLite>();
  else
    planner = std::make_unique<AStarPlanner>(CostModel{}, algo == Algorithm::kAStar);
  const double neutral = planner->model().neutral_cost;

  struct Row {
    std::size_t index;
    Cell start, goal;
    double optimal, length, us;
    std::size_t expanded;
    std::string error;
  };
  std::vector<Row> rows;
  const std::size_t first =
      last > 0 && static_cast<std::size_t>(last) < scen.size() ? scen.size() - static_cast<std::size_t>(last) : 0;
  for (std::size_t i = first; i < scen.size(); i += static_cast<std::size_t>(every)) {
    const auto& s = scen[i];
    Row r{i, s.start, s.goal, s.optimal, NAN, 0, 0, {}};
    const auto t0 = BenchClock::now();
    try {
      const GridPath p = planner->plan(map, s.start, s.goal);
      r.us = micros(t0, BenchClock::now());
      r.length = p.cost / neutral;  // free cells cost neutral per unit length
      r.expanded = planner->stats().expanded;
    } catch (const PlannerError& e) {
      r.us = micros(t0, BenchClock::now());
      r.error = e.what();
    }
    rows.push_back(r);
  }
  std::size_t mismatches = 0, expanded_total = 0;
  std::vector<double> times;
  double total_us = 0;
  for (const auto& r : rows) {
    if (!r.error.empty() || !(std::abs(r.length - r.optimal) <= 1e-5 * std::max(1.0, r.optimal))) ++mismatches;
    times.push_back(r.us);
    total_us += r.us;
    expanded_total += r.expanded;
  }
  const double p50 = quantile(times, 0.5), p95 = quantile(times, 0.95), mx = quantile(times, 1.0);
  const double rate = total_us > 0 ? static_cast<double>(expanded_total) / (total_us * 1e-6) : 0.0;
  if (o.has("--json")) {
    JsonWriter j(std::cout);
    j.begin_object().field("map", map_path).field("algo", algorithm_name(algo)).key("scenarios").begin_array();
    for (const auto& r : rows) {
      j.begin_object()
          .field("index", r.index)
          .key("start")
          .begin_array()
          .value(r.start.x)
          .value(r.start.y)
          .end_array()
          .key("goal")
          .begin_array()
          .value(r.goal.x)
          .value(r.goal.y)
          .end_array()
          .field("optimal", r.optimal)
          .field("length", r.length)
          .field("expanded", r.expanded)
          .field("us", r.us);
      if (!r.error.empty()) j.field("error", r.error);
      j.end_object();
    }
    j.end_array()
        .key("summary")
        .begin_object()
        .field("count", rows.size())
        .field("mismatches", mismatches)
        .field("tolerance", "1e-5 relative")
        .field("p50_us", p50)
        .field("p95_us", p95)
        .field("max_us", mx)
        .field("total_us", total_us)
        .field("expanded_total", expanded_total)
        .field("expansions_per_s", rate)
        .field("ns_per_expansion", expanded_total ? total_us * 1e3 / static_cast<double>(expanded_total) : 0.0)
        .end_object()
        .end_object();
    std::cout << "\n";
  } else {
    std::printf("%s on %s: %zu scenarios, %zu mismatches, p50 %.1f us, p95 %.1f us, max %.1f us, %.2f M expansions/s\n",
                algorithm_name(algo), map_path.c_str(), rows.size(), mismatches, p50, p95, mx, rate * 1e-6);
  }
  return mismatches == 0 ? 0 : 3;
}

}  // namespace alphanav::cli
