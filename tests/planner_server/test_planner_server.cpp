// planner_server over DDS: a costmap publisher and a GetPlan client on their
// own participants (as separate processes are), against the real component.
#include <catch2/catch.hpp>

#include <action_msgs/srv/CancelGoal.h>
#include <alphanav_msgs/msg/PlannerStats.h>
#include <nav2_msgs/action/ComputePathThroughPoses.h>
#include <nav2_msgs/action/ComputePathToPose.h>
#include <nav2_msgs/msg/Costmap.h>
#include <nav2_msgs/msg/CostmapUpdate.h>
#include <nav_msgs/msg/OccupancyGrid.h>
#include <nav_msgs/srv/GetPlan.h>
#include <rcl_interfaces/msg/ParameterType.h>
#include <rcl_interfaces/srv/SetParameters.h>

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <future>
#include <mutex>
#include <thread>

#include "../support/wait_until.hpp"
#include "alphanav/costmap_2d/inflation.hpp"
#include "alphanav/map_io/map_io.hpp"
#include "alphanav/map_io/scenarios.hpp"
#include "alphanav/planner_core/astar.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/ros_conversions/costmap_messages.hpp"
#include "alphanav/ros_conversions/planner_stats.hpp"
#include "alphanav/runtime/component.hpp"
#include "planner_server/planner_client.hpp"

using namespace alphanav;
using namespace std::chrono_literals;
using nav_msgs::srv::GetPlan;

namespace {

// An open 6 m x 4 m costmap at 0.05 m, origin (-1, -1).
planner_core::Costmap open_costmap() {
  return planner_core::Costmap(120, 80, 0.05, -1.0, -1.0);
}

// A pose at (x, y) [m], facing +x.
geometry_msgs::msg::PoseStamped map_pose(double x, double y, const std::string& frame = "map") {
  geometry_msgs::msg::PoseStamped p;
  p.header().frame_id(frame);
  p.pose().position().x(x);
  p.pose().position().y(y);
  p.pose().orientation().w(1.0);
  return p;
}

struct Harness {
  std::shared_ptr<runtime::Context> peer = std::make_shared<runtime::Context>();
  runtime::Node node{{"test_client", "/", {}, {}, peer}};
  std::shared_ptr<runtime::Publisher<nav_msgs::msg::OccupancyGrid>> costmap =
      node.create_publisher<nav_msgs::msg::OccupancyGrid>("/ps_test/costmap", runtime::QoS::latched());
  std::shared_ptr<runtime::Client<GetPlan>> client = node.create_client<GetPlan>("/ps_test/plan");
  std::mutex m;
  std::condition_variable cv;
  std::vector<alphanav_msgs::msg::PlannerStats> stats;
  std::shared_ptr<runtime::Subscription<alphanav_msgs::msg::PlannerStats>> stats_sub =
      node.create_subscription<alphanav_msgs::msg::PlannerStats>(
          "/ps_test/planner/stats", runtime::QoS::default_profile(), [this](const alphanav_msgs::msg::PlannerStats& s) {
            std::lock_guard<std::mutex> lock(m);
            stats.push_back(s);
            cv.notify_all();
          });
  Harness() { node.start(); }
  ~Harness() { node.stop(); }

  void publish(const planner_core::Costmap& c, double age = 0.0) {
    auto stamp = ros_conversions::now();
    stamp.sec(stamp.sec() - static_cast<std::int32_t>(age));
    costmap->publish(ros_conversions::to_occupancy_grid(c, "map", stamp));
    delivered();
  }
  // Once the server's costmap reader has acknowledged what was published, its
  // callback is queued on the server's strand before any request sent after: a
  // condition with a deadline, where a sleep only hoped the costmap had arrived.
  void delivered() {
    if (costmap->matched_count() > 0) REQUIRE(costmap->wait_for_all_acked(30000ms));
  }
  void server_has_costmap() {
    REQUIRE(costmap->wait_for_matched(1, 30000ms));
    delivered();
  }
  GetPlan::Response plan(double sx, double sy, double gx, double gy, float tolerance = 0.0f,
                         const std::string& frame = "map") {
    GetPlan::Request r;
    r.start(map_pose(sx, sy, frame));
    r.goal(map_pose(gx, gy, frame));
    r.tolerance(tolerance);
    return client->call(r, 60000ms);  // a deadline for a loaded machine (six queued Dijkstra searches)
  }
  // The stats topic is volatile: until the server's writer has matched our reader
  // (which our reader's own match does not tell), its stats are lost. Probe with
  // requests in a frame no costmap has (answered with an error, leaving the policy
  // as it was) until one's stats arrive; the test's requests are numbered after them.
  std::uint64_t probes = 0;
  void stats_flowing() {
    REQUIRE(stats_sub->wait_for_matched(1, 30s));
    const bool flowing = test::repeat_until(
        [&] {
          plan(0, 0, 1, 1, 0.0f, "probe_frame");
          ++probes;
        },
        [&] {
          std::lock_guard<std::mutex> lock(m);
          return !stats.empty();
        },
        200ms, 60s);
    REQUIRE(flowing);
  }
  // The stats of the test's request n (1-based, after the probes), waiting for it.
  alphanav_msgs::msg::PlannerStats stats_of(std::size_t n) {
    const std::uint64_t id = probes + n;
    std::unique_lock<std::mutex> lock(m);
    auto find = [&] {
      for (const auto& s : stats)
        if (s.request_id() == id) return &s;
      return static_cast<const alphanav_msgs::msg::PlannerStats*>(nullptr);
    };
    cv.wait_for(lock, 60s, [&] { return find() != nullptr; });  // a deadline for a loaded machine
    const auto* found = find();
    REQUIRE(found != nullptr);
    return *found;
  }
};

runtime::NodeOptions server_options(double costmap_timeout = 5.0) {
  runtime::NodeOptions o{"planner_server", "/ps_test", {}, {}, nullptr};
  o.parameters["costmap_timeout"] = {costmap_timeout, "test"};
  o.parameters["path_deviation_tolerance"] = {0.3, "test"};
  return o;
}

double optimum(const planner_core::Costmap& m, planner_core::Cell s, planner_core::Cell g) {
  return planner_core::cost_to_goal(m, {}, g)[m.index(s)];
}

// Holds a node's strand (a task that waits) until released, so requests sent
// meanwhile queue in a known order behind it. Released at the latest when it
// goes, so a failed check cannot leave the server unable to stop.
class StrandGate {
 public:
  explicit StrandGate(runtime::Node& node) {
    node.post([open = open_.get_future().share()] { open.wait(); });
  }
  ~StrandGate() { release(); }
  void release() {
    if (!released_) open_.set_value();
    released_ = true;
  }

