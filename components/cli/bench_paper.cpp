// alphanav bench paper: the seed paper's two experiments on tb3_sandbox,
// printed beside the paper's own numbers (Python ROS 1 on a laptop; ours are
// this C++ on this machine, so only the ratios compare).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "alphanav/costmap_2d/inflation.hpp"
#include "alphanav/json/json_writer.hpp"
#include "alphanav/map_io/scenarios.hpp"
#include "alphanav/planner_core/replanning_policy.hpp"
#include "bench_support.hpp"
#include "commands.hpp"
#include "replan_episode.hpp"

namespace alphanav::cli {

using json::JsonWriter;

using namespace planner_core;
using namespace costmap_2d;

namespace {

// Table III: a static world, a request every 0.5 s while the robot follows the
// path at 0.2 m/s to the goal. Returns the total planning time [µs] and the
// number of requests.
// windows: each request says its snapshot is the one planned on (a costmap
// producer that knows nothing changed); else every diff reads the whole map.
struct StaticEpisode {
  double total_us = 0;  // every request
  double first_us = 0;  // the first plan alone
  int requests = 0;
};
StaticEpisode static_episode(ReplanningPolicy& policy, const Costmap& map, Cell start, Cell goal, int step,
                             bool windows) {
  policy.reset();
  double total = 0, first = 0;
  int requests = 0;
  Cell robot = start;
  std::vector<Cell> route;
  SnapshotHistory history;
  history.add(1, {});
  for (int guard = 0; guard < 100000; ++guard) {
    const SnapshotChange change = history.since(policy.exact_revision());
    const auto t0 = BenchClock::now();
    const PolicyResult r = policy.request(map, robot, goal, 0.0, windows ? &change : nullptr);
    const double us = micros(t0, BenchClock::now());
    if (requests == 0) first = us;
    total += us;
    ++requests;
    if (r.path.cells.empty()) throw std::runtime_error("static episode: " + r.stats.error_message);
    if (route.empty()) route = r.path.cells;  // the robot follows the first plan
    if (robot == goal) break;
    const std::size_t at = static_cast<std::size_t>(requests) * static_cast<std::size_t>(step);
    robot = at < route.size() ? route[at] : goal;
  }
  return {total, first, requests};
}

}  // namespace

int bench_paper(const Args& args) {
  const Options o(args, {"--shared", "--pairs"}, {"--json"});
  const std::string shared = o.get("--shared", std::string(ALPHANAV_DEFAULT_SHARED_DIR));
  const std::string dir = shared + "/benchmarks/nav2_maps/";
  const long long max_pairs = o.integer("--pairs", 0);
  const InflationParams params;  // nav2_bringup: 0.22 / 0.7 / 3.0
  const Costmap source = map_io::to_costmap(map_io::load_occupancy_map(dir + "tb3_sandbox.yaml"));
  const auto events = map_io::load_replan_events(dir + "scenarios/tb3_sandbox_events.tsv", source.height);
  const auto pairs = map_io::load_plan_pairs(dir + "scenarios/tb3_sandbox_pairs.tsv", source.height);
  EpisodeOptions eo;

  // Table II: initial plan, replan after obstacle 1, after obstacle 2.
  struct Row {
    const char* name;
    const char* run;
    double paper[4];
    double ours[4];
  };
  Row table2[] = {{"Dijkstra", "dijkstra_always", {3.66, 9.09, 8.64, 21.39}, {}},
                  {"A*", "astar_always", {0.17, 2.87, 5.28, 8.32}, {}},
                  {"D* Lite", "dstar_lite", {0.12, 0.39, 0.42, 0.93}, {}}};
  std::size_t mismatches = 0;
  for (auto& row : table2) {
    ReplanningPolicy policy(policy_for_run(row.run, eo));
    const auto reqs = run_episodes(policy, source, params, events, eo, static_cast<int>(max_pairs));
    std::map<std::string, std::vector<double>> by_kind;
    for (const auto& r : reqs) {
      by_kind[r.kind].push_back(r.us * 1e-6);
      if (!meets_optimum(r)) ++mismatches;
    }
    row.ours[0] = quantile(by_kind["initial"], 0.5);
    row.ours[1] = quantile(by_kind["event1"], 0.5);
    row.ours[2] = quantile(by_kind["event2"], 0.5);
    row.ours[3] = row.ours[0] + row.ours[1] + row.ours[2];
  }

  // Table III: with the diff method (reuse while nothing changes) vs without.
  struct Row3 {
    const char* name;
    Algorithm algo;
    double paper_with, paper_without;
    double with_s = 0, without_s = 0;
    double with_full_diff_s = 0;  // with the diff, reading the whole map on every request
    // without ÷ the first plan with the diff: the ratio if every later request
    // were free, which no reuse can beat (median over pairs)
    double free_reuse_bound = 0;
    int requests = 0;
  };
  Row3 table3[] = {{"Dijkstra", Algorithm::kDijkstra, 14.56, 37.43},
                   {"A*", Algorithm::kAStar, 1.70, 3.96},
                   {"D* Lite", Algorithm::kDStarLite, NAN, NAN}};
  const int step = std::max(1, static_cast<int>(std::lround(eo.advance_per_request / source.resolution)));
  Inflator inflator(params, source.resolution);
  Costmap map;
  inflator.inflate(source, map);
  for (auto& row : table3) {
    PolicyConfig with;
    with.algorithm = row.algo;
    PolicyConfig without = with;
    without.always_plan = true;
    ReplanningPolicy pw(with), po(without);
    std::vector<double> w, wo, wf, bound;
    int n = 0;
    for (const auto& p : pairs) {
      if (max_pairs > 0 && n >= max_pairs) break;
      ++n;
      const StaticEpisode ew = static_episode(pw, map, p.start, p.goal, step, true);
      const StaticEpisode ef = static_episode(pw, map, p.start, p.goal, step, false);
      const StaticEpisode ea = static_episode(po, map, p.start, p.goal, step, true);
      w.push_back(ew.total_us * 1e-6);
      wf.push_back(ef.total_us * 1e-6);
      wo.push_back(ea.total_us * 1e-6);
      bound.push_back(ea.total_us / ew.first_us);
      const int rq = ew.requests;
      row.requests += rq;
    }
    row.with_s = quantile(w, 0.5);
    row.without_s = quantile(wo, 0.5);
    row.with_full_diff_s = quantile(wf, 0.5);
    row.free_reuse_bound = quantile(bound, 0.5);
    row.requests /= std::max(1, n);
  }

  if (o.has("--json")) {
    JsonWriter j(std::cout);
    j.begin_object().field("map", dir + "tb3_sandbox.yaml").key("table2").begin_array();
    for (const auto& r : table2) {
      j.begin_object().field("planner", r.name).key("paper_s").begin_array();
      for (double v : r.paper) j.value(v);
      j.end_array().key("ours_s").begin_array();
      for (double v : r.ours) j.value(v);
      j.end_array().end_object();
    }
    j.end_array().key("table3").begin_array();
    for (const auto& r : table3) {
      j.begin_object()
          .field("planner", r.name)
          .field("paper_with_s", r.paper_with)
          .field("paper_without_s", r.paper_without)
          .field("ours_with_s", r.with_s)
          .field("ours_without_s", r.without_s)
          .field("ours_with_full_diff_s", r.with_full_diff_s)
          .field("free_reuse_bound", r.free_reuse_bound)
          .field("requests_per_episode", r.requests)
          .end_object();
    }
    j.end_array().field("mismatches", mismatches).end_object();
    std::cout << "\n";
  } else {
    std::printf("Table II (tb3_sandbox, two obstacles dropped onto the path; medians over %zu event pairs)\n",
                events.size() / 2);
    std::printf("%-9s | %-40s | %-44s\n", "", "paper (Python, ROS 1) [s]", "alphanav (C++) [ms]");
    std::printf("%-9s | %9s %9s %9s %9s | %10s %10s %10s %10s\n", "planner", "initial", "obst 1", "obst 2", "total",
                "initial", "obst 1", "obst 2", "total");
    for (const auto& r : table2)
      std::printf("%-9s | %9.2f %9.2f %9.2f %9.2f | %10.3f %10.3f %10.3f %10.3f\n", r.name, r.paper[0], r.paper[1],
                  r.paper[2], r.paper[3], r.ours[0] * 1e3, r.ours[1] * 1e3, r.ours[2] * 1e3, r.ours[3] * 1e3);
    std::printf("\nTable III (static world, requests at 2 Hz, robot at 0.2 m/s to the goal; medians over %zu pairs)\n",
                pairs.size());
    std::printf("%-9s | %-28s | %-56s\n", "", "paper: total planning [s]", "alphanav: total planning [ms]");
    std::printf("%-9s | %13s %14s | %13s %15s %14s %10s\n", "planner", "with diff", "without", "with diff",
                "(whole-map diff)", "without", "requests");
    for (const auto& r : table3)
      std::printf("%-9s | %13.2f %14.2f | %13.3f %15.3f %14.3f %10d\n", r.name, r.paper_with, r.paper_without,
                  r.with_s * 1e3, r.with_full_diff_s * 1e3, r.without_s * 1e3, r.requests);
    std::printf(
        "(with diff: each request says its snapshot is the one planned on, as a costmap producer that knows\n"
        " nothing changed would; whole-map diff: no such word, every request compares the whole map)\n");
    for (const auto& r : table3)
      std::printf("%-9s: without / with diff %.1fx; were every request after the first free, at most %.1fx\n", r.name,
                  r.without_s / r.with_s, r.free_reuse_bound);
    std::printf("\npath costs vs the events' optimal costs: %zu mismatches\n", mismatches);
  }
  return mismatches == 0 ? 0 : 3;
}

}  // namespace alphanav::cli
