// simulator: the robot and its world without hardware. The world is a
// map_server map (lethal cells become walls `wall_height` high) plus boxes that
// drop in at given times or when the robot comes near them, vanish at given
// times and move at a constant velocity while there (obstacle_schedule.hpp). The robot is a
// differential drive moved by the simulated motors the motor_step_controller
// drives (hardware::sim_robot: same process), so its deadband and trim errors
// are in the loop. Publishes ground truth on /tf (map → odom → base_link),
// base_link → camera on /tf_static, and a simulated D435 depth stream exactly
// as realsense-ros does (16UC1 mm + CameraInfo, same topics, frame, QoS), with
// noise growing with z², dropouts and the minimum range.
//
// Odometry drifts as configured (odometry.*): odom → base_link integrates the
// true motion through scale and heading errors, and map → odom cancels the
// drift as a localizer would (or, with odometry.localization false, stays at
// the start pose, so the robot navigates on dead reckoning alone).
//
// Time: everything runs on the node clock (runtime/clock.hpp). With the
// launch file's time_scale > 1 physics, camera and every other component of
// the process run that much faster than the wall clock; the simulator
// publishes the node time on /clock for processes and ROS 2 tools that use
// sim time. Physics integrates in substeps of at most 5 ms of node time, so a
// CPU that falls behind slows the camera rate, never the physics' accuracy.
#include <geometry_msgs/msg/TransformStamped.h>
#include <nav_msgs/msg/OccupancyGrid.h>
#include <nav_msgs/msg/Odometry.h>
#include <rosgraph_msgs/msg/Clock.h>
#include <sensor_msgs/msg/CameraInfo.h>
#include <sensor_msgs/msg/Image.h>
#include <tf2_msgs/msg/TFMessage.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <optional>
#include <random>
#include <thread>

#include "alphanav/hardware/sim_hardware.hpp"
#include "alphanav/map_io/map_io.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/sim_world/height_map.hpp"
#include "obstacle_schedule.hpp"
#include "odometry_drift.hpp"