 private:
  std::promise<void> open_;
  bool released_ = false;
};

// An action's client as rclcpp_action's uses the wire: send_goal, then
// get_result (answered when the goal ends). Goal ids are 1, 2, … in order.
template <class A>
struct ActionCaller {
  std::shared_ptr<runtime::Client<typename A::SendGoal>> send;
  std::shared_ptr<runtime::Client<typename A::GetResult>> result;
  std::shared_ptr<runtime::Client<action_msgs::srv::CancelGoal>> cancel_client;
  std::uint8_t next_id = 1;
  ActionCaller(runtime::Node& node, const std::string& action)
      : send(node.create_client<typename A::SendGoal>(action + "/_action/send_goal")),
        result(node.create_client<typename A::GetResult>(action + "/_action/get_result")),
        cancel_client(node.create_client<action_msgs::srv::CancelGoal>(action + "/_action/cancel_goal")) {
    REQUIRE(send->wait_for_service(60s));
    REQUIRE(result->wait_for_service(60s));
    REQUIRE(cancel_client->wait_for_service(60s));
  }
  std::future<typename A::SendGoal::Response> send_async(const runtime::GoalId& id, const typename A::Goal& goal) {
    typename A::SendGoal::Request req;
    req.goal_id(runtime::to_uuid(id));
    req.goal(goal);
    auto reply = send->async_send_request(req, 60s);
    REQUIRE(send->wait_for_requests_acked(60000ms));  // the server's handling is queued on its strand
    return reply;
  }
  std::future<action_msgs::srv::CancelGoal::Response> cancel_async(const runtime::GoalId& id) {
    action_msgs::srv::CancelGoal::Request req;
    req.goal_info().goal_id(runtime::to_uuid(id));
    auto reply = cancel_client->async_send_request(req, 60s);
    REQUIRE(cancel_client->wait_for_requests_acked(60000ms));
    return reply;
  }
  typename A::GetResult::Response result_of(const runtime::GoalId& id) {
    typename A::GetResult::Request rr;
    rr.goal_id(runtime::to_uuid(id));
    return result->call(rr, 60000ms);
  }
  typename A::GetResult::Response run(const typename A::Goal& goal) {
    typename A::SendGoal::Request req;
    runtime::GoalId id{};
    id[15] = next_id++;
    req.goal_id(runtime::to_uuid(id));
    req.goal(goal);
    REQUIRE(send->call(req, 60000ms).accepted());
    typename A::GetResult::Request rr;
    rr.goal_id(req.goal_id());
    return result->call(rr, 60000ms);
  }
};

}  // namespace

TEST_CASE("planner_server: initial plan, reuse, replan, goal change, over GetPlan") {
  Harness h;
  auto costmap = open_costmap();
  h.publish(costmap);  // before the server exists: it must get it latched
  auto server = runtime::ComponentRegistry::instance().create("planner_server", server_options());
  server->start();
  REQUIRE(h.client->wait_for_service(10s));
  h.server_has_costmap();
  h.stats_flowing();

  auto res = h.plan(0.0, 0.0, 4.0, 2.0);
  REQUIRE(res.plan().poses().size() > 2);
  CHECK(res.plan().header().frame_id() == "map");
  CHECK(res.plan().poses().front().pose().position().x() == Approx(0.0));
  CHECK(res.plan().poses().back().pose().position().x() == Approx(4.0));
  CHECK(res.plan().poses().back().pose().position().y() == Approx(2.0));
  auto s = h.stats_of(1);
  CHECK(s.reason() == "initial");
  CHECK(s.algorithm() == "dstar_lite");
  CHECK(s.error_code() == 0);
  CHECK(s.path_cost() == Approx(optimum(costmap, {20, 20}, {100, 60})).epsilon(1e-9));
  CHECK(s.path_length() > 4.4);

  // The robot moves along the path: the rest of the same path comes back.
  const auto& mid = res.plan().poses()[10].pose().position();
  auto reuse = h.plan(mid.x(), mid.y(), 4.0, 2.0);
  CHECK(h.stats_of(2).reason() == "reuse");
  CHECK(h.stats_of(2).expanded() == 0);
  CHECK(h.stats_of(2).compared_cells() == 0);  // no costmap since the plan: nothing to read
  CHECK(reuse.plan().poses().size() < res.plan().poses().size());

  // A wall appears across the straight line: costs only rose, so D* Lite's
  // guided search answers.
  for (int y = 0; y < 60; ++y) costmap.at({60, y}) = planner_core::cost::kLethal;
  h.publish(costmap);
  h.plan(mid.x(), mid.y(), 4.0, 2.0);
  s = h.stats_of(3);
  CHECK(s.reason() == "replan");
  CHECK(s.repair() == "guided");
  CHECK(s.changed_cells() == 60);
  CHECK(s.compared_cells() == 60);  // the box the wall changed, not the map
  const auto mid_cell = *costmap.world_to_cell(mid.x(), mid.y());
  INFO("mid " << mid.x() << "," << mid.y() << " cell " << mid_cell.x << "," << mid_cell.y);
  CHECK(s.path_cost() == Approx(optimum(costmap, mid_cell, {100, 60})).epsilon(1e-9));

  // A new goal: from scratch.
  h.plan(mid.x(), mid.y(), 0.5, 2.5);
  CHECK(h.stats_of(4).reason() == "initial");
  server->stop();
}

