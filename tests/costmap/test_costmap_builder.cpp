// The costmap_builder component over DDS, fed like realsense-ros feeds it.
#include <catch2/catch.hpp>

#include <geometry_msgs/msg/TransformStamped.h>
#include <nav2_msgs/msg/Costmap.h>
#include <nav2_msgs/msg/CostmapUpdate.h>
#include <nav_msgs/msg/OccupancyGrid.h>
#include <nav_msgs/msg/Odometry.h>
#include <sensor_msgs/msg/CameraInfo.h>
#include <sensor_msgs/msg/Image.h>
#include <tf2_msgs/msg/TFMessage.h>

#include <cmath>
#include <condition_variable>
#include <cstring>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include "../sim_world/synthetic_depth.hpp"
#include "../support/wait_until.hpp"
#include "alphanav/planner_core/costmap.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/ros_conversions/costmap_messages.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/launch.hpp"
#include "alphanav/runtime/logging.hpp"
#include "costmap_builder/costmap_builder_params.hpp"

using namespace alphanav;
using namespace std::chrono_literals;

namespace {

struct Feeder {
  runtime::Node node{{"fake_camera", "/", {}, {}, std::make_shared<runtime::Context>()}};
  std::shared_ptr<runtime::Publisher<sensor_msgs::msg::Image>> depth =
      node.create_publisher<sensor_msgs::msg::Image>("/test_cb/depth", runtime::QoS::sensor_data());
  std::shared_ptr<runtime::Publisher<sensor_msgs::msg::CameraInfo>> info =
      node.create_publisher<sensor_msgs::msg::CameraInfo>("/test_cb/camera_info", runtime::QoS::sensor_data());
  std::shared_ptr<runtime::Publisher<tf2_msgs::msg::TFMessage>> tf =
      node.create_publisher<tf2_msgs::msg::TFMessage>("/tf", runtime::QoS::default_profile());

  void send_tf(const builtin_interfaces::msg::Time& stamp, double x) {
    tf->publish(ros_conversions::planar_pose_tf(stamp, x, 0.0, 0.0));
  }
  void send_frame(const std::vector<std::uint16_t>& mm, const builtin_interfaces::msg::Time& stamp,
                  const std::string& encoding = "16UC1") {
    const auto k = testing::d435();
    sensor_msgs::msg::CameraInfo ci;
    ci.header().stamp(stamp);
    ci.header().frame_id("camera_depth_optical_frame");
    ci.width(static_cast<std::uint32_t>(k.width));
    ci.height(static_cast<std::uint32_t>(k.height));
    ci.k({k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1});
    info->publish(ci);
    sensor_msgs::msg::Image im;
    im.header() = ci.header();
    im.width(ci.width());
    im.height(ci.height());
    im.encoding(encoding);
    im.step(static_cast<std::uint32_t>(k.width * 2));
    std::vector<std::uint8_t> bytes(mm.size() * 2);
    std::memcpy(bytes.data(), mm.data(), bytes.size());
    im.data(std::move(bytes));
    depth->publish(im);
  }
};

struct CostmapInbox {
  runtime::Node node{{"costmap_listener", "/", {}, {}, std::make_shared<runtime::Context>()}};
  std::mutex m;
  std::condition_variable cv;
  std::vector<nav_msgs::msg::OccupancyGrid> got;
  int last_value = -3;
  std::shared_ptr<runtime::Subscription<nav_msgs::msg::OccupancyGrid>> sub =
      node.create_subscription<nav_msgs::msg::OccupancyGrid>("/test_cb/costmap", runtime::QoS::latched(),
                                                             [this](const nav_msgs::msg::OccupancyGrid& g) {
                                                               std::lock_guard<std::mutex> lock(m);
                                                               got.push_back(g);
                                                               cv.notify_all();
                                                             });
  CostmapInbox() { node.start(); }
  ~CostmapInbox() { node.stop(); }
  // Waits for a costmap whose cell at (x, y) [m] has `value`.
  bool wait_for(double x, double y, std::int8_t value, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(m);
    return cv.wait_for(lock, timeout, [&] {
      if (got.empty()) return false;
      // Read the published values themselves (the costmap round trip is lossy).
      const auto& g = got.back();
      const auto c = ros_conversions::to_costmap(g);
      const auto cell = c.world_to_cell(x, y);
      last_value = cell ? g.data()[c.index(*cell)] : -2;
      return cell && last_value == value;
    });
  }
};

// Collects WARN and worse log lines while alive.
struct WarningLog {
  std::mutex m;
  std::vector<std::string> lines;
  int sink = runtime::add_log_sink([this](const runtime::LogRecord& r) {
    if (r.level < runtime::LogLevel::Warn) return;
    std::lock_guard<std::mutex> lock(m);
    lines.emplace_back(r.message);
  });
  ~WarningLog() { runtime::remove_log_sink(sink); }
  bool said(const std::string& text) {
    std::lock_guard<std::mutex> lock(m);
    for (const auto& w : lines)
      if (w.find(text) != std::string::npos) return true;
    return false;
  }
};

runtime::NodeOptions builder_options(bool odom = false) {
  runtime::NodeOptions o{"costmap_builder", "/", {}, {}, nullptr};
  auto set = [&](const std::string& k, runtime::ParameterValue v) { o.parameters[k] = {std::move(v), "test"}; };
  set("depth_topic", std::string("/test_cb/depth"));
  set("camera_info_topic", std::string("/test_cb/camera_info"));
  set("costmap_topic", std::string("/test_cb/costmap"));
  set("use_static_map", false);
  set("publish_frequency", 10.0);
  if (odom) {
    set("pose_source", std::string("odom"));
    set("odom_topic", std::string("/test_cb/odom"));
  }
  return o;
}

}  // namespace

