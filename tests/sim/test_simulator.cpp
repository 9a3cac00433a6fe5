// The simulator with the real motor_step_controller in the loop: cmd_vel
// moves the simulated robot (through the motor model), the simulated D435
// publishes like realsense-ros, and a box drops in as the robot nears it.
#include <catch2/catch.hpp>

#include <geometry_msgs/msg/Twist.h>
#include <nav_msgs/msg/Odometry.h>
#include <sensor_msgs/msg/Image.h>
#include <tf2_msgs/msg/TFMessage.h>

#include <cmath>
#include <condition_variable>
#include <cstring>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "../support/wait_until.hpp"
#include "alphanav/runtime/component.hpp"

using namespace alphanav;
using namespace std::chrono_literals;
using alphanav::test::repeat_until;
using alphanav::test::wait_until;

TEST_CASE("simulator: the motor controller drives the simulated robot, and the camera sees a dropped box") {
  auto& registry = runtime::ComponentRegistry::instance();
  runtime::NodeOptions so{"simulator", "/", {}, {}, nullptr};
  so.parameters["world_yaml"] = {std::string(ALPHANAV_SOURCE_DIR) + "/params/worlds/room.yaml", "test"};
  so.parameters["initial_pose"] = {std::vector<double>{-1.5, 0.0, 0.0}, "test"};
  so.parameters["sim.robot"] = {std::string("sim_test"), "test"};
  so.parameters["camera.noise"] = {false, "test"};
  so.parameters["camera.dropout"] = {0.0, "test"};
  so.parameters["camera.rate"] = {5.0, "test"};
  so.parameters["obstacles.boxes"] = {std::vector<double>{0.0, -0.15, 0.3, 0.15, 0.2}, "test"};
  // It drops when the robot has moved 0.05 m towards it (1.6 m from its centre), not at a
  // time: on a loaded machine the observer may connect after any given time.
  so.parameters["obstacles.trigger_distance"] = {std::vector<double>{1.6}, "test"};
  auto sim = registry.create("simulator", so);
  runtime::NodeOptions mo{"motor_step_controller", "/", {}, {}, nullptr};
  mo.parameters["driver"] = {std::string("sim"), "test"};
  mo.parameters["sim.robot"] = {std::string("sim_test"), "test"};
  auto motor = registry.create("motor_step_controller", mo);
  sim->start();
  motor->start();

  runtime::Node peer({"observer", "/", {}, {}, std::make_shared<runtime::Context>()});
  std::mutex m;
  double x = -99, centre_depth = -1, first_depth = -1;
  int images = 0, still = 0;
  std::string encoding, frame;  // still: ground-truth messages in a row with x unchanged
  auto truth = peer.create_subscription<nav_msgs::msg::Odometry>("sim/ground_truth", runtime::QoS::default_profile(),
                                                                 [&](const nav_msgs::msg::Odometry& o) {
                                                                   std::lock_guard<std::mutex> lock(m);
                                                                   const double nx = o.pose().pose().position().x();
                                                                   still = nx == x ? still + 1 : 0;
                                                                   x = nx;
                                                                 });
  auto depth = peer.create_subscription<sensor_msgs::msg::Image>(
      "/camera/camera/depth/image_rect_raw", runtime::QoS::sensor_data(), [&](const sensor_msgs::msg::Image& im) {
        std::uint16_t mm;
        std::memcpy(&mm, &im.data()[(246 * im.width() + 319) * 2], 2);
        std::lock_guard<std::mutex> lock(m);
        if (++images == 1) first_depth = mm * 0.001;  // the robot has not moved: no box yet
        centre_depth = mm * 0.001;
        encoding = im.encoding();
        frame = im.header().frame_id();
      });
  auto cmd = peer.create_publisher<geometry_msgs::msg::Twist>("cmd_vel", runtime::QoS::default_profile());
  peer.start();
  REQUIRE(cmd->wait_for_matched(1, 5s));
  const auto locked = [&](auto f) {
    std::lock_guard<std::mutex> lock(m);
    return f();
  };
  REQUIRE(wait_until([&] { return locked([&] { return x != -99 && images >= 1; }); }, 20s));
  double x0, before;
  {
    std::lock_guard<std::mutex> lock(m);
    x0 = x;
    before = first_depth;
    CHECK(encoding == "16UC1");
    CHECK(frame == "camera_depth_optical_frame");
  }
  CHECK(x0 == Approx(-1.5).margin(0.01));
  CHECK(before == Approx(3.3).margin(0.05));  // the east wall at x = 1.9, seen from x = -1.4
  geometry_msgs::msg::Twist t;
  t.linear().x(0.2);
  // cmd_vel at 20 Hz (the watchdog wants a stream) until the robot has moved 0.1 m.
  const auto drive_start = std::chrono::steady_clock::now();
  const bool moved =
      repeat_until([&] { cmd->publish(t); }, [&] { return locked([&] { return x > x0 + 0.1; }); }, 50ms, 30s);
  const double drive_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - drive_start).count();
  cmd->publish(geometry_msgs::msg::Twist());
  CHECK(moved);
  // Stopped: ground truth (50 Hz) unchanged 20 times in a row. The box dropped on the way.
  CHECK(wait_until([&] { return locked([&] { return still >= 20; }); }, 30s));
  CHECK(wait_until([&] { return locked([&] { return images >= 5 && centre_depth < 1.5; }); }, 30s));
  std::lock_guard<std::mutex> lock(m);
  CHECK(x > x0 + 0.08);  // it moved, less than commanded (pulses, pauses, ramp, deadband)
  CHECK(x < x0 + 0.2 * drive_s);
  CHECK(images >= 5);
  CHECK(centre_depth < 1.5);  // the dropped box, now ≈ 1.2–1.4 m ahead
  CHECK(centre_depth > 0.5);
  peer.stop();
  motor->on_shutdown();
  sim->on_shutdown();
  motor->stop();
  sim->stop();
}

