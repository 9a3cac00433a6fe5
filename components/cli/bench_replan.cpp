// alphanav bench replan: the shared "two obstacles" events as 2 Hz episodes,
// for D* Lite with the diff policy and the static planners with and without it.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <random>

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

int bench_replan(const Args& args) {
  const Options o(args,
                  {"--map", "--events", "--pairs", "--threshold", "--runs", "--robot-radius", "--inflation-radius",
                   "--cost-scaling-factor", "--field-margin", "--guided-budget", "--catch-up-radius"},
                  {"--json", "--split", "--full-diff", "--noisy-events", "--no-catch-up"});
  const std::string map_path = o.require("--map");
  const std::string events_path = o.require("--events");
  EpisodeOptions eo;
  eo.diff_threshold = static_cast<int>(o.integer("--threshold", 5));
  eo.field_margin = o.number("--field-margin", PolicyConfig{}.field_margin);
  eo.guided_budget = o.number("--guided-budget", PolicyConfig{}.guided_budget);
  eo.snapshot_windows = !o.has("--full-diff");
  eo.noisy_events = o.has("--noisy-events");
  if (o.has("--no-catch-up")) eo.catch_up = false;
  eo.catch_up_radius = o.number("--catch-up-radius", eo.catch_up_radius);
  const long long max_pairs = o.integer("--pairs", 0);
  const auto params = inflation_from(o);
  const Costmap source = map_io::to_costmap(map_io::load_occupancy_map(map_path));
  const auto events = map_io::load_replan_events(events_path, source.height);

  std::vector<std::string> runs = {"dstar_lite",   "dstar_lite_repair", "astar_diff",
                                   "astar_always", "dijkstra_diff",     "dijkstra_always"};
  if (o.has("--runs")) {
    runs.clear();
    std::string list = o.get("--runs", "");
    for (std::size_t p = 0; p <= list.size();) {
      const std::size_t q = std::min(list.find(',', p), list.size());
      runs.push_back(list.substr(p, q - p));
      p = q + 1;
    }
  }
  std::map<std::string, std::vector<EpisodeRequest>> results;
  for (const auto& run : runs) {
    ReplanningPolicy policy(policy_for_run(run, eo));
    results[run] = run_episodes(policy, source, params, events, eo, static_cast<int>(max_pairs));
  }

  const char* kinds[] = {"initial", "reuse", "noise", "event1", "event2", "goal_change"};
  auto select = [&](const std::string& run, const std::string& kind) {
    std::vector<double> us;
    std::vector<double> exp;
    std::size_t mismatches = 0;
    for (const auto& r : results[run])
      if (r.kind == kind) {
        us.push_back(r.us);
        exp.push_back(static_cast<double>(r.expanded));
        if (!meets_optimum(r)) ++mismatches;
      }
    return std::make_tuple(us, exp, mismatches);
  };
  auto episode_totals = [&](const std::string& run) {
    std::map<int, double> per_pair;
    for (const auto& r : results[run]) per_pair[r.pair] += r.us;
    std::vector<double> v;
    for (const auto& [p, us] : per_pair) v.push_back(us);
    return v;
  };

  std::size_t all_mismatches = 0;
  JsonWriter j(std::cout);
  if (o.has("--json")) {
    j.begin_object().field("map", map_path).field("events", events_path).field("diff_threshold", eo.diff_threshold);
    j.field("field_margin", eo.field_margin);
    j.field("guided_budget", eo.guided_budget);
    j.field("snapshot_windows", eo.snapshot_windows);
    j.field("noisy_events", eo.noisy_events);
    j.field("catch_up_below_threshold", eo.catch_up);
    j.field("catch_up_radius", eo.catch_up_radius);
    j.key("runs").begin_object();
    for (const auto& run : runs) {
      j.key(run).begin_array();
      for (const auto& r : results[run]) {
        j.begin_object()
            .field("pair", r.pair)
            .field("kind", r.kind)
            .field("reason", r.reason)
            .field("us", r.us)
            .field("expanded", r.expanded)
            .field("changed_cells", r.changed_cells)
            .field("compared_cells", r.compared_cells)
            .field("updated", r.updated)
            .field("guided", r.guided)
            .field("fallback", r.fallback)
            .field("diff_us", r.diff_us)
            .field("update_us", r.update_us)
            .field("search_us", r.search_us)
            .field("extract_us", r.extract_us)
            .field("cost", r.cost);
        if (std::isnan(r.opt_cost))
          j.key("opt_cost").null();
        else
          j.field("opt_cost", r.opt_cost);
        if (!r.error.empty()) j.field("error", r.error);
        j.end_object();
      }
      j.end_array();
    }
    j.end_object();
    j.key("summary").begin_object();
  } else {
    std::printf("%s: %zu events; times in us (p50 / p95 / max), expansions p50, mismatches vs optimal\n",
                map_path.c_str(), events.size());
  }
  for (const auto& run : runs) {
    if (o.has("--json")) j.key(run).begin_object();
    if (!o.has("--json")) std::printf("%s\n", run.c_str());
    for (const char* kind : kinds) {
      auto [us, exp, mm] = select(run, kind);
      all_mismatches += mm;
      // Time per expansion over the kind's requests: whole request times
      // (its fixed costs included) over all their expansions.
      double us_sum = 0, exp_sum = 0;
      for (std::size_t k = 0; k < us.size(); ++k) {
        us_sum += us[k];
        exp_sum += exp[k];
      }
      const double ns_per_expansion = exp_sum > 0 ? 1000.0 * us_sum / exp_sum : 0.0;
      if (o.has("--json")) {
        j.key(kind)
            .begin_object()
            .field("count", us.size())
            .field("p50_us", quantile(us, 0.5))
            .field("p90_us", quantile(us, 0.9))
            .field("p95_us", quantile(us, 0.95))
            .field("max_us", quantile(us, 1.0))
            .field("total_us", us_sum)
            .field("p50_expanded", quantile(exp, 0.5))
            .field("total_expanded", exp_sum)
            .field("ns_per_expansion", ns_per_expansion)
            .field("mismatches", mm)
            .end_object();
      } else {
        std::printf("  %-12s n=%-3zu %10.1f / %10.1f / %10.1f   exp %9.0f (%.0f ns each)   mismatches %zu\n", kind,
                    us.size(), quantile(us, 0.5), quantile(us, 0.95), quantile(us, 1.0), quantile(exp, 0.5),
                    ns_per_expansion, mm);
        if (o.has("--split")) {
          std::vector<double> d, u, s, x;
          for (const auto& r : results[run])
            if (r.kind == kind) {
              d.push_back(r.diff_us);
              u.push_back(r.update_us);
              s.push_back(r.search_us);
              x.push_back(r.extract_us);
            }
          std::printf("      p50 split: diff %.1f, update %.1f, search %.1f, extract %.1f us\n", quantile(d, 0.5),
                      quantile(u, 0.5), quantile(s, 0.5), quantile(x, 0.5));
        }
      }
    }
    const auto totals = episode_totals(run);
    if (o.has("--json"))
      j.field("episode_p50_us", quantile(totals, 0.5)).field("episode_max_us", quantile(totals, 1.0)).end_object();
    else
      std::printf("  episode total p50 %.1f us, max %.1f us\n", quantile(totals, 0.5), quantile(totals, 1.0));
  }
  // Speed-ups of D* Lite over A* from scratch on the same events: as run (the
  // guided search for raised costs) and with D* Lite's own repair only.
  auto speedup = [&](const std::string& run, const char* json_key, const char* label) {
    if (!results.count(run) || !results.count("astar_always")) return;
    std::vector<double> ratios;
    std::map<std::pair<int, std::string>, double> astar;
    for (const auto& r : results["astar_always"]) astar[{r.pair, r.kind}] = r.us;
    std::vector<double> d_ev, a_ev;
    std::size_t guided = 0;
    for (const auto& r : results[run])
      if (r.kind == "event1" || r.kind == "event2") {
        const double a = astar[{r.pair, r.kind}];
        ratios.push_back(a / std::max(r.us, 1e-3));
        d_ev.push_back(r.us);
        a_ev.push_back(a);
        guided += r.guided ? 1 : 0;
      }
    const double r50 = quantile(a_ev, 0.5) / std::max(quantile(d_ev, 0.5), 1e-3);
    const double r90 = quantile(a_ev, 0.9) / std::max(quantile(d_ev, 0.9), 1e-3);
    if (o.has("--json")) {
      j.key(json_key)
          .begin_object()
          .field("p50_time_ratio", r50)
          .field("p90_time_ratio", r90)
          .field("per_event_ratio_p10", quantile(ratios, 0.1))
          .field("per_event_ratio_p50", quantile(ratios, 0.5))
          .field("per_event_ratio_p90", quantile(ratios, 0.9))
          .field("events_guided", guided)
          .end_object();
    } else {
      std::printf("event replans, A* from scratch / %s: p50 %.1fx, p90 %.1fx (per event p10/p50/p90 %.1f/%.1f/%.1fx)\n",
                  label, r50, r90, quantile(ratios, 0.1), quantile(ratios, 0.5), quantile(ratios, 0.9));
    }
  };
  speedup("dstar_lite", "event_speedup_vs_astar", "D* Lite");
  speedup("dstar_lite_repair", "event_speedup_vs_astar_repair_only", "D* Lite repair only");
  // The whole episode, D* Lite + diff against A* + diff (the same policy, a
  // new A* for each change): the ratio of the episode p50s (the issue's
  // measure), of the totals over all episodes, and the p50 of the
  // per-episode ratios; and the two from-scratch plans of an episode.
  if (results.count("dstar_lite") && results.count("astar_diff")) {
    const auto d = episode_totals("dstar_lite"), a = episode_totals("astar_diff");
    std::vector<double> per_episode;
    double d_sum = 0, a_sum = 0;
    for (std::size_t k = 0; k < d.size() && k < a.size(); ++k) {
      per_episode.push_back(d[k] / std::max(a[k], 1e-3));
      d_sum += d[k];
      a_sum += a[k];
    }
    const double p50_ratio = quantile(d, 0.5) / std::max(quantile(a, 0.5), 1e-3);
    const double total_ratio = d_sum / std::max(a_sum, 1e-3);
    auto kind_ratio = [&](const std::string& kind) {
      std::vector<double> d_us, a_us;
      for (const auto& r : results["dstar_lite"])
        if (r.kind == kind) d_us.push_back(r.us);
      for (const auto& r : results["astar_diff"])
        if (r.kind == kind) a_us.push_back(r.us);
      return quantile(d_us, 0.5) / std::max(quantile(a_us, 0.5), 1e-3);
    };
    if (o.has("--json")) {
      j.key("episode_vs_astar_diff")
          .begin_object()
          .field("p50_ratio", p50_ratio)
          .field("total_ratio", total_ratio)
          .field("per_episode_ratio_p50", quantile(per_episode, 0.5))
          .field("initial_p50_ratio", kind_ratio("initial"))
          .field("goal_change_p50_ratio", kind_ratio("goal_change"))
          .end_object();
    } else {
      std::printf(
          "episodes, D* Lite + diff / A* + diff: p50 %.2f, total %.2f, per episode p50 %.2f; "
          "first plan p50 %.2f, goal change p50 %.2f\n",
          p50_ratio, total_ratio, quantile(per_episode, 0.5), kind_ratio("initial"), kind_ratio("goal_change"));
    }
  }
  if (o.has("--json")) {
    j.field("mismatches", all_mismatches).end_object().end_object();
    std::cout << "\n";
  } else {
    std::printf("mismatches: %zu\n", all_mismatches);
  }
  return all_mismatches == 0 ? 0 : 3;
}

}  // namespace alphanav::cli