namespace alphanav::components {

class Simulator : public runtime::Node {
 public:
  explicit Simulator(runtime::NodeOptions options) : Node(std::move(options)) {
    const auto world = declare_parameter<std::string>("world_yaml", "", {"map_server .yaml of the world"});
    const double wall_height = declare_parameter("wall_height", 0.5, {"[m]", 0.01, 10.0, {}});
    const auto pose = declare_parameter<std::vector<double>>("initial_pose", {0.0, 0.0, 0.0}, {"x, y [m], yaw [rad]"});
    wheel_separation_ = declare_parameter("wheel_separation", 0.088, {"true track width [m]", 0.01, 2.0, {}});
    robot_radius_ = declare_parameter("robot_radius", 0.1, {"collision radius [m]", 0.01, 2.0, {}});
    const auto robot = declare_parameter<std::string>("sim_robot", "alphabot2", {"the simulated robot's devices"});
    const double physics_rate = declare_parameter("physics_rate", 200.0, {"[Hz]", 10.0, 2000.0, {}});
    camera_rate_ = declare_parameter("camera.rate", 15.0, {"[Hz]", 0.1, 90.0, {}});
    k_.width = static_cast<int>(declare_parameter<std::int64_t>("camera.width", 640, {"[px]", 16.0, 4096.0, {}}));
    k_.height = static_cast<int>(declare_parameter<std::int64_t>("camera.height", 480, {"[px]", 16.0, 4096.0, {}}));
    k_.fx = declare_parameter("camera.fx", 382.6, {"[px]", 1.0, 1e5, {}});
    k_.fy = declare_parameter("camera.fy", 382.6, {"[px]", 1.0, 1e5, {}});
    k_.cx = declare_parameter("camera.cx", 319.0, {"[px]"});
    k_.cy = declare_parameter("camera.cy", 246.3, {"[px]"});
    const auto mount =
        declare_parameter<std::vector<double>>("camera.mount_xyz", {0.1, 0.0, 0.1}, {"[m] in base_link"});
    min_range_ = declare_parameter("camera.min_range", 0.2, {"[m]", 0.0, 10.0, {}});
    max_range_ = declare_parameter("camera.max_range", 6.0, {"[m]", 0.1, 50.0, {}});
    noise_ = declare_parameter("camera.noise", true, {"depth noise ~ z^2 (D435 stereo model)"});
    dropout_ = declare_parameter("camera.dropout", 0.01, {"share of pixels without data", 0.0, 0.9, {}});
    camera_stop_after_ =
        declare_parameter("camera.stop_after", 0.0,
                          {"failure injection: the camera goes silent after this long [s] (0: never)", 0.0, 1e6, {}});
    const auto boxes =
        declare_parameter<std::vector<double>>("obstacles.boxes", {}, {"x0 y0 x1 y1 height, per box [m]"});
    const auto after =
        declare_parameter<std::vector<double>>("obstacles.appear_after", {}, {"[s] per box (< 0: never)"});
    const auto near = declare_parameter<std::vector<double>>(
        "obstacles.trigger_distance", {}, {"[m] per box: appear when the robot is this close (0: off)"});
    const auto gone =
        declare_parameter<std::vector<double>>("obstacles.disappear_after", {}, {"[s] per box (< 0: never)"});
    const auto velocity = declare_parameter<std::vector<double>>(
        "obstacles.velocity", {}, {"vx vy [m/s] per box: moves while present (empty: all still)"});
    OdometryErrors odom_errors;
    odom_errors.linear_scale = declare_parameter("odometry.linear_scale_error", 0.0,
                                                 {"odom distance = (1 + e) x true distance", -0.5, 0.5, {}});
    odom_errors.angular_scale = declare_parameter("odometry.angular_scale_error", 0.0,
                                                  {"odom rotation = (1 + e) x true rotation", -0.5, 0.5, {}});
    odom_errors.yaw_per_metre =
        declare_parameter("odometry.yaw_drift", 0.0, {"[rad/m] heading creep per metre driven", -1.0, 1.0, {}});
    localization_ = declare_parameter(
        "odometry.localization", true,
        {"publish map -> odom that cancels the drift (a perfect localizer); false: dead reckoning only"});
    odometry_ = DriftingOdometry(odom_errors);
    if (world.empty()) throw runtime::ParameterError("node " + fqn() + ": parameter 'world_yaml' is required");
    if (pose.size() != 3 || mount.size() != 3)
      throw runtime::ParameterError("node " + fqn() + ": initial_pose and camera.mount_xyz need 3 numbers");
    const std::size_t n_boxes = boxes.size() / 5;
    auto check_per_box = [&](const char* key, const std::vector<double>& v, std::size_t per) {
      if (!v.empty() && v.size() != per * n_boxes)
        throw runtime::ParameterError("node " + fqn() + ": obstacles." + key + " has " + std::to_string(v.size()) +
                                      " numbers; " + std::to_string(per) + " per box of obstacles.boxes (" +
                                      std::to_string(n_boxes) + " boxes) or none");
    };
    if (boxes.size() % 5 != 0)
      throw runtime::ParameterError("node " + fqn() + ": obstacles.boxes has " + std::to_string(boxes.size()) +
                                    " numbers; it needs 5 per box (x0 y0 x1 y1 height)");
    check_per_box("appear_after", after, 1);
    check_per_box("trigger_distance", near, 1);
    check_per_box("disappear_after", gone, 1);
    check_per_box("velocity", velocity, 2);
    try {
      truth_ = map_io::to_costmap(map_io::load_occupancy_map(world));
    } catch (const map_io::MapFileError& e) {
      throw runtime::ConfigError("node " + fqn() + ": parameter 'world_yaml': " + e.what());
    }
    base_world_ = world_ = sim_world::HeightMap(truth_, wall_height);
    camera_world_ = std::make_shared<const sim_world::HeightMap>(world_);
    std::vector<ScheduledBox> scheduled;
    for (std::size_t i = 0; i < n_boxes; ++i) {
      ScheduledBox b;
      b.x0 = std::min(boxes[5 * i], boxes[5 * i + 2]);
      b.y0 = std::min(boxes[5 * i + 1], boxes[5 * i + 3]);
      b.x1 = std::max(boxes[5 * i], boxes[5 * i + 2]);
      b.y1 = std::max(boxes[5 * i + 1], boxes[5 * i + 3]);
      b.height = boxes[5 * i + 4];
      b.appear_after = after.empty() ? -1.0 : after[i];
      b.trigger_distance = near.empty() ? 0.0 : near[i];
      b.disappear_after = gone.empty() ? -1.0 : gone[i];
      if (!velocity.empty()) {
        b.vx = velocity[2 * i];
        b.vy = velocity[2 * i + 1];
      }
      scheduled.push_back(b);
    }
    obstacles_.emplace(std::move(scheduled), truth_.resolution / 2);
    x_ = pose[0];
    y_ = pose[1];
    yaw_ = pose[2];
    mount_ = Eigen::Vector3d(mount[0], mount[1], mount[2]);
    robot_ = hardware::sim_robot(robot);

    tf_pub_ = create_publisher<tf2_msgs::msg::TFMessage>("/tf", runtime::QoS::default_profile());
    tf_static_pub_ = create_publisher<tf2_msgs::msg::TFMessage>("/tf_static", runtime::QoS::latched());
    clock_pub_ = create_publisher<rosgraph_msgs::msg::Clock>("/clock", runtime::QoS::clock());
    truth_pub_ = create_publisher<nav_msgs::msg::Odometry>("sim/ground_truth", runtime::QoS::default_profile());
    world_pub_ = create_publisher<nav_msgs::msg::OccupancyGrid>("sim/world", runtime::QoS::latched());
    depth_pub_ = create_publisher<sensor_msgs::msg::Image>("/camera/camera/depth/image_rect_raw",
                                                           runtime::QoS::realsense_default());
    info_pub_ = create_publisher<sensor_msgs::msg::CameraInfo>("/camera/camera/depth/camera_info",
                                                               runtime::QoS::realsense_default());
    publish_static();
    publish_world();
    start_ = last_ = runtime::node_clock::now_s();
    start_pose_ = {x_, y_, yaw_};
    physics_timer_ = create_timer(std::chrono::duration<double>(1.0 / physics_rate), [this] { step_physics(); });
    camera_thread_ = std::thread([this] { camera_loop(); });
    logger().info("world " + world + ": " + std::to_string(truth_.width) + " x " + std::to_string(truth_.height) +
                  " cells, " + std::to_string(obstacles_->size()) + " scheduled obstacle(s)");
  }