TEST_CASE("costmap_builder marks a box seen by a realsense-like camera and clears it when it leaves") {
  WarningLog log;
  auto builder = runtime::ComponentRegistry::instance().create("costmap_builder", builder_options());
  builder->start();
  Feeder feed;
  CostmapInbox inbox;
  const auto k = testing::d435();
  const auto cam = testing::camera_pose(0, 0, 0);  // mount defaults: 0.1 m ahead, 0.1 m up
  const auto with_box = testing::render(k, cam, {{{1.0, -0.1, 0.0}, {1.2, 0.1, 0.2}}});
  bool marked = false;
  for (int i = 0; i < 50 && !marked; ++i) {
    const auto stamp = ros_conversions::now();
    feed.send_tf(stamp, 0.0);
    feed.send_frame(with_box, stamp);
    marked = inbox.wait_for(1.02, 0.0, 100, 200ms);
  }
  CHECK(marked);
  CHECK(inbox.wait_for(0.9, 0.0, 99, 2s));  // inscribed: 0.1 m from the face
  CHECK(inbox.wait_for(1.6, 0.0, -1, 2s));  // behind the box: never seen
  // The box goes away; the next frames see the floor there.
  const auto empty = testing::render(k, cam, {});
  bool cleared = false;
  for (int i = 0; i < 50 && !cleared; ++i) {
    const auto stamp = ros_conversions::now();
    feed.send_tf(stamp, 0.0);
    feed.send_frame(empty, stamp);
    cleared = inbox.wait_for(1.02, 0.0, 0, 200ms);
  }
  CHECK(cleared);

  // Bad input is dropped with a clear log line each, and the last costmap stays.
  auto said = [&](const std::string& text) { return log.said(text); };
  // Images are best effort: send again until the drop shows in the log.
  auto eventually_said = [&](const std::string& text, const std::function<void()>& send) {
    return test::repeat_until(
        send, [&] { return said(text); }, 100ms, 30s);
  };
  CHECK(eventually_said("encoding '8UC1'", [&] {
    feed.send_tf(ros_conversions::now(), 0.0);
    feed.send_frame(with_box, ros_conversions::now(), "8UC1");
  }));
  sensor_msgs::msg::Image bad;
  bad.width(640);
  bad.height(480);
  bad.encoding("16UC1");
  bad.step(1280);
  bad.data(std::vector<std::uint8_t>(200, 0));
  CHECK(eventually_said("bytes", [&] { feed.depth->publish(bad); }));
  // No /tf for longer than transform_tolerance (1 s of node time), so the pose is too old
  // for these images: a condition on the node clock, not a sleep.
  const double last_tf = ros_conversions::to_seconds(ros_conversions::now());
  REQUIRE(test::wait_until([&] { return ros_conversions::to_seconds(ros_conversions::now()) > last_tf + 1.2; }, 30s));
  CHECK(eventually_said("s old", [&] { feed.send_frame(with_box, ros_conversions::now()); }));
  CHECK(inbox.wait_for(1.02, 0.0, 0, 1s));  // still cleared: nothing bad was used
  builder->stop();
}

