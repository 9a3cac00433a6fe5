// The navigator against the real planner_server, with /tf and the costmap
// from a test participant: goals in other frames, refused goals, and the
// goal checker (xy, then turning to the goal's yaw) with navigator/result.
#include <catch2/catch.hpp>

#include <alphanav_msgs/msg/NavigationResult.h>
#include <alphanav_msgs/msg/PlannerStats.h>
#include <geometry_msgs/msg/PoseStamped.h>
#include <geometry_msgs/msg/Twist.h>
#include <nav_msgs/msg/OccupancyGrid.h>
#include <nav_msgs/msg/Path.h>
#include <nav_msgs/srv/GetPlan.h>
#include <tf2_msgs/msg/TFMessage.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/ros_conversions/planner_stats.hpp"
#include "alphanav/runtime/component.hpp"

using namespace alphanav;
using namespace std::chrono_literals;

namespace {

struct World {
  std::shared_ptr<runtime::Context> peer = std::make_shared<runtime::Context>();
  runtime::Node node{{"nav_test_world", "/", {}, {}, peer}};
  std::shared_ptr<runtime::Publisher<nav_msgs::msg::OccupancyGrid>> costmap =
      node.create_publisher<nav_msgs::msg::OccupancyGrid>("/nav_test/costmap", runtime::QoS::latched());
  std::shared_ptr<runtime::Publisher<tf2_msgs::msg::TFMessage>> tf =
      node.create_publisher<tf2_msgs::msg::TFMessage>("/tf", runtime::QoS::default_profile());
  std::shared_ptr<runtime::Publisher<geometry_msgs::msg::PoseStamped>> goal =
      node.create_publisher<geometry_msgs::msg::PoseStamped>("/nav_test/goal_pose", runtime::QoS::default_profile());
  std::mutex m;
  std::condition_variable cv;
  std::optional<nav_msgs::msg::Path> path;
  std::optional<alphanav_msgs::msg::NavigationResult> result;
  geometry_msgs::msg::Twist cmd;
  std::size_t cmds = 0, moving_cmds = 0;  // all cmd_vel messages, and those that are not zero
  std::shared_ptr<runtime::Subscription<nav_msgs::msg::Path>> path_sub = node.create_subscription<nav_msgs::msg::Path>(
      "/nav_test/plan", runtime::QoS::default_profile(), [this](const nav_msgs::msg::Path& p) {
        std::lock_guard<std::mutex> lock(m);
        path = p;
        cv.notify_all();
      });
  std::shared_ptr<runtime::Subscription<alphanav_msgs::msg::NavigationResult>> result_sub =
      node.create_subscription<alphanav_msgs::msg::NavigationResult>(
          "/nav_test/navigator/result", runtime::QoS::latched(), [this](const alphanav_msgs::msg::NavigationResult& r) {
            std::lock_guard<std::mutex> lock(m);
            result = r;
            cv.notify_all();
          });
  std::shared_ptr<runtime::Subscription<geometry_msgs::msg::Twist>> cmd_sub =
      node.create_subscription<geometry_msgs::msg::Twist>("/nav_test/cmd_vel", runtime::QoS::default_profile(),
                                                          [this](const geometry_msgs::msg::Twist& t) {
                                                            std::lock_guard<std::mutex> lock(m);
                                                            cmd = t;
                                                            ++cmds;
                                                            if (t.linear().x() != 0.0 || t.angular().z() != 0.0)
                                                              ++moving_cmds;
                                                            cv.notify_all();
                                                          });
  // map -> odom is (1, 0.5), the robot at odom (rx, ry, ryaw): a thread keeps /tf fresh.
  std::atomic<double> rx{0}, ry{0}, ryaw{0};
  std::atomic<bool> running{true};
  std::thread tf_thread;
  std::unique_ptr<runtime::Node> planner, navigator;