TEST_CASE("planner_server: every error returns an empty path and a typed stats error") {
  Harness h;
  auto server = runtime::ComponentRegistry::instance().create("planner_server", server_options(2.0));
  server->start();
  REQUIRE(h.client->wait_for_service(10s));
  h.stats_flowing();
  std::size_t n = 0;
  auto expect_error = [&](const GetPlan::Response& r, int code, const std::string& text) {
    CHECK(r.plan().poses().empty());
    const auto s = h.stats_of(++n);
    CHECK(s.reason() == "error");
    CHECK(static_cast<int>(s.error_code()) == code);
    CHECK_THAT(s.error_message(), Catch::Contains(text));
  };
  expect_error(h.plan(0, 0, 1, 1), 20, "no costmap");
  auto costmap = open_costmap();
  for (int y = 0; y < 80; ++y) costmap.at({60, y}) = planner_core::cost::kLethal;  // a wall with no gap
  costmap.at({100, 60}) = planner_core::cost::kLethal;
  h.publish(costmap, 10.0);  // 10 s old: stale with costmap_timeout 2 s
  h.server_has_costmap();    // the server's reader matched (it may not have yet) and acknowledged it
  expect_error(h.plan(0, 0, 1, 1), 21, "s old");
  h.publish(costmap);
  expect_error(h.plan(0, 0, 1, 1, 0.0f, "odom"), 22, "frame 'odom'");
  expect_error(h.plan(std::nan(""), 0, 1, 1), 22, "not finite");
  expect_error(h.plan(-5, 0, 1, 1), 1, "start");
  expect_error(h.plan(0, 0, 9, 1), 2, "goal");
  expect_error(h.plan(0, 0, 4.0, 2.0), 4, "goal cell");  // the goal cell is lethal
  expect_error(h.plan(0, 0, 4.0, 1.0), 5, "no path");    // behind the wall
  // With a tolerance, the free cell next to the lethal goal is used instead.
  const auto ok = h.plan(4.0, 1.5, 4.0, 2.0, 0.1f);
  CHECK_FALSE(ok.plan().poses().empty());
  CHECK(h.stats_of(++n).error_code() == 0);
  // Empty frame ids (ros2 service call without a header) mean the costmap's frame.
  CHECK_FALSE(h.plan(3.5, 1.5, 4.5, 1.0, 0.0f, "").plan().poses().empty());
  server->stop();
}

TEST_CASE("PlannerClient returns the path with its stats, or a typed failure") {
  Harness h;
  auto costmap = open_costmap();
  for (int y = 0; y < 80; ++y) costmap.at({60, y}) = planner_core::cost::kLethal;  // a wall with no gap
  h.publish(costmap);
  auto server = runtime::ComponentRegistry::instance().create("planner_server", server_options());
  server->start();
  components::PlannerClient client(h.node, "/ps_test/plan", "/ps_test/planner/stats");
  REQUIRE(client.wait_for_service(10s));
  h.server_has_costmap();
  auto pose = [](double x, double y) {
    geometry_msgs::msg::PoseStamped p;
    p.header().frame_id("map");
    p.pose().position().x(x);
    p.pose().position().y(y);
    p.pose().orientation().w(1.0);
    return p;
  };
  const auto ok = client.plan(pose(0, 0), pose(1.5, 1.0), 0.0f, 5000ms);
  CHECK(ok.path.poses().size() > 10);
  CHECK(ok.has_stats);
  CHECK(ok.stats.reason() == "initial");
  try {
    client.plan(pose(0, 0), pose(4.0, 1.0), 0.0f, 5000ms);  // behind the wall
    FAIL("expected PlanningFailed");
  } catch (const components::PlanningFailed& e) {
    CHECK(e.code() == 5);
    CHECK_THAT(e.what(), Catch::Contains("no path"));
  }
  server->stop();
}

