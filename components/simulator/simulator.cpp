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
// Time: everything runs on the node clock (runtime/clock.hpp), taken from the
// node. With the launch file's time_scale > 1 physics, camera and every other
// component of the process run that much faster than the wall clock; the
// simulator publishes the node time on /clock for processes and ROS 2 tools
// that use sim time. Physics integrates in substeps of at most 5 ms of node
// time, so a CPU that falls behind slows the camera rate, never the physics'
// accuracy. Physics is a timer on the node's strand; the camera renders on a
// runtime worker (its frames take long), which the runtime starts with the
// node and stops and joins at stop().
//
// Parameters: simulator_params.hpp.
#include <geometry_msgs/msg/TransformStamped.h>
#include <nav_msgs/msg/OccupancyGrid.h>
#include <nav_msgs/msg/Odometry.h>
#include <rosgraph_msgs/msg/Clock.h>
#include <sensor_msgs/msg/CameraInfo.h>
#include <sensor_msgs/msg/Image.h>
#include <tf2_msgs/msg/TFMessage.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>
#include <random>

#include "alphanav/hardware/sim_hardware.hpp"
#include "alphanav/map_io/map_io.hpp"
#include "alphanav/ros_conversions/camera_messages.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/sim_world/height_map.hpp"
#include "obstacle_schedule.hpp"
#include "odometry_drift.hpp"
#include "simulator_params.hpp"

namespace alphanav::components {

class Simulator : public runtime::Node {
 public:
  explicit Simulator(runtime::NodeOptions options)
      : Node(std::move(options)), params_(declare_simulator_params(parameters().scope())) {
    const SimCameraParams& cam = params_.camera;
    k_.width = cam.width;
    k_.height = cam.height;
    k_.fx = cam.fx;
    k_.fy = cam.fy;
    k_.cx = cam.cx;
    k_.cy = cam.cy;
    calibration_ = ros_conversions::pinhole_calibration(cam.width, cam.height, cam.fx, cam.fy, cam.cx, cam.cy);
    base_T_optical_ = optical_in_base(params_.camera_mount);
    odometry_ = DriftingOdometry(params_.odometry.errors);
    const std::string& world = params_.world_yaml;
    try {
      truth_ = map_io::to_costmap(map_io::load_occupancy_map(world));
    } catch (const map_io::MapFileError& e) {
      throw runtime::ConfigError("node " + fqn() + ": parameter 'world_yaml': " + e.what());
    }
    base_world_ = world_ = sim_world::HeightMap(truth_, params_.wall_height);
    camera_world_ = std::make_shared<const sim_world::HeightMap>(world_);
    const SimObstaclesParams& o = params_.obstacles;
    std::vector<ScheduledBox> scheduled;
    for (std::size_t i = 0; i < o.count(); ++i) {
      const double* box = &o.boxes[5 * i];
      ScheduledBox b;
      b.x0 = std::min(box[0], box[2]);
      b.y0 = std::min(box[1], box[3]);
      b.x1 = std::max(box[0], box[2]);
      b.y1 = std::max(box[1], box[3]);
      b.height = box[4];
      b.appear_after = o.appear_after.empty() ? -1.0 : o.appear_after[i];
      b.trigger_distance = o.trigger_distance.empty() ? 0.0 : o.trigger_distance[i];
      b.disappear_after = o.disappear_after.empty() ? -1.0 : o.disappear_after[i];
      if (!o.velocity.empty()) {
        b.vx = o.velocity[2 * i];
        b.vy = o.velocity[2 * i + 1];
      }
      scheduled.push_back(b);
    }
    obstacles_.emplace(std::move(scheduled), truth_.resolution / 2);
    x_ = params_.initial_pose[0];
    y_ = params_.initial_pose[1];
    yaw_ = params_.initial_pose[2];
    robot_ = hardware::sim_robot(params_.robot);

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
    start_ = last_ = now().seconds();
    start_pose_ = {x_, y_, yaw_};
    physics_timer_ =
        create_timer(std::chrono::duration<double>(1.0 / params_.physics_rate), [this] { step_physics(); });
    create_worker("camera", [this](runtime::StopToken& stop) { camera_loop(stop); });
    logger().info("world " + world + ": " + std::to_string(truth_.width) + " x " + std::to_string(truth_.height) +
                  " cells, " + std::to_string(obstacles_->size()) + " scheduled obstacle(s)");
  }

  // The camera worker uses this class' members: join it before they go.
  ~Simulator() override { stop(); }
  void on_shutdown() override {
    robot_.motors->stop();
    std::lock_guard<std::mutex> lock(mutex_);
    logger().info("final pose (" + std::to_string(x_) + ", " + std::to_string(y_) + ", yaw " + std::to_string(yaw_) +
                  "), collisions " + std::to_string(collisions_));
  }

 private:
  bool blocked(double x, double y) const {
    // The robot's footprint: its centre and 8 points on its radius must be in free cells of the true world.
    for (int i = -1; i < 8; ++i) {
      const double a = i * M_PI / 4;
      const double px = x + (i < 0 ? 0 : params_.robot_radius * std::cos(a)),
                   py = y + (i < 0 ? 0 : params_.robot_radius * std::sin(a));
      const auto cell = world_.world_to_cell(px, py);
      if (!cell || world_.at(cell->x, cell->y) > 0.02f) return true;
    }
    return false;
  }