  // real_planner false: no planner_server (the test serves /nav_test/plan itself).
  explicit World(bool start_navigator = true, std::vector<double> initial_goal = {}, bool real_planner = true) {
    node.start();
    costmap->publish(ros_conversions::to_occupancy_grid(planner_core::Costmap(120, 80, 0.05, -1.0, -1.0), "map",
                                                        ros_conversions::now()));
    tf_thread = std::thread([this] {
      while (running) {
        tf->publish(ros_conversions::planar_pose_tf(ros_conversions::now(), {1.0, 0.5, 0.0}, {rx, ry, ryaw}));
        std::this_thread::sleep_for(20ms);
      }
    });
    runtime::NodeOptions p{"planner_server", "/nav_test", {}, {}, nullptr};
    if (real_planner) planner = runtime::ComponentRegistry::instance().create("planner_server", p);
    runtime::NodeOptions n{"navigator", "/nav_test", {}, {}, nullptr};
    n.parameters["xy_goal_tolerance"] = {0.1, "test"};
    n.parameters["yaw_goal_tolerance"] = {0.2, "test"};
    if (!initial_goal.empty()) n.parameters["goal"] = {initial_goal, "test"};
    navigator = runtime::ComponentRegistry::instance().create("navigator", n);
    if (planner) planner->start();
    if (start_navigator) navigator->start();
  }
  ~World() {
    navigator->stop();
    if (planner) planner->stop();
    running = false;
    tf_thread.join();
    node.stop();
  }
  void send_goal(const std::string& frame, double x, double y, double yaw) {
    REQUIRE(goal->wait_for_matched(1, 5000ms));  // goal_pose is volatile: a goal sent unmatched is lost
    geometry_msgs::msg::PoseStamped g;
    g.header().frame_id(frame);
    g.header().stamp(ros_conversions::now());
    g.pose().position().x(x);
    g.pose().position().y(y);
    g.pose().orientation(ros_conversions::quaternion_from_yaw(yaw));
    goal->publish(g);
  }
  template <class Pred>
  bool wait(Pred pred, std::chrono::milliseconds timeout = 3000ms) {
    std::unique_lock<std::mutex> lock(m);
    return cv.wait_for(lock, timeout, [&] { return pred(); });
  }
};

}  // namespace

TEST_CASE("navigator: a goal in odom is planned to in map, a goal in an unknown frame is refused") {
  World w;
  w.send_goal("nowhere", 1.0, 0.0, 0.0);
  CHECK_FALSE(w.wait([&] { return w.path.has_value(); }, 1500ms));  // no plan for it
  {
    std::lock_guard<std::mutex> lock(w.m);
    CHECK(w.cmd.linear().x() == 0.0);
    CHECK(w.cmd.angular().z() == 0.0);
  }
  w.send_goal("odom", 1.0, 0.0, 0.0);  // = (2.0, 0.5) in map
  REQUIRE(w.wait([&] { return w.path.has_value(); }));
  std::lock_guard<std::mutex> lock(w.m);
  const auto& end = w.path->poses().back().pose().position();
  CHECK(end.x() == Approx(2.0).margin(0.05));
  CHECK(end.y() == Approx(0.5).margin(0.05));
  const auto& begin = w.path->poses().front().pose().position();
  CHECK(begin.x() == Approx(1.0).margin(0.05));  // the robot, at odom (0, 0)
}

TEST_CASE("navigator: at the goal it turns to the goal's yaw, then reports reached on navigator/result") {
  World w;
  w.rx = 0.5;  // map (1.5, 0.5), facing +x
  w.send_goal("map", 1.5, 0.5, 1.2);
  // In xy tolerance but 1.2 rad off: turning in place, counter-clockwise.
  REQUIRE(w.wait([&] { return w.cmd.angular().z() > 0.1; }));
  CHECK(w.cmd.linear().x() == 0.0);
  CHECK_FALSE(w.result.has_value());
  w.ryaw = 1.1;  // within 0.2 rad
  REQUIRE(w.wait([&] { return w.result.has_value(); }));
  std::lock_guard<std::mutex> lock(w.m);
  CHECK(w.result->reached());
  CHECK(w.result->outcome() == "reached");
  CHECK(w.result->remaining_m() < 0.1);
}