TEST_CASE("planner_server serves concurrent requests in order and loses none behind a slow one") {
  Harness h;
  h.publish(planner_core::Costmap(800, 800, 0.05, -1.0, -1.0));  // big and open: Dijkstra takes a while
  auto options = server_options();
  options.parameters["algorithm"] = {std::string("dijkstra"), "test"};
  // What is tested is order and no loss, not speed: six Dijkstra searches on a loaded
  // CPU may each take longer than the default 1 s budget.
  options.parameters["max_planning_time"] = {30.0, "test"};
  auto server = runtime::ComponentRegistry::instance().create("planner_server", options);
  server->start();
  REQUIRE(h.client->wait_for_service(10s));
  h.server_has_costmap();
  h.stats_flowing();
  std::vector<std::thread> callers;
  std::atomic<int> answered{0};
  for (int i = 0; i < 6; ++i)
    callers.emplace_back([&, i] {
      const auto r = h.plan(0.0, 0.0, 35.0 - i, 30.0 + 0.5 * i);  // a new goal each: a new search each
      if (!r.plan().poses().empty()) ++answered;
    });
  for (auto& t : callers) t.join();
  CHECK(answered == 6);
  for (std::size_t n = 1; n <= 6; ++n) CHECK(h.stats_of(n).request_id() == h.probes + n);
  server->stop();
}

TEST_CASE("planner_server: the stats carry reason, algorithm, repair and error as codes beside their texts") {
  namespace codes = ros_conversions::stats_codes;
  Harness h;
  auto costmap = open_costmap();
  h.publish(costmap);
  auto server = runtime::ComponentRegistry::instance().create("planner_server", server_options());
  server->start();
  REQUIRE(h.client->wait_for_service(10s));
  h.stats_flowing();
  std::size_t n = 0;
  auto agree = [](const alphanav_msgs::msg::PlannerStats& s) {
    CHECK(s.reason() == ros_conversions::reason_text(s.reason_code()));
    CHECK(s.algorithm() == ros_conversions::algorithm_text(s.algorithm_code()));
    CHECK(s.repair() == ros_conversions::repair_text(s.repair_code()));
  };
  // Until the latched costmap has arrived the answer is ERROR_NO_COSTMAP (deadline 10 s).
  alphanav_msgs::msg::PlannerStats s;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  do {
    h.plan(0.0, 0.0, 4.0, 2.0);
    s = h.stats_of(++n);
    agree(s);
    if (s.error_code() == codes::ERROR_NO_COSTMAP) CHECK(s.reason_code() == codes::REASON_ERROR);
  } while (s.error_code() == codes::ERROR_NO_COSTMAP && std::chrono::steady_clock::now() < deadline);
  CHECK(s.reason_code() == codes::REASON_INITIAL);
  CHECK(s.algorithm_code() == codes::ALGORITHM_DSTAR_LITE);
  CHECK(s.repair_code() == codes::REPAIR_NONE);
  CHECK(s.error_code() == codes::ERROR_NONE);
  // A wall across the straight line: answered, once the server has it, by the guided repair.
  for (int y = 0; y < 60; ++y) costmap.at({60, y}) = planner_core::cost::kLethal;
  h.publish(costmap);
  do {
    h.plan(0.0, 0.0, 4.0, 2.0);
    s = h.stats_of(++n);
    agree(s);
  } while (s.reason_code() == codes::REASON_REUSE && std::chrono::steady_clock::now() < deadline + 10s);
  CHECK(s.reason_code() == codes::REASON_REPLAN);
  CHECK(s.repair_code() == codes::REPAIR_GUIDED);
  // Errors: the core's code, and the server's own.
  h.plan(-5, 0, 1, 1);
  s = h.stats_of(++n);
  agree(s);
  CHECK(s.reason_code() == codes::REASON_ERROR);
  CHECK(s.error_code() == codes::ERROR_START_OUTSIDE_MAP);
  h.plan(0, 0, 1, 1, 0.0f, "odom");
  s = h.stats_of(++n);
  CHECK(s.error_code() == codes::ERROR_BAD_REQUEST);
  server->stop();
}

TEST_CASE("planner_server: ComputePathToPose answers with the optimal path and Nav2's error codes") {
  using Action = nav2_msgs::action::ComputePathToPose;
  Harness h;
  auto costmap = open_costmap();
  for (int y = 0; y < 60; ++y) costmap.at({60, y}) = planner_core::cost::kLethal;  // a wall to go round
  h.publish(costmap);
  runtime::NodeOptions o = server_options(0.0);  // never stale: the test is not about age
  o.parameters["tolerance"] = {0.0, "test"};
  auto server = runtime::ComponentRegistry::instance().create("planner_server", o);
  server->start();
  ActionCaller<Action> action(h.node, "/ps_test/compute_path_to_pose");
  h.server_has_costmap();
  h.stats_flowing();
  // A goal from (sx, sy) to (gx, gy).
  auto run = [&](double sx, double sy, double gx, double gy, const std::string& planner_id, bool use_start) {
    Action::Goal g;
    g.planner_id(planner_id);
    g.use_start(use_start);
    g.start(map_pose(sx, sy));
    g.goal(map_pose(gx, gy));
    return action.run(g);
  };
  auto ok = run(0.0, 0.0, 4.0, 2.0, "GridBased", true);
  CHECK(ok.status() == 4);
  CHECK(ok.result().error_code() == 0);
  REQUIRE(ok.result().path().poses().size() > 2);
  CHECK(ok.result().path().poses().back().pose().position().x() == Approx(4.0));
  const auto s = h.stats_of(1);  // the action's plan is a request like GetPlan's
  CHECK(s.error_code() == 0);
  CHECK(s.path_cost() == Approx(optimum(costmap, {20, 20}, {100, 60})).epsilon(1e-9));
  // An empty planner_id names the one planner there is (Nav2's rule with one plugin).
  CHECK(run(0.0, 0.0, 4.0, 2.0, "", true).status() == 4);
  const auto bad_planner = run(0.0, 0.0, 4.0, 2.0, "AStar", true);
  CHECK(bad_planner.status() == 6);
  CHECK(bad_planner.result().error_code() == 201);
  CHECK_THAT(bad_planner.result().error_msg(), Catch::Contains("AStar"));
  CHECK(run(0.0, 0.0, 40.0, 2.0, "", true).result().error_code() == 204);
  CHECK(run(-40.0, 0.0, 4.0, 2.0, "", true).result().error_code() == 203);
  CHECK(run(0.0, 0.0, 2.0, 0.0, "", true).result().error_code() == 206);   // in the wall
  CHECK(run(0.0, 0.0, 4.0, 2.0, "", false).result().error_code() == 202);  // no /tf here
  server->stop();
}

