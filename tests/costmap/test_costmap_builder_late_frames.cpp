// costmap_builder with depth frames that arrive after newer poses (big frames are
// late, /tf keeps flowing; much more so on a loaded CPU): each frame must be placed
// with the pose of its own stamp. With the newest pose instead, a box 1 m ahead
// of a robot that has since moved 0.5 m on is marked 0.5 m too far.
#include <catch2/catch.hpp>

#include <nav_msgs/msg/OccupancyGrid.h>
#include <sensor_msgs/msg/CameraInfo.h>
#include <sensor_msgs/msg/Image.h>
#include <tf2_msgs/msg/TFMessage.h>

#include <cstring>
#include <mutex>

#include "../support/wait_until.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/runtime/component.hpp"
#include "../sim_world/synthetic_depth.hpp"

using namespace alphanav;
using namespace std::chrono_literals;

namespace {
builtin_interfaces::msg::Time at(double t) {
  builtin_interfaces::msg::Time s;
  s.sec(static_cast<std::int32_t>(std::floor(t)));
  s.nanosec(static_cast<std::uint32_t>(std::lround((t - std::floor(t)) * 1e9)));
  return s;
}
}  // namespace

TEST_CASE("costmap_builder places a late depth frame with the pose of its stamp, not the newest pose") {
  runtime::NodeOptions o{"costmap_builder", "/", {}, {}, nullptr};
  auto set = [&](const std::string& k, runtime::ParameterValue v) { o.parameters[k] = {std::move(v), "test"}; };
  set("depth_topic", std::string("/test_late/depth"));
  set("camera_info_topic", std::string("/test_late/camera_info"));
  set("costmap_topic", std::string("/test_late/costmap"));
  set("use_static_map", false);
  set("publish_frequency", 10.0);
  auto builder = runtime::ComponentRegistry::instance().create("costmap_builder", o);
  builder->start();

  runtime::Node peer({"fake_robot", "/", {}, {}, std::make_shared<runtime::Context>()});
  auto depth = peer.create_publisher<sensor_msgs::msg::Image>("/test_late/depth", runtime::QoS::sensor_data());
  auto info =
      peer.create_publisher<sensor_msgs::msg::CameraInfo>("/test_late/camera_info", runtime::QoS::sensor_data());
  auto tf = peer.create_publisher<tf2_msgs::msg::TFMessage>("/tf", runtime::QoS::default_profile());
  std::mutex m;
  nav_msgs::msg::OccupancyGrid latest;
  bool have = false;
  auto costmap = peer.create_subscription<nav_msgs::msg::OccupancyGrid>("/test_late/costmap", runtime::QoS::latched(),
                                                                        [&](const nav_msgs::msg::OccupancyGrid& g) {
                                                                          std::lock_guard<std::mutex> lock(m);
                                                                          latest = g;
                                                                          have = true;
                                                                        });
  peer.start();
  const auto value_at = [&](double x, double y) {
    std::lock_guard<std::mutex> lock(m);
    if (!have) return -3;
    const auto c = ros_conversions::to_costmap(latest);
    const auto cell = c.world_to_cell(x, y);
    return cell ? static_cast<int>(latest.data()[c.index(*cell)]) : -2;
  };

  const auto k = testing::d435();
  // The robot at x = 0 facing +x sees a box 1.0-1.2 m ahead.
  const auto frame = testing::render(k, testing::camera_pose(0, 0, 0), {{{1.0, -0.1, 0.0}, {1.2, 0.1, 0.2}}});
  sensor_msgs::msg::CameraInfo ci;
  ci.header().frame_id("camera_depth_optical_frame");
  ci.width(static_cast<std::uint32_t>(k.width));
  ci.height(static_cast<std::uint32_t>(k.height));
  ci.k({k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1});
  sensor_msgs::msg::Image im;
  im.header().frame_id("camera_depth_optical_frame");
  im.width(ci.width());
  im.height(ci.height());
  im.encoding("16UC1");
  im.step(static_cast<std::uint32_t>(k.width * 2));
  std::vector<std::uint8_t> bytes(frame.size() * 2);
  std::memcpy(bytes.data(), frame.data(), bytes.size());
  im.data(std::move(bytes));

  // Frame i is taken at t_i with the robot at x = 0; before it arrives, /tf says
  // the robot was at x = 0.5 at t_i + 0.3 s. (Stamps 1 s apart: each frame's
  // own pose is the one of its stamp, whatever came before.)
  const double t0 = ros_conversions::to_seconds(ros_conversions::now());
  int i = 0;
  const bool marked = test::repeat_until(
      [&] {
        const double t = t0 + i++;
        tf->publish(ros_conversions::planar_pose_tf(at(t), 0.0, 0.0, 0.0));
        tf->publish(ros_conversions::planar_pose_tf(at(t + 0.3), 0.5, 0.0, 0.0));
        ci.header().stamp(at(t));
        im.header().stamp(at(t));
        info->publish(ci);
        depth->publish(im);
      },
      [&] { return value_at(1.02, 0.0) == 100 && i >= 10; }, 200ms, 30s);
  CHECK(marked);  // the box where it is
  CHECK(value_at(1.02, 0.0) == 100);
  CHECK(value_at(1.52, 0.0) != 100);  // and not where the newest pose would put it
  CHECK(value_at(1.62, 0.0) != 100);
  peer.stop();
  builder->stop();
}