TEST_CASE("navigator: nothing is planned before the node is started") {
  World w(false, {2.0, 0.5, 0.0});  // a goal from the parameter, the node not started
  CHECK_FALSE(w.wait([&] { return w.path.has_value(); }, 1500ms));
  w.navigator->start();
  CHECK(w.wait([&] { return w.path.has_value(); }, 10000ms));
}

TEST_CASE("navigator: when the planner stops answering, the robot stops (no driving on a stale plan)") {
  World w;
  w.send_goal("map", 2.5, 0.5, 0.0);  // the robot at map (1, 0.5), facing the goal
  REQUIRE(w.wait([&] { return w.cmd.linear().x() > 0.0; }, 10000ms));
  w.planner->stop();  // its service stays matched, but no reply comes: calls time out
  REQUIRE(w.wait([&] { return w.cmd.linear().x() == 0.0 && w.cmd.angular().z() == 0.0; }, 20000ms));
  // And it stays stopped: every later command is zero.
  std::size_t seen = 0, moving = 0;
  {
    std::lock_guard<std::mutex> lock(w.m);
    seen = w.cmds;
    moving = w.moving_cmds;
  }
  REQUIRE(w.wait([&] { return w.cmds >= seen + 10; }, 20000ms));
  std::lock_guard<std::mutex> lock(w.m);
  CHECK(w.moving_cmds == moving);
}

TEST_CASE("navigator: plan requests are counted by PlannerStats' reason_code, not by its text") {
  World w(false, {}, false);
  // A planner that answers every request with the straight line and says, by
  // code only, that it was a replan.
  runtime::Node fake{{"fake_planner", "/nav_test", {}, {}, w.peer}};
  auto stats =
      fake.create_publisher<alphanav_msgs::msg::PlannerStats>("planner/stats", runtime::QoS::default_profile());
  std::atomic<std::uint64_t> served{0};
  auto service = fake.create_service<nav_msgs::srv::GetPlan>(
      "plan", [&](const nav_msgs::srv::GetPlan::Request& req, nav_msgs::srv::GetPlan::Response& res) {
        res.plan().header().frame_id("map");
        res.plan().poses({req.start(), req.goal()});
        alphanav_msgs::msg::PlannerStats s;
        s.header().stamp(ros_conversions::now());
        s.request_id(served + 1);
        s.reason_code(ros_conversions::stats_codes::REASON_REPLAN);  // reason (the text) left empty
        stats->publish(s);                                           // before the reply, as the planner_server does
        ++served;
        std::lock_guard<std::mutex> lock(w.m);
        w.cv.notify_all();
      });
  fake.start();
  w.navigator->start();
  w.send_goal("map", 2.0, 0.5, 0.0);  // the robot at map (1, 0.5)
  // Two requests served: the first was answered (and counted) before the second was sent.
  REQUIRE(w.wait([&] { return served >= 2; }, 20000ms));
  w.rx = 1.0;  // the robot at the goal
  REQUIRE(w.wait([&] { return w.result.has_value(); }, 10000ms));
  fake.stop();
  std::lock_guard<std::mutex> lock(w.m);
  CHECK(w.result->reached());
  CHECK(w.result->plans_replan() >= 1);
  CHECK(w.result->plans_initial() == 0);
  CHECK(w.result->plans_error() == 0);
}

TEST_CASE("navigator: pose_timeout is now transform_tolerance (the costmap_builder's and Nav2's name)") {
  runtime::NodeOptions n{"navigator", "/nav_renamed", {}, {}, nullptr};
  n.parameters["pose_timeout"] = {0.4, "test.yaml"};
  CHECK_THROWS_WITH(
      runtime::ComponentRegistry::instance().create("navigator", n),
      Catch::Contains("test.yaml") && Catch::Contains("'pose_timeout' was renamed to 'transform_tolerance'"));
  n.parameters.erase("pose_timeout");
  n.parameters["transform_tolerance"] = {0.4, "test.yaml"};
  CHECK_NOTHROW(runtime::ComponentRegistry::instance().create("navigator", n));
}