TEST_CASE("planner_server: diff_threshold set while running, checked and then used by each planner's next plan") {
  Harness h;
  h.publish(open_costmap());
  auto server = runtime::ComponentRegistry::instance().create("planner_server", server_options());
  server->start();
  REQUIRE(h.client->wait_for_service(10s));
  h.server_has_costmap();
  h.stats_flowing();
  h.plan(0.0, 0.0, 4.0, 2.0);
  CHECK(h.stats_of(1).reason() == "initial");
  h.plan(0.0, 0.0, 4.0, 2.0);
  CHECK(h.stats_of(2).reason() == "reuse");
  auto set = h.node.create_client<rcl_interfaces::srv::SetParameters>("/ps_test/planner_server/set_parameters");
  REQUIRE(set->wait_for_service(60s));
  auto set_threshold = [&](std::int64_t value) {
    rcl_interfaces::srv::SetParameters::Request req;
    rcl_interfaces::msg::Parameter p;
    p.name("diff_threshold");
    p.value().type(rcl_interfaces::msg::ParameterType_Constants::PARAMETER_INTEGER);
    p.value().integer_value(value);
    req.parameters({p});
    return set->call(req, 60000ms).results().at(0);
  };
  const auto refused = set_threshold(300);
  CHECK_FALSE(refused.successful());
  CHECK_THAT(refused.reason(), Catch::Contains("diff_threshold") && Catch::Contains("maximum 253"));
  h.plan(0.0, 0.0, 4.0, 2.0);
  CHECK(h.stats_of(3).reason() == "reuse");  // a refused set changes nothing
  CHECK(set_threshold(10).successful());
  h.plan(0.0, 0.0, 4.0, 2.0);
  CHECK(h.stats_of(4).reason() == "initial");  // the policy anew, under the new threshold
  server->stop();
}

TEST_CASE("planner_server: ComputePathToPose on tb3_sandbox's costmap_raw meets the shared events' optimal costs") {
  using Action = nav2_msgs::action::ComputePathToPose;
  const std::string dir = std::string(ALPHANAV_SHARED_DIR) + "/benchmarks/nav2_maps/";
  if (!std::filesystem::exists(dir + "scenarios/tb3_sandbox_events.tsv")) {
    WARN("skipped: shared data " << dir << "scenarios/tb3_sandbox_events.tsv is absent");
    return;
  }
  // Nav2's costmap as the nav2_bringup defaults inflate it, sent raw (no occupancy round trip).
  const planner_core::Costmap source = map_io::to_costmap(map_io::load_occupancy_map(dir + "tb3_sandbox.yaml"));
  planner_core::Costmap costmap;
  costmap_2d::Inflator({0.22, 0.7, 3.0}, source.resolution).inflate(source, costmap);
  const auto events = map_io::load_replan_events(dir + "scenarios/tb3_sandbox_events.tsv", source.height);
  Harness h;
  auto raw_pub = h.node.create_publisher<nav2_msgs::msg::Costmap>("/ps_test/costmap_raw", runtime::QoS::latched());
  raw_pub->publish(ros_conversions::to_costmap_raw(costmap, "map", ros_conversions::now()));
  runtime::NodeOptions o = server_options(0.0);  // never stale: the test is not about age
  o.parameters["costmap_type"] = {std::string("costmap_raw"), "test"};
  o.parameters["costmap_topic"] = {std::string("costmap_raw"), "test"};
  o.parameters["tolerance"] = {0.0, "test"};
  auto server = runtime::ComponentRegistry::instance().create("planner_server", o);
  server->start();
  REQUIRE(raw_pub->wait_for_matched(1, 30000ms));
  REQUIRE(raw_pub->wait_for_all_acked(30000ms));
  ActionCaller<Action> action(h.node, "/ps_test/compute_path_to_pose");
  h.stats_flowing();
  auto world = [&](planner_core::Cell c) {
    double x, y;
    costmap.cell_to_world(c, x, y);
    return map_pose(x, y);
  };
  std::size_t n = 0;
  for (const auto& e : events) {
    if (e.ev != 1) continue;  // each pair's first event: the optimum before any obstacle
    INFO("pair " << e.id);
    Action::Goal g;
    g.use_start(true);
    g.start(world(e.robot));
    g.goal(world(e.goal));
    const auto r = action.run(g);
    REQUIRE(r.status() == 4);
    const auto s = h.stats_of(++n);
    CHECK(std::abs(s.path_cost() - e.opt_cost_before) <= std::max(0.051, 1e-5 * e.opt_cost_before));
    CHECK(r.result().path().poses().size() > 2);
  }
  CHECK(n >= 10);
  server->stop();
}