TEST_CASE("simulator: the camera renders from start() until stop(), not from construction") {
  runtime::NodeOptions so{"simulator", "/sim_camera_test", {}, {}, nullptr};
  so.parameters["world_yaml"] = {std::string(ALPHANAV_SOURCE_DIR) + "/params/worlds/room.yaml", "test"};
  so.parameters["sim.robot"] = {std::string("sim_camera_test"), "test"};
  so.parameters["camera.rate"] = {10.0, "test"};
  auto sim = runtime::ComponentRegistry::instance().create("simulator", so);

  runtime::Node peer({"observer", "/", {}, {}, std::make_shared<runtime::Context>()});
  std::mutex m;
  std::condition_variable cv;
  int images = 0;
  auto depth = peer.create_subscription<sensor_msgs::msg::Image>(
      "/camera/camera/depth/image_rect_raw", runtime::QoS::sensor_data(), [&](const sensor_msgs::msg::Image&) {
        std::lock_guard<std::mutex> lock(m);
        ++images;
        cv.notify_all();
      });
  peer.start();
  REQUIRE(depth->wait_for_matched(1, 10s));
  auto wait_images = [&](int n, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(m);
    return cv.wait_for(lock, timeout, [&] { return images >= n; });
  };
  CHECK_FALSE(wait_images(1, 1000ms));  // ten frames' time: none before start()
  sim->start();
  CHECK(wait_images(2, 10000ms));
  sim->on_shutdown();
  sim->stop();  // joins the camera worker
  peer.stop();
}

namespace {
// The ParameterError constructing a simulator with `extra` parameters threw (empty: it constructed).
std::string simulator_error(const std::map<std::string, runtime::ParameterValue>& extra) {
  runtime::NodeOptions so{"simulator", "/sim_param_test", {}, {}, nullptr};
  so.parameters["world_yaml"] = {std::string(ALPHANAV_SOURCE_DIR) + "/params/worlds/room.yaml", "test"};
  so.parameters["sim.robot"] = {std::string("sim_param_test"), "test"};
  for (const auto& [key, value] : extra) so.parameters[key] = {value, "test"};
  try {
    auto sim = runtime::ComponentRegistry::instance().create("simulator", so);
  } catch (const runtime::ParameterError& e) {
    return e.what();
  }
  return {};
}
}  // namespace

