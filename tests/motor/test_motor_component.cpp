// motor_step_controller over DDS with the simulated motors: cmd_vel in,
// dead-reckoned odom out, and no motion once commands stop.
#include <catch2/catch.hpp>

#include <geometry_msgs/msg/Twist.h>
#include <nav_msgs/msg/Odometry.h>

#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "../support/wait_until.hpp"
#include "alphanav/hardware/sim_hardware.hpp"
#include "alphanav/runtime/component.hpp"

using namespace alphanav;
using namespace std::chrono_literals;

TEST_CASE("motor_step_controller turns cmd_vel into steps and odometry, and stops without commands") {
  runtime::NodeOptions o{"motor_step_controller", "/motor_test", {}, {}, nullptr};
  o.parameters["driver"] = {std::string("sim"), "test"};
  auto motor = runtime::ComponentRegistry::instance().create("motor_step_controller", o);
  motor->start();
  runtime::Node peer({"teleop", "/motor_test", {}, {}, std::make_shared<runtime::Context>()});
  auto cmd = peer.create_publisher<geometry_msgs::msg::Twist>("cmd_vel", runtime::QoS::default_profile());
  std::mutex m;
  std::vector<nav_msgs::msg::Odometry> odom;
  auto sub = peer.create_subscription<nav_msgs::msg::Odometry>("odom", runtime::QoS::default_profile(),
                                                               [&](const nav_msgs::msg::Odometry& od) {
                                                                 std::lock_guard<std::mutex> lock(m);
                                                                 odom.push_back(od);
                                                               });
  peer.start();
  REQUIRE(cmd->wait_for_matched(1, 5s));
  REQUIRE(sub->wait_for_matched(1, 5s));
  geometry_msgs::msg::Twist t;
  t.linear().x(0.2);
  // About 1 s of commands at 20 Hz; how long they really took is measured (a loaded machine stretches it).
  const auto sent_from = std::chrono::steady_clock::now();
  for (int i = 0; i < 20; ++i) {
    cmd->publish(t);
    std::this_thread::sleep_for(50ms);
  }
  const double sent_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent_from).count();
  // The watchdog stops it cmd_timeout (0.5 s) after the last command: wait until no new odometry comes.
  std::size_t seen = 0;
  alphanav::test::wait_until(
      [&] {
        std::this_thread::sleep_for(300ms);
        std::lock_guard<std::mutex> lock(m);
        const bool still = odom.size() == seen;
        seen = odom.size();
        return still;
      },
      10s);
  double x_stopped;
  std::size_t n_stopped;
  {
    std::lock_guard<std::mutex> lock(m);
    REQUIRE(odom.size() >= 4);
    x_stopped = odom.back().pose().pose().position().x();
    n_stopped = odom.size();
    CHECK(odom.back().header().frame_id() == "odom");
    CHECK(odom.back().child_frame_id() == "base_link");
    CHECK(odom.back().pose().covariance()[0] > odom.front().pose().covariance()[0]);  // grows with distance
  }
  // 0.2 m/s for the time commands came, plus at most cmd_timeout after the last, at a 2/3 duty cycle
  // (pulse 0.1 s, pause 0.05 s), less the ramp: below full speed over that span.
  CHECK(x_stopped > 0.05);
  CHECK(x_stopped < 0.2 * (sent_s + 0.5));
  std::this_thread::sleep_for(500ms);
  {
    std::lock_guard<std::mutex> lock(m);
    CHECK(odom.size() == n_stopped);  // no steps without commands
  }
  peer.stop();
  motor->on_shutdown();
  motor->stop();
}

TEST_CASE("motor_step_controller: the emergency stop and shutdown leave the motors off") {
  runtime::NodeOptions o{"motor_step_controller", "/motor_test2", {}, {}, nullptr};
  o.parameters["driver"] = {std::string("sim"), "test"};
  o.parameters["sim.robot"] = {std::string("estop_robot"), "test"};
  o.parameters["estop"] = {std::string("sim"), "test"};
  o.parameters["step_pause"] = {0.0, "test"};
  auto motor = runtime::ComponentRegistry::instance().create("motor_step_controller", o);
  auto& robot = hardware::sim_robot("estop_robot");
  motor->start();
  runtime::Node peer({"teleop", "/motor_test2", {}, {}, std::make_shared<runtime::Context>()});
  auto cmd = peer.create_publisher<geometry_msgs::msg::Twist>("cmd_vel", runtime::QoS::default_profile());
  REQUIRE(cmd->wait_for_matched(1, 5s));
  geometry_msgs::msg::Twist t;
  t.linear().x(0.2);
  auto driving = [&] {
    double l, r;
    robot.motors->duties(l, r);
    return l != 0.0 || r != 0.0;
  };
  auto keep_commanding = [&](std::chrono::milliseconds total, const std::function<bool()>& until) {
    for (auto waited = 0ms; waited < total; waited += 20ms) {
      cmd->publish(t);
      std::this_thread::sleep_for(20ms);
      if (until()) return true;
    }
    return false;
  };
  CHECK(keep_commanding(2000ms, driving));
  robot.ir->set(true);  // something right in front
  std::this_thread::sleep_for(50ms);
  CHECK_FALSE(keep_commanding(300ms, driving));  // commands keep coming; the motors stay off
  robot.ir->set(false);
  CHECK(keep_commanding(2000ms, driving));
  motor->on_shutdown();  // what the container does on SIGINT/SIGTERM
  CHECK_FALSE(driving());
  motor->stop();
}

namespace {
runtime::NodeOptions motor_options(const std::string& name, const std::string& ns, const std::string& robot) {
  runtime::NodeOptions o{name, ns, {}, {}, nullptr};
  o.parameters["driver"] = {std::string("sim"), "test"};
  o.parameters["sim.robot"] = {robot, "test"};
  return o;
}
}  // namespace

