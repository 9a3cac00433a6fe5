// Hardening: messages with NaN or infinite fields from another participant are
// dropped by every subscriber that would use them, with one warning naming the
// topic and the publishing node; a transform two nodes publish is said once,
// naming both. The publishers here are our runtime's nodes in another DDS
// participant (as another process would be).
#include <catch2/catch.hpp>

#include <geometry_msgs/msg/PoseStamped.h>
#include <geometry_msgs/msg/Twist.h>
#include <nav_msgs/msg/OccupancyGrid.h>
#include <nav_msgs/msg/Odometry.h>
#include <sensor_msgs/msg/CameraInfo.h>
#include <tf2_msgs/msg/TFMessage.h>

#include <cmath>
#include <mutex>
#include <string>
#include <vector>

#include "../support/captured_warnings.hpp"
#include "../support/wait_until.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/logging.hpp"

using namespace alphanav;
using namespace std::chrono_literals;
using alphanav::test::repeat_until;
using alphanav::test::wait_until;

namespace {

geometry_msgs::msg::TransformStamped odom_to_base(double x, double stamp) {
  geometry_msgs::msg::TransformStamped t;
  t.header().frame_id("odom");
  t.header().stamp().sec(static_cast<std::int32_t>(stamp));
  t.child_frame_id("base_link");
  t.transform().translation().x(x);
  t.transform().rotation().w(1.0);
  return t;
}

std::unique_ptr<runtime::Node> component(const std::string& type, const std::string& name,
                                         runtime::ParameterOverrides params = {}) {
  runtime::NodeOptions o{name, "/", std::move(params), {}, nullptr};
  auto node = runtime::ComponentRegistry::instance().create(type, o);
  node->start();
  return node;
}

}  // namespace

TEST_CASE("a /tf transform with an infinite value is dropped with a warning naming the topic and the node") {
  alphanav::test::CapturedWarnings warnings;
  auto navigator = component("navigator", "bad_tf_navigator");
  runtime::Node hostile({"hostile_sim", "/", {}, {}, std::make_shared<runtime::Context>()});
  auto tf = hostile.create_publisher<tf2_msgs::msg::TFMessage>("/tf", runtime::QoS::default_profile());
  hostile.start();
  tf2_msgs::msg::TFMessage m;
  m.transforms({odom_to_base(INFINITY, 1)});
  std::string line;
  CHECK(repeat_until([&] { tf->publish(m); },
                     [&] {
                       line = warnings.find({"dropped a message on /tf from /hostile_sim"});
                       return !line.empty();
                     },
                     50ms, 60s));
  INFO(line);
  CHECK_THAT(line, Catch::Contains("/hostile_sim (writer ") &&
                       Catch::Contains("transform 'odom' -> 'base_link' has a translation that is not finite"));
  hostile.stop();
  navigator->stop();
}

TEST_CASE("two nodes publishing one transform are named once") {
  alphanav::test::CapturedWarnings warnings;
  auto builder = component("costmap_builder", "two_tf_builder",
                           {{"use_static_map", {false, "test"}},
                            {"depth_topic", {std::string("/two_tf/depth"), "test"}},
                            {"camera_info_topic", {std::string("/two_tf/camera_info"), "test"}},
                            {"costmap_topic", {std::string("/two_tf/costmap"), "test"}}});
  runtime::Node sim_a({"sim_a", "/", {}, {}, std::make_shared<runtime::Context>()});
  runtime::Node sim_b({"sim_b", "/", {}, {}, std::make_shared<runtime::Context>()});
  auto tf_a = sim_a.create_publisher<tf2_msgs::msg::TFMessage>("/tf", runtime::QoS::default_profile());
  auto tf_b = sim_b.create_publisher<tf2_msgs::msg::TFMessage>("/tf", runtime::QoS::default_profile());
  sim_a.start();
  sim_b.start();
  int t = 10;
  std::string line;
  CHECK(repeat_until(
      [&] {
        tf2_msgs::msg::TFMessage m;
        m.transforms({odom_to_base(0.0, ++t)});
        tf_a->publish(m);
        m.transforms({odom_to_base(3.0, t)});
        tf_b->publish(m);
      },
      [&] {
        line = warnings.find({"two publishers set 'odom' -> 'base_link' on /tf"});
        return !line.empty();
      },
      50ms, 60s));
  INFO(line);
  CHECK_THAT(line, Catch::Contains("/sim_a (writer ") && Catch::Contains("/sim_b (writer ") &&
                       Catch::Contains("ROS_DOMAIN_ID"));
  sim_a.stop();
  sim_b.stop();
  builder->stop();
}