TEST_CASE("planner_server: a cancel or a newer goal ends a ComputePathToPose goal before its plan or during it") {
  using Action = nav2_msgs::action::ComputePathToPose;
  namespace codes = alphanav_msgs::msg::PlannerStats_Constants;
  Harness h;
  // 20 m x 20 m with a wall open at the top only: a plan of tens of thousands
  // of expansions, so its cancel check (once per 1024) runs many times.
  planner_core::Costmap costmap(400, 400, 0.05, -1.0, -1.0);
  for (int y = 0; y < 380; ++y) costmap.at({200, y}) = planner_core::cost::kLethal;
  h.publish(costmap);
  runtime::NodeOptions o = server_options(0.0);  // never stale: a loaded machine may take seconds per section
  o.parameters["tolerance"] = {0.0, "test"};
  auto server = runtime::ComponentRegistry::instance().create("planner_server", o);
  server->start();
  ActionCaller<Action> action(h.node, "/ps_test/compute_path_to_pose");
  h.server_has_costmap();
  h.stats_flowing();
  Action::Goal far;  // round the wall: (0, 0) → (18, 0)
  far.use_start(true);
  far.start(map_pose(0.0, 0.0));
  far.goal(map_pose(18.0, 0.0));
  runtime::GoalId a{}, b{}, c{}, d{}, e{};
  a[15] = 101, b[15] = 102, c[15] = 103, d[15] = 104, e[15] = 105;
  std::size_t plans = 0;  // the server's plans so far (their stats are numbered)
  // In the first two sections the goal's plan is queued behind its
  // acceptance and before the cancel or newer goal is sent: only the plan's
  // cancel check can serve those, and its stats show the search it stopped.

  SECTION("a cancel that arrives during the plan stops the search: CANCELED") {
    StrandGate before_accept(*server);
    auto accepted = action.send_async(a, far);
    StrandGate before_plan(*server);  // queued behind the goal's acceptance, before its plan
    before_accept.release();
    REQUIRE(accepted.get().accepted());
    auto canceling = action.cancel_async(a);  // queued behind the plan: only its cancel check serves it
    before_plan.release();
    CHECK(action.result_of(a).status() == 5);  // CANCELED
    const auto stopped = h.stats_of(++plans);
    CHECK(stopped.error_code() == codes::ERROR_CANCELLED);
    const auto reply = canceling.get();
    CHECK(reply.return_code() == 0);
    REQUIRE(reply.goals_canceling().size() == 1);
    CHECK(runtime::to_goal_id(reply.goals_canceling()[0].goal_id()) == a);
  }
  SECTION("a newer goal that arrives during the plan preempts it: ABORTED, then the newer one planned") {
    StrandGate before_accept(*server);
    auto accepted = action.send_async(a, far);
    StrandGate before_plan(*server);
    before_accept.release();
    REQUIRE(accepted.get().accepted());
    auto newer = action.send_async(b, far);
    before_plan.release();
    const auto preempted = action.result_of(a);
    CHECK(preempted.status() == 6);  // ABORTED
    CHECK(preempted.result().error_code() == 200);
    CHECK_THAT(preempted.result().error_msg(), Catch::Contains("preempted"));
    CHECK(h.stats_of(++plans).error_code() == codes::ERROR_CANCELLED);
    CHECK(newer.get().accepted());
    const auto planned = action.result_of(b);
    CHECK(planned.status() == 4);
    CHECK(h.stats_of(++plans).path_cost() == Approx(optimum(costmap, {20, 20}, {380, 20})).epsilon(1e-9));
  }
  SECTION("before the goal runs: a cancel ends it CANCELED, a newer goal preempts it") {
    {
      StrandGate gate(*server);
      auto accepted = action.send_async(c, far);
      auto canceling = action.cancel_async(c);
      gate.release();
      CHECK(accepted.get().accepted());
      CHECK(canceling.get().return_code() == 0);
      CHECK(action.result_of(c).status() == 5);
    }
    {
      StrandGate gate(*server);
      auto first = action.send_async(d, far);
      auto second = action.send_async(e, far);
      gate.release();
      CHECK(first.get().accepted());
      CHECK(second.get().accepted());
      const auto preempted = action.result_of(d);
      CHECK(preempted.status() == 6);
      CHECK_THAT(preempted.result().error_msg(), Catch::Contains("preempted"));
      const auto planned = action.result_of(e);
      CHECK(planned.status() == 4);
      CHECK(planned.result().path().poses().size() > 2);
    }
  }
  server->stop();
}

