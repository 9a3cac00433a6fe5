// alphanav bench service: GetPlan round trips between two processes over
// loopback. A child process runs planner_server; this process publishes the
// (inflated) costmap and calls the service, at 2 Hz and as fast as it can,
// with requests that reuse the path (the robot advancing along it) and
// requests after a costmap change (replan). The DDS share of a round trip is
// the round trip minus the server's own planning time from PlannerStats.
// Each request's stats say (reason_code) whether it really was the case it
// stands for; those that were not are counted as `other_reason`.
// The action series (action_max) is bt_navigator's way of asking the same:
// ComputePathToPose's send_goal, then get_result (answered when the goal
// ends), its planning time the result's planning_time; a goal that did not
// succeed counts as other_reason.
//
// The unchanged series (unchanged_full_max, unchanged_window_max) are the
// request bt_navigator makes most, the costmap unchanged, with a costmap
// arriving before each as a costmap publisher sends one per cycle: whole
// (OccupancyGrid on `costmap`, compared with the last as it arrives) or as
// Nav2's update window (nav2_msgs/CostmapUpdate on costmap_raw_updates, to a
// second planner_server in the child reading costmap_raw: only the window is
// read). Beside the planning time, server_cpu_us: the CPU time [µs] all the
// child's threads spent per request (arrival, DDS and request), from
// /proc/<pid>/task/*/schedstat.
#include <nav2_msgs/action/ComputePathToPose.h>
#include <nav2_msgs/msg/Costmap.h>
#include <nav2_msgs/msg/CostmapUpdate.h>
#include <nav_msgs/msg/OccupancyGrid.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <thread>

#include "alphanav/json/json_writer.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/ros_conversions/costmap_messages.hpp"
#include "alphanav/ros_conversions/planner_stats.hpp"
#include "alphanav/runtime/container.hpp"
#include "alphanav/runtime/node.hpp"
#include "bench_support.hpp"
#include "commands.hpp"
#include "planner_child.hpp"
#include "planner_server/planner_client.hpp"

namespace alphanav::cli {

using json::JsonWriter;

using namespace std::chrono_literals;

namespace {

struct Series {
  std::string name;
  std::uint8_t reason;  // the reason code every request of the series should get
  std::vector<double> rtt, planning;
  std::size_t other_reason = 0;  // requests answered otherwise (or without stats)
  double server_cpu_us = -1;     // [µs] the child's CPU time per request (< 0: not measured)