  void step_physics() {
    const double t_now = now().seconds();
    const double elapsed = t_now - last_;
    last_ = t_now;
    if (elapsed <= 0) return;  // the node clock stepped back (a /clock source restarted): start from here
    const double t = t_now - start_;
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
    const double v = (l + r) / 2, w = (r - l) / params_.wheel_separation;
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
    const auto stamp = now().to_msg();
    rosgraph_msgs::msg::Clock clock;
    clock.clock(stamp);
    clock_pub_->publish(clock);
    const PlanarPose& odom = odometry_.pose();
    const PlanarPose map_odom = params_.odometry.localization ? map_to_odom({x_, y_, yaw_}, odom) : start_pose_;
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
    world_pub_->publish(ros_conversions::to_occupancy_grid(c, "map", now().to_msg()));
  }

  void publish_static() {
    tf2_msgs::msg::TFMessage m;
    geometry_msgs::msg::TransformStamped t;
    t.header().frame_id("base_link");
    t.header().stamp(now().to_msg());
    t.child_frame_id(ros_conversions::kDepthOpticalFrame);
    const Eigen::Vector3d xyz = base_T_optical_.translation();
    t.transform().translation().x(xyz.x());
    t.transform().translation().y(xyz.y());
    t.transform().translation().z(xyz.z());
    const Eigen::Quaterniond q(base_T_optical_.rotation());
    t.transform().rotation().x(q.x());
    t.transform().rotation().y(q.y());
    t.transform().rotation().z(q.z());
    t.transform().rotation().w(q.w());
    m.transforms({t});
    tf_static_pub_->publish(m);
  }

  // The camera worker: a frame every 1 / camera.rate of node time until stopped.
  void camera_loop(runtime::StopToken& stop) {
    std::mt19937 rng(7);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    std::vector<float> depth;             // [m] per pixel, 0: nothing within max_range
    std::vector<std::uint16_t> depth_mm;  // [mm] as on the wire, 0: no data
    const std::chrono::duration<double> period(1.0 / params_.camera.rate);  // [s] node time
    for (runtime::Time next = now(); stop.sleep_until(next);) {
      next = next + period;
      if (now() > next) next = now() + period;  // frames a slow CPU missed are skipped, not caught up
      if (params_.camera.stop_after > 0 && now().seconds() - start_ > params_.camera.stop_after) {
        std::lock_guard<std::mutex> lock(mutex_);
        logger().warn("camera stopped (failure injection) with the robot at (" + std::to_string(x_) + ", " +
                      std::to_string(y_) + ")");
        return;
      }
      Eigen::Isometry3d cam;
      std::shared_ptr<const sim_world::HeightMap> snapshot;
      builtin_interfaces::msg::Time stamp;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        cam = costmap_2d::optical_in_map(x_, y_, yaw_, base_T_optical_);
        snapshot = camera_world_;  // the world changes only when a box drops: no copy per frame
        stamp = now().to_msg();
      }
      sim_world::render(*snapshot, k_, cam, params_.camera.max_range, depth);
      const auto header = ros_conversions::make_header(stamp, ros_conversions::kDepthOpticalFrame);
      const auto ci = ros_conversions::to_camera_info(header, calibration_);
      depth_mm.resize(depth.size());
      for (std::size_t i = 0; i < depth.size(); ++i) {
        double z = depth[i];
        if (z < params_.camera.min_range || uni(rng) < params_.camera.dropout) z = 0;
        // D435 stereo noise: sigma = z^2 * subpixel / (f * baseline), subpixel 0.08, baseline 50 mm.
        if (z > 0 && params_.camera.noise) z += gauss(rng) * z * z * 0.08 / (k_.fx * 0.05);
        depth_mm[i] = static_cast<std::uint16_t>(std::clamp(std::lround(z * 1000), 0L, 65535L));
      }
      const auto im = ros_conversions::to_depth_image_16uc1(header, ci.width(), ci.height(), depth_mm);
      info_pub_->publish(ci);
      depth_pub_->publish(im);
    }
  }

  const SimulatorParams params_;
  planner_core::Costmap truth_;
  sim_world::HeightMap base_world_, world_;                   // the walls; walls + present boxes
  std::shared_ptr<const sim_world::HeightMap> camera_world_;  // what the camera renders, replaced on drops
  std::optional<ObstacleSchedule> obstacles_;
  std::vector<ObstacleSchedule::Event> events_;
  double x_ = 0, y_ = 0, yaw_ = 0;
  std::size_t collisions_ = 0, ticks_ = 0;
  Eigen::Isometry3d base_T_optical_;  // camera_depth_optical_frame in base_link
  hardware::SimRobot robot_;
  costmap_2d::PinholeIntrinsics k_;
  map_io::CameraCalibration calibration_;       // of k_, for the CameraInfo
  static constexpr double kMaxSubstep = 0.005;  // [s] node time
  double start_ = 0, last_ = 0;                 // [s] node time
  DriftingOdometry odometry_;
  PlanarPose start_pose_;
  std::mutex mutex_;  // the robot's state and world, shared by physics and the camera worker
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