TEST_CASE("camera_info, odometry, goal_pose, cmd_vel and costmaps with NaN fields are dropped, naming the field") {
  alphanav::test::CapturedWarnings warnings;
  auto builder = component("costmap_builder", "nan_builder",
                           {{"use_static_map", {false, "test"}},
                            {"pose_source", {std::string("odom"), "test"}},
                            {"odom_topic", {std::string("/nan_test/odom"), "test"}},
                            {"depth_topic", {std::string("/nan_test/depth"), "test"}},
                            {"camera_info_topic", {std::string("/nan_test/camera_info"), "test"}},
                            {"costmap_topic", {std::string("/nan_test/costmap"), "test"}}});
  auto navigator = component("navigator", "nan_navigator");
  auto motors = component("motor_step_controller", "nan_motors", {{"driver", {std::string("sim"), "test"}}});
  auto planner =
      component("planner_server", "nan_planner", {{"costmap_topic", {std::string("/nan_test/costmap_in"), "test"}}});

  runtime::Node hostile({"hostile", "/", {}, {}, std::make_shared<runtime::Context>()});
  auto info =
      hostile.create_publisher<sensor_msgs::msg::CameraInfo>("/nan_test/camera_info", runtime::QoS::sensor_data());
  auto odom = hostile.create_publisher<nav_msgs::msg::Odometry>("/nan_test/odom", runtime::QoS::default_profile());
  auto goal = hostile.create_publisher<geometry_msgs::msg::PoseStamped>("goal_pose", runtime::QoS::default_profile());
  auto cmd = hostile.create_publisher<geometry_msgs::msg::Twist>("cmd_vel", runtime::QoS::default_profile());
  auto costmap =
      hostile.create_publisher<nav_msgs::msg::OccupancyGrid>("/nan_test/costmap_in", runtime::QoS::latched());
  hostile.start();

  sensor_msgs::msg::CameraInfo ci;
  ci.width(640);
  ci.height(480);
  ci.k({382.6, 0, NAN, 0, 382.6, 246.3, 0, 0, 1});
  nav_msgs::msg::Odometry o;
  o.pose().pose().orientation().w(1.0);
  o.twist().twist().angular().z(-INFINITY);
  geometry_msgs::msg::PoseStamped g;
  g.header().frame_id("map");
  g.pose().position().y(NAN);
  geometry_msgs::msg::Twist tw;
  tw.linear().x(INFINITY);
  nav_msgs::msg::OccupancyGrid grid;
  grid.header().frame_id("map");
  grid.info().width(2);
  grid.info().height(2);
  grid.info().resolution(0.05f);
  grid.info().origin().position().x(NAN);
  grid.info().origin().orientation().w(1.0);
  grid.data({0, 0, 0, 0});

  const std::vector<std::vector<std::string>> expected = {
      {"dropped a message on /nan_test/camera_info from /hostile", "camera_info k[2] is not finite"},
      {"dropped a message on /nan_test/odom from /hostile", "twist.twist.angular.z is not finite"},
      {"dropped a message on /goal_pose from /hostile", "the goal's position.y is not finite"},
      {"dropped a message on /cmd_vel from /hostile", "linear.x is not finite; motors off"},
      {"dropped a message on /nan_test/costmap_in from /hostile", "origin.position is not finite"},
  };
  for (const auto& parts : expected) {
    CAPTURE(parts[0]);
    CHECK(repeat_until(
        [&] {
          info->publish(ci);
          odom->publish(o);
          goal->publish(g);
          cmd->publish(tw);
          costmap->publish(grid);
        },
        [&] { return !warnings.find(parts).empty(); }, 100ms, 60s));
  }
  hostile.stop();
  for (auto* n : {builder.get(), navigator.get(), motors.get(), planner.get()}) n->stop();
}