  ~Simulator() override { stop_camera(); }
  void on_shutdown() override {
    robot_.motors->stop();
    stop_camera();
    std::lock_guard<std::mutex> lock(mutex_);
    logger().info("final pose (" + std::to_string(x_) + ", " + std::to_string(y_) + ", yaw " + std::to_string(yaw_) +
                  "), collisions " + std::to_string(collisions_));
  }

 private:
  void stop_camera() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      running_ = false;
    }
    cv_.notify_all();
    if (camera_thread_.joinable()) camera_thread_.join();
  }

  bool blocked(double x, double y) const {
    // The robot's footprint: its centre and 8 points on its radius must be in free cells of the true world.
    for (int i = -1; i < 8; ++i) {
      const double a = i * M_PI / 4;
      const double px = x + (i < 0 ? 0 : robot_radius_ * std::cos(a)),
                   py = y + (i < 0 ? 0 : robot_radius_ * std::sin(a));
      const auto cell = world_.world_to_cell(px, py);
      if (!cell || world_.at(cell->x, cell->y) > 0.02f) return true;
    }
    return false;
  }

  void step_physics() {
    const double now = runtime::node_clock::now_s();
    const double elapsed = now - last_;
    last_ = now;
    if (elapsed <= 0) return;  // the node clock stepped back (a /clock source restarted): start from here
    const double t = now - start_;
    std::lock_guard<std::mutex> lock(mutex_);
    const int substeps = std::max(1, static_cast<int>(std::ceil(elapsed / kMaxSubstep)));
    for (int i = 0; i < substeps; ++i) integrate(elapsed / substeps);
    events_.clear();
    if (obstacles_->advance(t, elapsed, x_, y_, events_)) {
      world_ = base_world_;
      obstacles_->for_each_present(
          [&](double x0, double y0, double x1, double y1, double h) { world_.add_box(x0, y0, x1, y1, h); });
      camera_world_ = std::make_shared<const sim_world::HeightMap>(world_);
      publish_world();
    }
    for (const auto& e : events_)
      logger().info(std::string(e.appeared ? "obstacle dropped" : "obstacle removed") + " at (" + std::to_string(e.x) +
                    ", " + std::to_string(e.y) + ") t = " + std::to_string(t) + " s");
    // The IR sensors: something within 5 cm of the front.
    robot_.ir->set(blocked(x_ + 0.05 * std::cos(yaw_), y_ + 0.05 * std::sin(yaw_)));
    if (++ticks_ % 4 == 0) publish_pose();
  }

  // One substep of `dt` [s] node time; the caller holds the mutex.
  void integrate(double dt) {
    robot_.motors->advance(dt);
    double l, r;
    robot_.motors->wheel_speeds(l, r);
    const double v = (l + r) / 2, w = (r - l) / wheel_separation_;
    const double nx = x_ + v * dt * std::cos(yaw_ + w * dt / 2), ny = y_ + v * dt * std::sin(yaw_ + w * dt / 2);
    if (!blocked(nx, ny)) {
      x_ = nx;
      y_ = ny;
    } else if (v != 0) {
      ++collisions_;
    }
    yaw_ = std::remainder(yaw_ + w * dt, 2 * M_PI);
    odometry_.advance(v * dt, w * dt);  // the wheels turn even against a wall: odometry does not know
  }

  void publish_pose() {
    const auto stamp = ros_conversions::now();
    rosgraph_msgs::msg::Clock clock;
    clock.clock(stamp);
    clock_pub_->publish(clock);
    const PlanarPose& odom = odometry_.pose();
    const PlanarPose map_odom = localization_ ? map_to_odom({x_, y_, yaw_}, odom) : start_pose_;
    tf_pub_->publish(
        ros_conversions::planar_pose_tf(stamp, {map_odom.x, map_odom.y, map_odom.yaw}, {odom.x, odom.y, odom.yaw}));
    nav_msgs::msg::Odometry o;
    o.header().frame_id("map");
    o.header().stamp(stamp);
    o.child_frame_id("base_link");
    o.pose().pose().position().x(x_);
    o.pose().pose().position().y(y_);
    o.pose().pose().orientation(ros_conversions::quaternion_from_yaw(yaw_));
    truth_pub_->publish(o);
  }

  // The true obstacles (walls and dropped boxes) as an OccupancyGrid, for
  // comparing what the robot mapped with the truth.
  void publish_world() {
    planner_core::Costmap c(world_.width, world_.height, world_.resolution, world_.origin_x, world_.origin_y);
    for (std::size_t i = 0; i < c.size(); ++i)
      c.cells[i] = world_.heights[i] > 0.02f ? planner_core::cost::kLethal : planner_core::cost::kFree;
    world_pub_->publish(ros_conversions::to_occupancy_grid(c, "map", ros_conversions::now()));
  }

  void publish_static() {
    tf2_msgs::msg::TFMessage m;
    geometry_msgs::msg::TransformStamped t;
    t.header().frame_id("base_link");
    t.header().stamp(ros_conversions::now());
    t.child_frame_id("camera_depth_optical_frame");
    t.transform().translation().x(mount_.x());
    t.transform().translation().y(mount_.y());
    t.transform().translation().z(mount_.z());
    const Eigen::Quaterniond q(costmap_2d::optical_in_camera_link());
    t.transform().rotation().x(q.x());
    t.transform().rotation().y(q.y());
    t.transform().rotation().z(q.z());
    t.transform().rotation().w(q.w());
    m.transforms({t});
    tf_static_pub_->publish(m);
  }

  void camera_loop() {
    std::mt19937 rng(7);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    std::vector<float> depth;
    auto next = std::chrono::steady_clock::now();
    const auto period = runtime::node_clock::to_wall(std::chrono::duration<double>(1.0 / camera_rate_));
    while (true) {
      {
        std::unique_lock<std::mutex> lock(mutex_);
        if (cv_.wait_until(lock, next, [&] { return !running_; })) return;
      }
      next += period;
      if (std::chrono::steady_clock::now() > next) next = std::chrono::steady_clock::now() + period;
      if (camera_stop_after_ > 0 && runtime::node_clock::now_s() - start_ > camera_stop_after_) {
        std::lock_guard<std::mutex> lock(mutex_);
        logger().warn("camera stopped (failure injection) with the robot at (" + std::to_string(x_) + ", " +
                      std::to_string(y_) + ")");
        return;
      }
      Eigen::Isometry3d cam = Eigen::Isometry3d::Identity();
      std::shared_ptr<const sim_world::HeightMap> snapshot;
      builtin_interfaces::msg::Time stamp;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        cam.translate(Eigen::Vector3d(x_, y_, 0)).rotate(Eigen::AngleAxisd(yaw_, Eigen::Vector3d::UnitZ()));
        cam.translate(mount_).rotate(Eigen::Quaterniond(costmap_2d::optical_in_camera_link()));
        snapshot = camera_world_;  // the world changes only when a box drops: no copy per frame
        stamp = ros_conversions::now();
      }
      sim_world::render(*snapshot, k_, cam, max_range_, depth);
      sensor_msgs::msg::CameraInfo ci;
      ci.header().stamp(stamp);
      ci.header().frame_id("camera_depth_optical_frame");
      ci.width(static_cast<std::uint32_t>(k_.width));
      ci.height(static_cast<std::uint32_t>(k_.height));
      ci.distortion_model("plumb_bob");
      ci.d({0, 0, 0, 0, 0});
      ci.k({k_.fx, 0, k_.cx, 0, k_.fy, k_.cy, 0, 0, 1});
      ci.r({1, 0, 0, 0, 1, 0, 0, 0, 1});
      ci.p({k_.fx, 0, k_.cx, 0, 0, k_.fy, k_.cy, 0, 0, 0, 1, 0});
      sensor_msgs::msg::Image im;
      im.header() = ci.header();
      im.width(ci.width());
      im.height(ci.height());
      im.encoding("16UC1");
      im.step(ci.width() * 2);
      std::vector<std::uint8_t> bytes(depth.size() * 2);
      for (std::size_t i = 0; i < depth.size(); ++i) {
        double z = depth[i];
        if (z < min_range_ || uni(rng) < dropout_) z = 0;
        // D435 stereo noise: sigma = z^2 * subpixel / (f * baseline), subpixel 0.08, baseline 50 mm.
        if (z > 0 && noise_) z += gauss(rng) * z * z * 0.08 / (k_.fx * 0.05);
        const auto mm = static_cast<std::uint16_t>(std::clamp(std::lround(z * 1000), 0L, 65535L));
        std::memcpy(&bytes[2 * i], &mm, 2);
      }
      im.data(std::move(bytes));
      info_pub_->publish(ci);
      depth_pub_->publish(im);
    }
  }

  planner_core::Costmap truth_;
  sim_world::HeightMap base_world_, world_;                   // the walls; walls + present boxes
  std::shared_ptr<const sim_world::HeightMap> camera_world_;  // what the camera renders, replaced on drops
  std::optional<ObstacleSchedule> obstacles_;
  std::vector<ObstacleSchedule::Event> events_;
  double x_ = 0, y_ = 0, yaw_ = 0, wheel_separation_ = 0.088, robot_radius_ = 0.1;
  std::size_t collisions_ = 0, ticks_ = 0;
  Eigen::Vector3d mount_;
  hardware::SimRobot robot_;
  costmap_2d::PinholeIntrinsics k_;
  double camera_rate_ = 15, min_range_ = 0.2, max_range_ = 6, dropout_ = 0.01, camera_stop_after_ = 0;
  bool noise_ = true;
  static constexpr double kMaxSubstep = 0.005;  // [s] node time
  double start_ = 0, last_ = 0;                 // [s] node time
  DriftingOdometry odometry_;
  PlanarPose start_pose_;
  bool localization_ = true;
  std::mutex mutex_;
  std::condition_variable cv_;
  bool running_ = true;
  std::thread camera_thread_;
  std::shared_ptr<runtime::Publisher<tf2_msgs::msg::TFMessage>> tf_pub_, tf_static_pub_;
  std::shared_ptr<runtime::Publisher<nav_msgs::msg::Odometry>> truth_pub_;
  std::shared_ptr<runtime::Publisher<rosgraph_msgs::msg::Clock>> clock_pub_;
  std::shared_ptr<runtime::Publisher<nav_msgs::msg::OccupancyGrid>> world_pub_;
  std::shared_ptr<runtime::Publisher<sensor_msgs::msg::Image>> depth_pub_;
  std::shared_ptr<runtime::Publisher<sensor_msgs::msg::CameraInfo>> info_pub_;
  std::unique_ptr<runtime::Timer> physics_timer_;
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::Simulator, "simulator")