TEST_CASE("costmap_builder takes the pose from Odometry, and drops frames it cannot place") {
  WarningLog log;
  auto said = [&](const std::string& text) { return log.said(text); };
  auto builder = runtime::ComponentRegistry::instance().create("costmap_builder", builder_options(true));
  builder->start();
  Feeder feed;
  CostmapInbox inbox;
  auto odom = feed.node.create_publisher<nav_msgs::msg::Odometry>("/test_cb/odom", runtime::QoS::default_profile());
  const auto k = testing::d435();
  // The robot stands at (1, 1) facing +y; the box is 1 m ahead of it.
  const auto cam = testing::camera_pose(1.0, 1.0, M_PI / 2);
  const auto frame = testing::render(k, cam, {{{0.9, 2.0, 0.0}, {1.1, 2.2, 0.2}}});
  // No camera_info yet: dropped, said once.
  CHECK(test::repeat_until(
      [&] {
        sensor_msgs::msg::Image im;
        im.width(640);
        im.height(480);
        im.encoding("16UC1");
        im.step(1280);
        im.data(std::vector<std::uint8_t>(640 * 480 * 2, 0));
        feed.depth->publish(im);
      },
      [&] { return said("no camera_info"); }, 100ms, 30s));
  // Frames with no odometry at all: the chain map -> base_link does not exist.
  CHECK(test::repeat_until([&] { feed.send_frame(frame, ros_conversions::now()); },
                           [&] { return said("does not connect"); }, 100ms, 30s));
  bool marked = false;
  for (int i = 0; i < 50 && !marked; ++i) {
    const auto stamp = ros_conversions::now();
    nav_msgs::msg::Odometry o;
    o.header().frame_id("map");
    o.header().stamp(stamp);
    o.child_frame_id("base_link");
    o.pose().pose().position().x(1.0);
    o.pose().pose().position().y(1.0);
    o.pose().pose().orientation(ros_conversions::quaternion_from_yaw(M_PI / 2));
    odom->publish(o);
    feed.send_frame(frame, stamp);
    marked = inbox.wait_for(1.0, 2.02, 100, 200ms);
  }
  CHECK(marked);
  builder->stop();
}

namespace {
runtime::ParameterOverrides given(std::initializer_list<std::pair<const std::string, runtime::ParameterValue>> values) {
  runtime::ParameterOverrides out;
  for (const auto& [k, v] : values) out[k] = {v, "test.yaml"};
  return out;
}
}  // namespace

TEST_CASE("costmap_builder parameters: the layers' under their layer, defaults from the core structs") {
  runtime::ParameterStore store("/costmap_builder", given({{"obstacle_layer.max_range", 3.0},
                                                           {"obstacle_layer.mark_frames", std::int64_t{2}},
                                                           {"inflation_layer.inflation_radius", 0.5},
                                                           {"robot_radius", 0.15},
                                                           {"camera_mount.rpy", std::vector<double>{0.0, 0.1, 0.0}}}));
  const auto p = components::declare_costmap_builder_params(store.scope());
  CHECK_NOTHROW(store.check_all_overrides_declared());
  CHECK(p.layers.obstacles.max_range == 3.0);
  CHECK(p.layers.obstacles.mark_frames == 2);
  CHECK(p.layers.inflation.inflation_radius == 0.5);
  CHECK(p.layers.inflation.inscribed_radius == 0.15);
  CHECK(p.camera_mount.rpy == std::vector<double>{0.0, 0.1, 0.0});
  // What was not given is the core struct's default, so the two cannot drift apart.
  const costmap_2d::ObstacleParams ob;
  CHECK(p.layers.obstacles.min_range == ob.min_range);
  CHECK(p.layers.obstacles.window == ob.window);
  CHECK(p.layers.obstacles.clear_frames == ob.clear_frames);
  CHECK(p.layers.inflation.cost_scaling_factor == costmap_2d::InflationParams{}.cost_scaling_factor);
  CHECK(store.has("obstacle_layer.pixel_stride"));
  CHECK_FALSE(store.has("pixel_stride"));
}

TEST_CASE("costmap_builder parameter errors name the full key") {
  auto declare = [](runtime::ParameterOverrides o) {
    runtime::ParameterStore store("/costmap_builder", std::move(o));
    components::declare_costmap_builder_params(store.scope());
    store.check_all_overrides_declared();
  };
  // The keys from before the layers' parameters moved say where they went.
  CHECK_THROWS_WITH(declare(given({{"max_range", 3.0}})),
                    Catch::Contains("'max_range'") && Catch::Contains("renamed to 'obstacle_layer.max_range'") &&
                        Catch::Contains("test.yaml"));
  CHECK_THROWS_WITH(declare(given({{"inflation_radius", 0.5}})),
                    Catch::Contains("renamed to 'inflation_layer.inflation_radius'"));
  CHECK_THROWS_WITH(
      declare(given({{"obstacle_layer.min_range", 3.0}, {"obstacle_layer.max_range", 2.0}})),
      Catch::Contains("'obstacle_layer.min_range' = 3") && Catch::Contains("below obstacle_layer.max_range"));
  CHECK_THROWS_WITH(declare(given({{"robot_radius", 0.5}, {"inflation_layer.inflation_radius", 0.3}})),
                    Catch::Contains("'inflation_layer.inflation_radius' = 0.3") && Catch::Contains("robot_radius"));
  CHECK_THROWS_WITH(declare(given({{"camera_mount.xyz", std::vector<double>{0.1, 0.0}}})),
                    Catch::Contains("'camera_mount.xyz'") && Catch::Contains("needs 3"));
  CHECK_THROWS_WITH(declare(given({{"obstacle_layer.pixel_stride", std::int64_t{0}}})),
                    Catch::Contains("'obstacle_layer.pixel_stride'") && Catch::Contains("minimum 1"));
  CHECK_THROWS_WITH(declare(given({{"obstacle_layer.windw", 2.0}})), Catch::Contains("'obstacle_layer.windw'"));
}