TEST_CASE("simulator: a non-finite number fails at construction, naming its key") {
  // Before: accepted, and the camera's ray caster never returned.
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> box = {0.0, 0.0, 0.3, 0.3, 0.2};  // the per-box lists need a box
  for (const auto& [key, value] : std::vector<std::pair<std::string, runtime::ParameterValue>>{
           {"initial_pose", std::vector<double>{inf, 0.0, 0.0}},
           {"camera.cx", inf},
           {"camera.cy", -inf},
           {"camera_mount.xyz", std::vector<double>{0.1, 0.0, inf}},
           {"camera_mount.rpy", std::vector<double>{0.0, inf, 0.0}},
           {"obstacles.boxes", std::vector<double>{0.0, 0.0, inf, 0.3, 0.2}},
           {"obstacles.appear_after", std::vector<double>{inf}},
           {"obstacles.trigger_distance", std::vector<double>{inf}},
           {"obstacles.disappear_after", std::vector<double>{-inf}},
           {"obstacles.velocity", std::vector<double>{inf, 0.0}},
       }) {
    CAPTURE(key);
    std::map<std::string, runtime::ParameterValue> extra{{key, value}};
    extra.emplace("obstacles.boxes", box);  // no-op for obstacles.boxes itself
    CHECK_THAT(simulator_error(extra), Catch::Contains("parameter '" + key + "'"));
  }
  CHECK(simulator_error({{"obstacles.boxes", box}, {"initial_pose", std::vector<double>{-1.5, 0.0, 0.0}}}).empty());
}

TEST_CASE("simulator: the old keys sim_robot and camera.mount_xyz fail naming the new ones") {
  CHECK_THAT(simulator_error({{"sim_robot", std::string("x")}}), Catch::Contains("renamed to 'sim.robot'"));
  CHECK_THAT(simulator_error({{"camera.mount_xyz", std::vector<double>{0.1, 0.0, 0.1}}}),
             Catch::Contains("renamed to 'camera_mount.xyz'"));
}

TEST_CASE("simulator: camera_mount.xyz and rpy place the camera on /tf_static") {
  runtime::NodeOptions so{"simulator", "/sim_mount_test", {}, {}, nullptr};
  so.parameters["world_yaml"] = {std::string(ALPHANAV_SOURCE_DIR) + "/params/worlds/room.yaml", "test"};
  so.parameters["sim.robot"] = {std::string("sim_mount_test"), "test"};
  so.parameters["camera_mount.xyz"] = {std::vector<double>{0.05, 0.02, 0.15}, "test"};
  so.parameters["camera_mount.rpy"] = {std::vector<double>{0.0, 0.3, 0.0}, "test"};  // pitched 0.3 rad down
  auto sim = runtime::ComponentRegistry::instance().create("simulator", so);
  runtime::Node peer({"observer", "/", {}, {}, std::make_shared<runtime::Context>()});
  std::mutex m;
  std::optional<geometry_msgs::msg::TransformStamped> mount;
  auto sub = peer.create_subscription<tf2_msgs::msg::TFMessage>(
      "/tf_static", runtime::QoS::latched(), [&](const tf2_msgs::msg::TFMessage& msg) {
        std::lock_guard<std::mutex> lock(m);
        for (const auto& t : msg.transforms())
          if (t.child_frame_id() == "camera_depth_optical_frame") mount = t;
      });
  peer.start();
  REQUIRE(wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(m);
        return mount.has_value();
      },
      10s));
  std::lock_guard<std::mutex> lock(m);
  CHECK(mount->header().frame_id() == "base_link");
  const auto& tr = mount->transform().translation();
  CHECK(tr.x() == Approx(0.05));
  CHECK(tr.y() == Approx(0.02));
  CHECK(tr.z() == Approx(0.15));
  // The optical z axis (the view direction) in base_link: forward and 0.3 rad down.
  const auto& q = mount->transform().rotation();
  const double zx = 2 * (q.x() * q.z() + q.w() * q.y()), zy = 2 * (q.y() * q.z() - q.w() * q.x()),
               zz = 1 - 2 * (q.x() * q.x() + q.y() * q.y());
  CHECK(zx == Approx(std::cos(0.3)));
  CHECK(zy == Approx(0.0).margin(1e-9));
  CHECK(zz == Approx(-std::sin(0.3)));
  peer.stop();
  sim->stop();
}