TEST_CASE("motor_step_controller: its sim.* motor model holds with the simulator created first") {
  // As in every sim launch file: the simulator attaches to the robot before the motor controller sets its model.
  auto& registry = runtime::ComponentRegistry::instance();
  runtime::NodeOptions so{"simulator", "/gain_test", {}, {}, nullptr};
  so.parameters["world_yaml"] = {std::string(ALPHANAV_SOURCE_DIR) + "/params/worlds/room.yaml", "test"};
  so.parameters["initial_pose"] = {std::vector<double>{-1.5, 0.0, 0.0}, "test"};
  so.parameters["sim.robot"] = {std::string("gain_robot"), "test"};
  so.parameters["camera.rate"] = {1.0, "test"};
  so.parameters["camera.width"] = {std::int64_t{64}, "test"};
  so.parameters["camera.height"] = {std::int64_t{48}, "test"};
  auto sim = registry.create("simulator", so);
  auto mo = motor_options("motor_step_controller", "/gain_test", "gain_robot");
  mo.parameters["sim.gain_left"] = {0.5, "test"};  // a left motor half as strong
  auto motor = registry.create("motor_step_controller", mo);
  sim->start();
  motor->start();
  runtime::Node peer({"teleop", "/gain_test", {}, {}, std::make_shared<runtime::Context>()});
  auto cmd = peer.create_publisher<geometry_msgs::msg::Twist>("cmd_vel", runtime::QoS::default_profile());
  peer.start();
  REQUIRE(cmd->wait_for_matched(1, 5s));
  geometry_msgs::msg::Twist t;
  t.linear().x(0.2);  // straight: equal duties on both wheels
  auto& robot = hardware::sim_robot("gain_robot");
  double left = 0, right = 0;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (right < 0.05 && std::chrono::steady_clock::now() < deadline) {
    cmd->publish(t);
    std::this_thread::sleep_for(20ms);
    robot.motors->wheel_speeds(left, right);  // one consistent pair
  }
  REQUIRE(right >= 0.05);
  // Equal duties through the same first-order model: the speeds keep the gains' ratio at every instant.
  CHECK(left / right == Approx(0.5).margin(0.01));
  peer.stop();
  motor->on_shutdown();
  sim->on_shutdown();
  motor->stop();
  sim->stop();
}

TEST_CASE("motor_step_controller: two motor controllers that disagree about one simulated robot's model fail") {
  auto& registry = runtime::ComponentRegistry::instance();
  auto a = registry.create("motor_step_controller", motor_options("motor_a", "/owner_test", "owned_robot"));
  auto bo = motor_options("motor_b", "/owner_test", "owned_robot");
  bo.parameters["sim.gain_left"] = {0.5, "test"};
  std::string message;
  try {
    registry.create("motor_step_controller", bo)->stop();
  } catch (const std::exception& e) {
    message = e.what();
  }
  INFO(message);
  CHECK(message.find("/owner_test/motor_b") != std::string::npos);
  CHECK(message.find("/owner_test/motor_a") != std::string::npos);
  CHECK(message.find("sim.gain_left") != std::string::npos);
  CHECK(message.find("owned_robot") != std::string::npos);
  // The same model is no conflict: both drive one robot.
  auto same = registry.create("motor_step_controller", motor_options("motor_c", "/owner_test", "owned_robot"));
  same->stop();
  same.reset();
  // Ownership ends with the owner: then another model is fine.
  a->stop();
  a.reset();
  auto b = registry.create("motor_step_controller", bo);
  CHECK(hardware::sim_robot("owned_robot").motors->params().gain_left == 0.5);
  b->stop();
}

TEST_CASE("motor_step_controller: odometry's child frame is robot_base_frame, whose old name base_frame is an error") {
  runtime::NodeOptions o{"motor_step_controller", "/motor_frame_test", {}, {}, nullptr};
  o.parameters["driver"] = {std::string("sim"), "test"};
  o.parameters["sim.robot"] = {std::string("frame_robot"), "test"};
  o.parameters["base_frame"] = {std::string("base_footprint"), "test"};
  CHECK_THROWS_WITH(runtime::ComponentRegistry::instance().create("motor_step_controller", o),
                    Catch::Contains("'base_frame' was renamed to 'robot_base_frame'"));
  o.parameters.erase("base_frame");
  o.parameters["robot_base_frame"] = {std::string("base_footprint"), "test"};
  auto motor = runtime::ComponentRegistry::instance().create("motor_step_controller", o);
  motor->start();
  runtime::Node peer({"teleop", "/motor_frame_test", {}, {}, std::make_shared<runtime::Context>()});
  auto cmd = peer.create_publisher<geometry_msgs::msg::Twist>("cmd_vel", runtime::QoS::default_profile());
  std::mutex m;
  std::string child;
  auto sub = peer.create_subscription<nav_msgs::msg::Odometry>("odom", runtime::QoS::default_profile(),
                                                               [&](const nav_msgs::msg::Odometry& od) {
                                                                 std::lock_guard<std::mutex> lock(m);
                                                                 child = od.child_frame_id();
                                                               });
  peer.start();
  REQUIRE(cmd->wait_for_matched(1, 5s));
  REQUIRE(sub->wait_for_matched(1, 5s));
  geometry_msgs::msg::Twist t;
  t.linear().x(0.2);
  CHECK(test::repeat_until([&] { cmd->publish(t); },
                           [&] {
                             std::lock_guard<std::mutex> lock(m);
                             return !child.empty();
                           },
                           50ms, 10s));
  {
    std::lock_guard<std::mutex> lock(m);
    CHECK(child == "base_footprint");
  }
  peer.stop();
  motor->on_shutdown();
  motor->stop();
}