TEST_CASE("every launch file in params/ configures its costmap_builder with declared, valid keys") {
  namespace fs = std::filesystem;
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(std::string(ALPHANAV_SOURCE_DIR) + "/params")) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".yaml" || name.find(".params.") != std::string::npos) continue;
    INFO(name);
    const auto launch = runtime::load_launch_file(entry.path().string());
    for (const auto& spec : launch.components) {
      if (spec.type != "costmap_builder") continue;
      const std::string fqn = (spec.ns == "/" ? std::string() : spec.ns) + "/" + spec.name;
      runtime::ParameterStore store(fqn, runtime::overrides_for(spec, {}));
      CHECK_NOTHROW(components::declare_costmap_builder_params(store.scope()));
      CHECK_NOTHROW(store.check_all_overrides_declared());
      ++checked;
    }
  }
  CHECK(checked >= 7);
}

TEST_CASE("costmap_builder without always_send_full_costmap: a whole costmap_raw, then the changed windows") {
  auto o = builder_options();
  o.parameters["always_send_full_costmap"] = {false, "test"};
  // A reader on the raw pair, as planner_server's costmap_type costmap_raw: the
  // whole map resets, each update patches its window.
  runtime::Node reader{{"raw_listener", "/", {}, {}, std::make_shared<runtime::Context>()}};
  std::mutex m;
  std::optional<planner_core::Costmap> map;
  std::size_t fulls = 0, updates = 0, largest_update = 0;
  auto full_sub = reader.create_subscription<nav2_msgs::msg::Costmap>("/test_cb/costmap_raw", runtime::QoS::latched(),
                                                                      [&](const nav2_msgs::msg::Costmap& c) {
                                                                        std::lock_guard<std::mutex> lock(m);
                                                                        map = ros_conversions::to_costmap(c);
                                                                        ++fulls;
                                                                      });
  auto update_sub = reader.create_subscription<nav2_msgs::msg::CostmapUpdate>(
      "/test_cb/costmap_raw_updates", runtime::QoS::latched(), [&](const nav2_msgs::msg::CostmapUpdate& u) {
        std::lock_guard<std::mutex> lock(m);
        if (!map) return;
        ros_conversions::apply_update(*map, u);
        ++updates;
        largest_update = std::max<std::size_t>(largest_update, u.data().size());
      });
  reader.start();
  auto builder = runtime::ComponentRegistry::instance().create("costmap_builder", o);
  builder->start();
  Feeder feed;
  const auto k = testing::d435();
  const auto cam = testing::camera_pose(0, 0, 0);
  const auto with_box = testing::render(k, cam, {{{1.0, -0.1, 0.0}, {1.2, 0.1, 0.2}}});
  // Frames that keep the map changing (the box, then a second one beside it instead): a reader
  // that joins late gets a whole map, and only a change makes the next publish an update again.
  const auto other_box = testing::render(k, cam, {{{1.0, 0.4, 0.0}, {1.2, 0.6, 0.2}}});
  int sent = 0;
  auto lethal_at_box = [&] {
    std::lock_guard<std::mutex> lock(m);
    if (!map || updates == 0) return false;
    const auto cell = map->world_to_cell(1.02, 0.0);
    return cell && map->at(*cell) == planner_core::cost::kLethal;
  };
  const bool marked = test::repeat_until(
      [&] {
        const auto stamp = ros_conversions::now();
        feed.send_tf(stamp, 0.0);
        feed.send_frame((sent++ / 5) % 2 == 0 ? with_box : other_box, stamp);
      },
      lethal_at_box, 100ms, 60s);
  CHECK(marked);
  {
    std::lock_guard<std::mutex> lock(m);
    CHECK(fulls >= 1);
    CHECK(updates >= 1);
    CHECK(largest_update < map->size());  // windows, not the map again
  }
  builder->stop();
  reader.stop();
}