  void add(double rtt_us, const components::PlannerClient::Result& r, double planning_us) {
    rtt.push_back(rtt_us);
    planning.push_back(planning_us);
    other_reason += !r.has_stats || r.stats.reason_code() != reason;
  }
};

}  // namespace

int bench_service(const Args& args) {
  const Options o(args,
                  {"--map", "--requests", "--paced", "--robot-radius", "--inflation-radius", "--cost-scaling-factor"},
                  {"--json"});
  const std::string map_path = o.require("--map");
  const int requests = static_cast<int>(o.integer("--requests", 200));    // as fast as possible
  const int paced_requests = static_cast<int>(o.integer("--paced", 20));  // at 2 Hz
  if (requests < 1 || paced_requests < 1) throw UsageError("--requests and --paced must be >= 1");
  const planner_core::Costmap base = inflated_map(map_path, inflation_from(o));
  const std::string ns = "/bench_service_" + std::to_string(::getpid());
  const std::string raw_ns = ns + "_raw";

  // Two planner_servers: in `ns` on the OccupancyGrid `costmap`, in `raw_ns` on costmap_raw and its update windows.
  const pid_t child = fork_planner_child({{ns, {{"tolerance", 0.2}}},  // as the GetPlan requests ask
                                          {raw_ns,
                                           {{"tolerance", 0.2},
                                            {"costmap_topic", std::string("costmap_raw")},
                                            {"costmap_type", std::string("costmap_raw")}}}});
  int rc = 0;
  std::vector<Series> series;
  try {
    runtime::Node node({"bench_client", ns, {}, {}, nullptr});
    auto pub = node.create_publisher<nav_msgs::msg::OccupancyGrid>("costmap", runtime::QoS::latched());
    components::PlannerClient client(node, "plan", "planner/stats");
    node.start();
    auto grid = [&](const planner_core::Costmap& c) {
      return ros_conversions::to_occupancy_grid(c, "map", ros_conversions::now());
    };
    // Published, then acknowledged by the server's reader: it has the costmap
    // before the first request (no guessed delay).
    auto publish_acked = [](auto& publisher, const auto& message) {
      publisher->publish(message);
      if (!publisher->wait_for_all_acked(20000ms)) throw std::runtime_error("the planner_server child took no costmap");
    };
    if (!client.wait_for_service(20s) || !pub->wait_for_matched(1, 20000ms))
      throw std::runtime_error("the planner_server child did not come up");
    publish_acked(pub, grid(base));
    // A start and goal far apart on free cells: the first and last free cells on the middle row... found by scan.
    auto free_cell = [&](bool from_left) {
      for (int k = 0; k < base.width; ++k) {
        const int x = from_left ? k : base.width - 1 - k;
        for (int dy = 0; dy < base.height / 2; ++dy)
          for (int y : {base.height / 2 + dy, base.height / 2 - dy})
            if (base.at({x, y}) < 128) return planner_core::Cell{x, y};
      }
      throw std::runtime_error("no free cell in the map");
    };
    auto pose = [&](planner_core::Cell c) {
      geometry_msgs::msg::PoseStamped p;
      p.header().frame_id("map");
      double wx, wy;
      base.cell_to_world(c, wx, wy);
      p.pose().position().x(wx);
      p.pose().position().y(wy);
      p.pose().orientation().w(1.0);
      return p;
    };
    const auto start = free_cell(true), goal = free_cell(false);
    const auto first = client.plan(pose(start), pose(goal), 0.2f, 10s);
    const auto& route = first.path.poses();
    // The robot advancing along the route: at its i % 20th pose.
    auto robot_at = [&](int i) {
      const auto& p = route[std::min(route.size() - 1, static_cast<std::size_t>(i % 20))].pose().position();
      geometry_msgs::msg::PoseStamped robot = pose(start);
      robot.pose().position().x(p.x());
      robot.pose().position().y(p.y());
      return robot;
    };
    for (const bool paced : {true, false}) {
      const int n = paced ? paced_requests : requests;
      namespace codes = ros_conversions::stats_codes;
      Series reuse{std::string("reuse_") + (paced ? "2hz" : "max"), codes::REASON_REUSE, {}, {}};
      Series replan{std::string("replan_") + (paced ? "2hz" : "max"), codes::REASON_REPLAN, {}, {}};
      planner_core::Costmap changed = base;
      for (int i = 0; i < n; ++i) {
        auto t0 = BenchClock::now();
        const auto r = client.plan(robot_at(i), pose(goal), 0.2f, 10s);
        reuse.add(micros(t0, BenchClock::now()), r, ros_conversions::planning_us(r.stats));
        if (paced) std::this_thread::sleep_for(500ms);
      }
      for (int i = 0; i < std::min(n, 40); ++i) {
        // Toggle a small blob of cost on the route so every request is a repair.
        const auto& q = route[route.size() / 2].pose().position();
        const auto c = *base.world_to_cell(q.x(), q.y());
        for (int dy = -2; dy <= 2; ++dy)
          for (int dx = -2; dx <= 2; ++dx) {
            const planner_core::Cell k{c.x + dx, c.y + dy};
            if (base.contains(k)) changed.at(k) = (i % 2 == 0) ? 200 : base.at(k);
          }
        publish_acked(pub, grid(changed));
        if (paced) std::this_thread::sleep_for(500ms);
        auto t0 = BenchClock::now();
        const auto r = client.plan(pose(start), pose(goal), 0.2f, 10s);
        replan.add(micros(t0, BenchClock::now()), r, ros_conversions::planning_us(r.stats));
      }
      series.push_back(reuse);
      series.push_back(replan);
    }
    using Action = nav2_msgs::action::ComputePathToPose;
    auto send = node.create_client<Action::SendGoal>("compute_path_to_pose/_action/send_goal");
    auto get = node.create_client<Action::GetResult>("compute_path_to_pose/_action/get_result");
    if (!send->wait_for_service(20s) || !get->wait_for_service(20s))
      throw std::runtime_error("the planner_server child serves no compute_path_to_pose action");
    Series action{"action_max", ros_conversions::stats_codes::REASON_REUSE, {}, {}};
    for (int i = 0; i < requests; ++i) {
      const auto& p = route[std::min(route.size() - 1, static_cast<std::size_t>(i % 20))].pose().position();
      Action::SendGoal::Request req;
      std::array<std::uint8_t, 16> id{};
      for (int k = 0; k < 4; ++k) id[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>((i + 1) >> (8 * k));
      req.goal_id().uuid(id);
      req.goal().start() = pose(start);
      req.goal().start().pose().position().x(p.x());
      req.goal().start().pose().position().y(p.y());
      req.goal().goal() = pose(goal);
      req.goal().use_start(true);
      Action::GetResult::Request rr;
      rr.goal_id(req.goal_id());
      auto t0 = BenchClock::now();
      const bool accepted = send->call(req, 10000ms).accepted();
      const auto res = accepted ? get->call(rr, 10000ms) : Action::GetResult::Response{};
      action.rtt.push_back(micros(t0, BenchClock::now()));
      action.planning.push_back(res.result().planning_time().sec() * 1e6 +
                                res.result().planning_time().nanosec() * 1e-3);
      action.other_reason += res.status() != 4;
    }
    series.push_back(action);

    // The unchanged request after a whole costmap (the same costs, stamped anew) ...
    namespace codes = ros_conversions::stats_codes;
    Series full{"unchanged_full_max", codes::REASON_REUSE, {}, {}};
    std::uint64_t cpu0 = process_cpu_ns(child);
    for (int i = 0; i < requests; ++i) {
      publish_acked(pub, grid(base));
      auto t0 = BenchClock::now();
      const auto r = client.plan(robot_at(i), pose(goal), 0.2f, 10s);
      full.add(micros(t0, BenchClock::now()), r, ros_conversions::planning_us(r.stats));
    }
    full.server_cpu_us = static_cast<double>(process_cpu_ns(child) - cpu0) * 1e-3 / requests;
    series.push_back(full);
    // ... and after an update window of the same costs, as a costmap
    // publisher sends when nothing changed (20 x 20 cells on the route).
    runtime::Node raw_node({"bench_client", raw_ns, {}, {}, nullptr});
    auto raw_pub = raw_node.create_publisher<nav2_msgs::msg::Costmap>("costmap_raw", runtime::QoS::latched());
    auto update_pub =
        raw_node.create_publisher<nav2_msgs::msg::CostmapUpdate>("costmap_raw_updates", runtime::QoS::latched());
    components::PlannerClient raw_client(raw_node, "plan", "planner/stats");
    raw_node.start();
    if (!raw_client.wait_for_service(20s) || !raw_pub->wait_for_matched(1, 20000ms) ||
        !update_pub->wait_for_matched(1, 20000ms))
      throw std::runtime_error("the child's costmap_raw planner_server did not come up");
    publish_acked(raw_pub, ros_conversions::to_costmap_raw(base, "map", ros_conversions::now()));
    raw_client.plan(pose(start), pose(goal), 0.2f, 10s);  // the initial plan
    const auto& mid = route[route.size() / 2].pose().position();
    const auto c = *base.world_to_cell(mid.x(), mid.y());
    const planner_core::CellBox window{std::max(c.x - 10, 0), std::max(c.y - 10, 0), std::min(c.x + 9, base.width - 1),
                                       std::min(c.y + 9, base.height - 1)};
    Series windows{"unchanged_window_max", codes::REASON_REUSE, {}, {}};
    cpu0 = process_cpu_ns(child);
    for (int i = 0; i < requests; ++i) {
      publish_acked(update_pub, ros_conversions::to_costmap_update(base, window, "map", ros_conversions::now()));
      auto t0 = BenchClock::now();
      const auto r = raw_client.plan(robot_at(i), pose(goal), 0.2f, 10s);
      windows.add(micros(t0, BenchClock::now()), r, ros_conversions::planning_us(r.stats));
    }
    windows.server_cpu_us = static_cast<double>(process_cpu_ns(child) - cpu0) * 1e-3 / requests;
    series.push_back(windows);
    raw_node.stop();
    node.stop();
  } catch (const std::exception& e) {
    std::cerr << "alphanav bench service: " << e.what() << "\n";
    rc = 1;
  }
  stop_child(child);

  if (o.has("--json")) {
    JsonWriter j(std::cout);
    j.begin_object().field("map", map_path).key("cases").begin_array();
    for (const auto& s : series) {
      std::vector<double> dds;
      for (std::size_t i = 0; i < s.rtt.size(); ++i) dds.push_back(s.rtt[i] - s.planning[i]);
      j.begin_object()
          .field("name", s.name)
          .field("count", s.rtt.size())
          .field("rtt_p50_us", quantile(s.rtt, 0.5))
          .field("rtt_p95_us", quantile(s.rtt, 0.95))
          .field("planning_p50_us", quantile(s.planning, 0.5))
          .field("dds_p50_us", quantile(dds, 0.5))
          .field("dds_p95_us", quantile(dds, 0.95))
          .field("other_reason", s.other_reason);
      if (s.server_cpu_us >= 0) j.field("server_cpu_us", s.server_cpu_us);
      j.end_object();
    }
    j.end_array().end_object();
    std::cout << "\n";
  } else {
    std::printf("%-20s %6s %12s %12s %14s %12s %13s %15s\n", "case", "n", "rtt p50 [us]", "rtt p95 [us]",
                "planning p50", "dds p50", "other reason", "server cpu [us]");
    for (const auto& s : series) {
      std::vector<double> dds;
      for (std::size_t i = 0; i < s.rtt.size(); ++i) dds.push_back(s.rtt[i] - s.planning[i]);
      std::printf("%-20s %6zu %12.1f %12.1f %14.1f %12.1f %13zu", s.name.c_str(), s.rtt.size(), quantile(s.rtt, 0.5),
                  quantile(s.rtt, 0.95), quantile(s.planning, 0.5), quantile(dds, 0.5), s.other_reason);
      if (s.server_cpu_us >= 0) std::printf(" %15.1f", s.server_cpu_us);
      std::printf("\n");
    }
  }
  return rc;
}

}  // namespace alphanav::cli