TEST_CASE("planner_server: costmap_raw and its update windows plan as the one full message would") {
  Harness h;
  auto raw_pub = h.node.create_publisher<nav2_msgs::msg::Costmap>("/ps_test/costmap_raw", runtime::QoS::latched());
  auto updates_pub =
      h.node.create_publisher<nav2_msgs::msg::CostmapUpdate>("/ps_test/costmap_raw_updates", runtime::QoS::latched());
  planner_core::Costmap costmap = open_costmap();
  const auto stamp = ros_conversions::now();
  // The whole map, stamped `stamp` + `later` s; `broken`: its data one cell short.
  auto full = [&](const planner_core::Costmap& c, int later = 0, bool broken = false) {
    nav2_msgs::msg::Costmap m;
    m.header().frame_id("map");
    auto t = stamp;
    t.sec(t.sec() + later);
    m.header().stamp(t);
    m.metadata().size_x(static_cast<std::uint32_t>(c.width));
    m.metadata().size_y(static_cast<std::uint32_t>(c.height));
    m.metadata().resolution(static_cast<float>(c.resolution));
    m.metadata().origin().position().x(c.origin_x);
    m.metadata().origin().position().y(c.origin_y);
    m.metadata().origin().orientation().w(1.0);
    m.data(c.cells);
    if (broken) m.data().pop_back();
    raw_pub->publish(m);
    if (raw_pub->matched_count() > 0) REQUIRE(raw_pub->wait_for_all_acked(30000ms));
  };
  // A window of `c` [cells], stamped 1 s after the first full map's stamp, or `age` s before it when age > 0.
  auto update = [&](const planner_core::Costmap& c, std::uint32_t x, std::uint32_t y, std::uint32_t w, std::uint32_t hh,
                    int age = 0) {
    nav2_msgs::msg::CostmapUpdate u;
    u.header().frame_id("map");
    auto t = stamp;
    t.sec(age > 0 ? t.sec() - age : t.sec() + 1);
    u.header().stamp(t);
    u.x(x);
    u.y(y);
    u.size_x(w);
    u.size_y(hh);
    for (std::uint32_t yy = y; yy < y + hh; ++yy)
      for (std::uint32_t xx = x; xx < x + w; ++xx)
        u.data().push_back(c.contains({static_cast<int>(xx), static_cast<int>(yy)})
                               ? c.at({static_cast<int>(xx), static_cast<int>(yy)})
                               : std::uint8_t{0});
    updates_pub->publish(u);
    REQUIRE(updates_pub->wait_for_matched(1, 30000ms));
    REQUIRE(updates_pub->wait_for_all_acked(30000ms));
  };
  full(costmap);
  auto o = server_options();
  o.parameters["costmap_type"] = {std::string("costmap_raw"), "test"};
  o.parameters["costmap_topic"] = {std::string("costmap_raw"), "test"};
  auto server = runtime::ComponentRegistry::instance().create("planner_server", o);
  server->start();
  REQUIRE(h.client->wait_for_service(60s));
  REQUIRE(raw_pub->wait_for_matched(1, 30000ms));
  full(costmap);  // acknowledged by the server's reader now
  h.stats_flowing();

  h.plan(0.0, 0.0, 4.0, 2.0);
  CHECK(h.stats_of(1).path_cost() == Approx(optimum(costmap, {20, 20}, {100, 60})).epsilon(1e-9));
  // A wall in one update window: the diff reads that window, and the plan goes round.
  for (int y = 0; y < 60; ++y) costmap.at({60, y}) = planner_core::cost::kLethal;
  update(costmap, 60, 0, 1, 60);
  h.plan(0.0, 0.0, 4.0, 2.0);
  auto s = h.stats_of(2);
  CHECK(s.reason() == "replan");
  CHECK(s.changed_cells() == 60);
  CHECK(s.compared_cells() == 60);  // the window, not the map
  CHECK(s.path_cost() == Approx(optimum(costmap, {20, 20}, {100, 60})).epsilon(1e-9));
  // Updates that cannot belong to this map change nothing: a window past its edge, and one older than it.
  planner_core::Costmap cleared = costmap;
  for (int y = 0; y < 60; ++y) cleared.at({60, y}) = 0;
  update(cleared, 118, 0, 4, 2);
  update(cleared, 60, 0, 1, 60, /*age=*/10);
  h.plan(0.0, 0.0, 4.0, 2.0);
  CHECK(h.stats_of(3).reason() == "reuse");
  // A full map refused (its data short): the publisher's updates are for that map, so none patches the last good one.
  full(cleared, /*later=*/2, /*broken=*/true);
  auto t3 = stamp;
  t3.sec(t3.sec() + 3);
  {
    nav2_msgs::msg::CostmapUpdate u;
    u.header().frame_id("map");
    u.header().stamp(t3);
    u.x(60);
    u.size_x(1);
    u.size_y(60);
    u.data().assign(60, 0);  // the wall gone
    updates_pub->publish(u);
    REQUIRE(updates_pub->wait_for_all_acked(30000ms));
  }
  h.plan(0.0, 0.0, 4.0, 2.0);
  CHECK(h.stats_of(4).reason() == "reuse");  // the wall stands: the update was not used
  // The whole map in one message, equal to what the updates made: nothing differs.
  full(costmap, /*later=*/4);
  h.plan(0.0, 0.0, 4.0, 2.0);
  CHECK(h.stats_of(5).reason() == "reuse");
  CHECK(h.stats_of(5).path_cost() == Approx(s.path_cost()).epsilon(1e-12));
  server->stop();
}

