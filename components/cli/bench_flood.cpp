// alphanav bench flood: the planning service under a flood, as a fleet of
// clients (or one misbehaving one) would send it. A child process runs
// planner_server; this one publishes the costmap and runs --clients clients,
// each on its own node, each keeping up to --in-flight GetPlan requests out
// (10: the ROS 2 service QoS depth) until it sent --requests. One request in
// eight is a good one (a path expected); the others are start = goal, and
// the bad ones: NaN / infinite / 1e300 coordinates, a NaN, infinite or
// negative tolerance, a pose in another frame, a quaternion of NaNs (empty
// plan expected, the server's stats say why). Reported: every request
// answered or not, answers by kind, latency p50/p99 per kind, the server's
// RSS after warm-up and at the end, and whether a plain request still plans
// after the flood.
#include <nav_msgs/msg/OccupancyGrid.h>
#include <nav_msgs/srv/GetPlan.h>
#include <unistd.h>

#include <cmath>
#include <deque>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <thread>

#include "alphanav/json/json_writer.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/node.hpp"
#include "bench_support.hpp"
#include "commands.hpp"
#include "planner_child.hpp"

namespace alphanav::cli {
namespace {

using namespace std::chrono_literals;
using GetPlan = nav_msgs::srv::GetPlan;

// What a request of kind k is, and what its answer must be.
struct Kind {
  const char* name;
  bool path_expected;  // a non-empty plan; otherwise an empty one (refused, the stats say why)
};
const Kind kKinds[] = {{"good", true},         {"start_equals_goal", true}, {"nan_start", false},
                       {"inf_goal", false},    {"huge_coordinate", false},  {"bad_tolerance", false},
                       {"wrong_frame", false}, {"nan_orientation", false}};
constexpr int kKindCount = sizeof kKinds / sizeof kKinds[0];

struct Tally {
  std::vector<double> rtt_us;
  std::size_t answered = 0, as_expected = 0, unanswered = 0;
};

GetPlan::Request make_request(int kind, int i, const geometry_msgs::msg::PoseStamped& start,
                              const geometry_msgs::msg::PoseStamped& goal) {
  GetPlan::Request r;
  r.start(start);
  r.goal(goal);
  r.tolerance(0.2f);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  switch (kind) {
    case 1:
      r.goal(start);
      break;
    case 2:
      r.start().pose().position().x(nan);
      break;
    case 3:
      r.goal().pose().position().y(i % 2 ? inf : -inf);
      break;
    case 4:
      r.goal().pose().position().x(1e300);
      break;
    case 5:
      r.tolerance(i % 3 == 0 ? std::numeric_limits<float>::quiet_NaN()
                             : (i % 3 == 1 ? std::numeric_limits<float>::infinity() : -1.0f));
      break;
    case 6:
      r.start().header().frame_id("odom");
      break;
    case 7:
      r.goal().pose().orientation().w(nan);
      break;
    default:
      break;
  }
  return r;
}

}  // namespace

int bench_flood(const Args& args) {
  const Options o(args,
                  {"--map", "--clients", "--requests", "--in-flight", "--rate", "--duration", "--robot-radius",
                   "--inflation-radius", "--cost-scaling-factor"},
                  {"--json"});
  const std::string map_path = o.require("--map");
  const int clients = static_cast<int>(o.integer("--clients", 4));
  int requests = static_cast<int>(o.integer("--requests", 2000));  // per client
  int in_flight = static_cast<int>(o.integer("--in-flight", 10));
  // The soak: each client at --rate Hz for --duration s, one request at a time, while the
  // costmap changes at 2 Hz as a costmap_builder's does; the server's RSS sampled every 10 s.
  const double rate = o.number("--rate", 0.0), duration = o.number("--duration", 0.0);
  if (clients < 1 || clients > 64) throw UsageError("--clients must be 1..64");
  if (requests < 1 || in_flight < 1 || in_flight > 1000) throw UsageError("--requests >= 1, --in-flight 1..1000");
  if ((rate > 0) != (duration > 0) || rate < 0 || rate > 1000 || duration < 0)
    throw UsageError("--rate (0..1000 Hz) and --duration [s] go together");
  const bool soak = rate > 0;
  if (soak) {
    requests = static_cast<int>(std::ceil(rate * duration));
    in_flight = 1;
  }
  const planner_core::Costmap map = inflated_map(map_path, inflation_from(o));
  const std::string ns = "/bench_flood_" + std::to_string(::getpid());
  const pid_t child = fork_planner_child({{ns, {}}});

  int rc = 0;
  std::vector<Tally> tallies(kKindCount);
  std::uint64_t rss_warm_kb = 0, rss_end_kb = 0;
  std::vector<std::pair<double, std::uint64_t>> rss_samples;  // [s] since the start, [kB]
  bool plans_after = false;
  double seconds = 0;
  try {
    runtime::Node publisher_node({"bench_flood_map", ns, {}, {}, nullptr});
    auto pub = publisher_node.create_publisher<nav_msgs::msg::OccupancyGrid>("costmap", runtime::QoS::latched());
    publisher_node.start();
    if (!pub->wait_for_matched(1, 20000ms)) throw std::runtime_error("the planner_server child did not come up");
    pub->publish(ros_conversions::to_occupancy_grid(map, "map", ros_conversions::now()));
    if (!pub->wait_for_all_acked(20000ms)) throw std::runtime_error("the planner_server child took no costmap");
    // A start and goal on free cells, far apart.
    auto free_pose = [&](bool from_left) {
      for (int k = 0; k < map.width; ++k) {
        const int x = from_left ? k : map.width - 1 - k;
        for (int dy = 0; dy < map.height / 2; ++dy)
          for (int y : {map.height / 2 + dy, map.height / 2 - dy})
            if (map.at({x, y}) < 128) {
              geometry_msgs::msg::PoseStamped p;
              p.header().frame_id("map");
              double wx, wy;
              map.cell_to_world({x, y}, wx, wy);
              p.pose().position().x(wx);
              p.pose().position().y(wy);
              p.pose().orientation().w(1.0);
              return p;
            }
      }
      throw std::runtime_error("no free cell in the map");
    };
    const auto start = free_pose(true), goal = free_pose(false);

    std::vector<std::unique_ptr<runtime::Node>> nodes;
    std::vector<std::shared_ptr<runtime::Client<GetPlan>>> calls;
    for (int c = 0; c < clients; ++c) {
      nodes.push_back(std::make_unique<runtime::Node>(
          runtime::NodeOptions{"bench_flood_client_" + std::to_string(c), ns, {}, {}, nullptr}));
      calls.push_back(nodes.back()->create_client<GetPlan>("plan"));
      nodes.back()->start();
      if (!calls.back()->wait_for_service(20000ms)) throw std::runtime_error("no plan service in the child");
    }
    std::mutex m;
    std::atomic<int> sent_total{0};
    const int warm_up = clients * requests / 10;
    std::atomic<bool> warm_sampled{false};
    auto t_begin = BenchClock::now();
    std::vector<std::thread> threads;
    for (int c = 0; c < clients; ++c)
      threads.emplace_back([&, c] {
        struct Out {
          std::future<GetPlan::Response> reply;
          BenchClock::time_point sent;
          int kind;
        };
        std::deque<Out> out;
        auto finish = [&](Out& x) {
          bool answered = true, expected = false;
          try {
            const auto r = x.reply.get();
            expected = kKinds[x.kind].path_expected == !r.plan().poses().empty();
          } catch (const runtime::RuntimeError&) {
            answered = false;
          }
          std::lock_guard<std::mutex> lock(m);
          auto& t = tallies[static_cast<std::size_t>(x.kind)];
          if (answered) {
            ++t.answered;
            t.as_expected += expected;
            t.rtt_us.push_back(micros(x.sent, BenchClock::now()));
          } else {
            ++t.unanswered;
          }
        };
        for (int i = 0; i < requests; ++i) {
          if (soak) std::this_thread::sleep_until(t_begin + std::chrono::duration<double>(i / rate));
          if (static_cast<int>(out.size()) >= in_flight) {
            finish(out.front());
            out.pop_front();
          }
          const int kind = (i + c) % kKindCount;
          out.push_back(
              {calls[static_cast<std::size_t>(c)]->async_send_request(make_request(kind, i, start, goal), 30s),
               BenchClock::now(), kind});
          if (++sent_total == warm_up && !warm_sampled.exchange(true)) rss_warm_kb = process_rss_kb(child);
          if (soak) {  // one at a time: its round trip ends when the reply is there, not at the next tick
            finish(out.front());
            out.pop_front();
          }
        }
        while (!out.empty()) {
          finish(out.front());
          out.pop_front();
        }
      });
    if (soak) {
      // The costmap of a moving robot: a blob on the way toggles at 2 Hz. RSS every 10 s.
      planner_core::Costmap changed = map;
      const auto c0 = *map.world_to_cell((start.pose().position().x() + goal.pose().position().x()) / 2,
                                         (start.pose().position().y() + goal.pose().position().y()) / 2);
      for (int k = 1; micros(t_begin, BenchClock::now()) < duration * 1e6; ++k) {
        std::this_thread::sleep_until(t_begin + std::chrono::milliseconds(500 * k));
        for (int dy = -2; dy <= 2; ++dy)
          for (int dx = -2; dx <= 2; ++dx) {
            const planner_core::Cell cell{c0.x + dx, c0.y + dy};
            if (map.contains(cell))
              changed.at(cell) = (k % 2 == 0) ? map.at(cell) : std::max<std::uint8_t>(map.at(cell), 200);
          }
        pub->publish(ros_conversions::to_occupancy_grid(changed, "map", ros_conversions::now()));
        if (k % 20 == 0) rss_samples.emplace_back(micros(t_begin, BenchClock::now()) * 1e-6, process_rss_kb(child));
      }
    }
    for (auto& t : threads) t.join();
    seconds = micros(t_begin, BenchClock::now()) * 1e-6;
    rss_end_kb = process_rss_kb(child);
    // The planner is not broken by what it was sent: a plain request still plans.
    auto after = calls[0]->call(make_request(0, 0, start, goal), 10000ms);
    plans_after = !after.plan().poses().empty();
    for (auto& n : nodes) n->stop();
    publisher_node.stop();
  } catch (const std::exception& e) {
    std::cerr << "alphanav bench flood: " << e.what() << "\n";
    rc = 1;
  }
  stop_child(child);
  if (rc != 0) return rc;

  std::size_t total = 0, answered = 0, expected = 0;
  std::vector<double> all;
  for (const auto& t : tallies) {
    total += t.answered + t.unanswered;
    answered += t.answered;
    expected += t.as_expected;
    all.insert(all.end(), t.rtt_us.begin(), t.rtt_us.end());
  }
  const auto mb = [](std::uint64_t kb) { return static_cast<double>(kb) / 1024.0; };
  const double growth_mb = mb(rss_end_kb) - mb(rss_warm_kb);
  if (o.has("--json")) {
    json::JsonWriter j(std::cout);
    j.begin_object()
        .field("map", map_path)
        .field("clients", clients)
        .field("requests_per_client", requests)
        .field("in_flight", in_flight)
        .field("requests", total)
        .field("answered", answered)
        .field("as_expected", expected)
        .field("seconds", seconds)
        .field("rtt_p50_us", quantile(all, 0.5))
        .field("rtt_p99_us", quantile(all, 0.99))
        .field("server_rss_warm_mb", mb(rss_warm_kb))
        .field("server_rss_end_mb", mb(rss_end_kb))
        .field("server_rss_growth_mb", growth_mb)
        .field("plans_after_flood", plans_after);
    if (soak) {
      j.field("rate_hz", rate).field("duration_s", duration).key("server_rss_samples").begin_array();
      for (const auto& [t, kb] : rss_samples) j.begin_array().value(t).value(mb(kb)).end_array();
      j.end_array();
    }
    j.key("kinds").begin_array();
    for (int k = 0; k < kKindCount; ++k) {
      const auto& t = tallies[static_cast<std::size_t>(k)];
      j.begin_object()
          .field("kind", kKinds[k].name)
          .field("answered", t.answered)
          .field("unanswered", t.unanswered)
          .field("as_expected", t.as_expected)
          .field("rtt_p50_us", quantile(t.rtt_us, 0.5))
          .field("rtt_p99_us", quantile(t.rtt_us, 0.99))
          .end_object();
    }
    j.end_array().end_object();
    std::cout << "\n";
  } else {
    std::printf("%d clients x %d requests, up to %d in flight each: %zu answered of %zu (%zu as expected) in %.1f s\n",
                clients, requests, in_flight, answered, total, expected, seconds);
    std::printf("%-18s %9s %11s %11s %12s %12s\n", "kind", "answered", "unanswered", "as expected", "rtt p50 [us]",
                "rtt p99 [us]");
    for (int k = 0; k < kKindCount; ++k) {
      const auto& t = tallies[static_cast<std::size_t>(k)];
      std::printf("%-18s %9zu %11zu %11zu %12.0f %12.0f\n", kKinds[k].name, t.answered, t.unanswered, t.as_expected,
                  quantile(t.rtt_us, 0.5), quantile(t.rtt_us, 0.99));
    }
    std::printf(
        "all: rtt p50 %.0f us, p99 %.0f us; server RSS %.1f MB after warm-up, %.1f MB at the end (%+.2f MB); "
        "a plain request plans after the flood: %s\n",
        quantile(all, 0.5), quantile(all, 0.99), mb(rss_warm_kb), mb(rss_end_kb), growth_mb,
        plans_after ? "yes" : "NO");
  }
  return answered == total && expected == total && plans_after ? 0 : 1;
}

}  // namespace alphanav::cli