TEST_CASE("planner_server: ComputePathThroughPoses plans leg by leg, and a goal sent again reuses each leg") {
  using Action = nav2_msgs::action::ComputePathThroughPoses;
  Harness h;
  auto costmap = open_costmap();
  for (int y = 0; y < 60; ++y) costmap.at({60, y}) = planner_core::cost::kLethal;
  h.publish(costmap);
  runtime::NodeOptions o = server_options(0.0);  // never stale: the test is not about age
  o.parameters["tolerance"] = {0.0, "test"};
  o.parameters["max_through_poses"] = {std::int64_t{3}, "test"};
  auto server = runtime::ComponentRegistry::instance().create("planner_server", o);
  server->start();
  ActionCaller<Action> action(h.node, "/ps_test/compute_path_through_poses");
  h.server_has_costmap();
  h.stats_flowing();
  const auto pose = [](double x, double y) { return map_pose(x, y); };
  auto run = [&](const std::vector<geometry_msgs::msg::PoseStamped>& goals, const std::string& planner_id = "") {
    Action::Goal g;
    g.planner_id(planner_id);
    g.use_start(true);
    g.start(pose(0.0, 0.0));
    g.goals(goals);
    return action.run(g);
  };
  const std::vector<geometry_msgs::msg::PoseStamped> via{pose(1.0, 2.0), pose(4.0, 2.0), pose(4.0, 0.0)};
  const auto ok = run(via);
  REQUIRE(ok.status() == 4);
  CHECK(ok.result().error_code() == 0);
  const auto& poses = ok.result().path().poses();
  REQUIRE(poses.size() > 3);
  CHECK(poses.front().pose().position().x() == Approx(0.0));
  CHECK(poses.back().pose().position().x() == Approx(4.0));
  CHECK(poses.back().pose().position().y() == Approx(0.0));
  // Through each pose, each once (the legs joined without repeating their ends).
  for (const auto& v : via) {
    int hits = 0;
    for (const auto& q : poses)
      hits += std::hypot(q.pose().position().x() - v.pose().position().x(),
                         q.pose().position().y() - v.pose().position().y()) < 1e-9;
    CHECK(hits == 1);
  }
  // One request per leg, each optimal: from (0, 0), then from each pose to the next.
  const planner_core::Cell cells[] = {{20, 20}, {40, 60}, {100, 60}, {100, 20}};
  for (std::size_t k = 0; k < 3; ++k) {
    const auto s = h.stats_of(k + 1);
    CHECK(s.reason() == "initial");
    CHECK(s.path_cost() == Approx(optimum(costmap, cells[k], cells[k + 1])).epsilon(1e-9));
  }
  // The same goal again (bt_navigator replanning): every leg is its policy's reuse.
  REQUIRE(run(via).status() == 4);
  for (std::size_t k = 4; k <= 6; ++k) CHECK(h.stats_of(k).reason() == "reuse");
  const auto none = run({});
  CHECK(none.status() == 6);
  CHECK(none.result().error_code() == 309);  // NO_VIAPOINTS_GIVEN
  CHECK(run(via, "AStar").result().error_code() == 301);
  CHECK(run({pose(1, 1), pose(2, 1), pose(3, 1), pose(4, 1)}).result().error_code() == 300);  // over max_through_poses
  const auto wall = run({pose(1.0, 2.0), pose(2.0, 0.0)});  // the second pose is in the wall
  CHECK(wall.result().error_code() == 306);
  CHECK_THAT(wall.result().error_msg(), Catch::StartsWith("pose 1: "));
  server->stop();
}

TEST_CASE("planner_server: planner_plugins name the planners goals choose, each with its algorithm") {
  auto with = [](std::vector<std::string> ids) {
    runtime::NodeOptions o = server_options(0.0);  // never stale: the test is not about age
    o.parameters["planner_plugins"] = {std::move(ids), "test"};
    return o;
  };
  auto& registry = runtime::ComponentRegistry::instance();
  CHECK_THROWS_WITH(registry.create("planner_server", with({"A", "A"})),
                    Catch::Contains("planner_plugins") && Catch::Contains("'A' is listed twice"));
  CHECK_THROWS_WITH(registry.create("planner_server", with({})), Catch::Contains("at least one planner"));
  CHECK_THROWS_WITH(registry.create("planner_server", with({"a.b"})), Catch::Contains("'a.b' is not a planner_id"));
  auto bad_algorithm = with({"Fast"});
  bad_algorithm.parameters["Fast.algorithm"] = {std::string("rrt"), "test"};
  CHECK_THROWS_WITH(registry.create("planner_server", bad_algorithm), Catch::Contains("Fast.algorithm"));

  using Action = nav2_msgs::action::ComputePathToPose;
  Harness h;
  h.publish(open_costmap());
  auto o = with({"GridBased", "Fast"});
  o.parameters["Fast.algorithm"] = {std::string("astar"), "test"};
  auto server = registry.create("planner_server", o);
  server->start();
  ActionCaller<Action> action(h.node, "/ps_test/compute_path_to_pose");
  h.server_has_costmap();
  h.stats_flowing();
  Action::Goal g;
  g.use_start(true);
  g.start(map_pose(0.0, 0.0));
  g.goal(map_pose(4.0, 2.0));
  g.planner_id("Fast");
  CHECK(action.run(g).status() == 4);
  CHECK(h.stats_of(1).algorithm() == "astar");
  g.planner_id("GridBased");
  CHECK(action.run(g).status() == 4);
  CHECK(h.stats_of(2).algorithm() == "dstar_lite");
  g.planner_id("");  // two planners: an empty planner_id names neither (Nav2)
  const auto empty = action.run(g);
  CHECK(empty.result().error_code() == 201);
  CHECK_THAT(empty.result().error_msg(), Catch::Contains("GridBased, Fast"));
  server->stop();
}
