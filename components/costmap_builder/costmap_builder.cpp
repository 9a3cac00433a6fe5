// costmap_builder: turns depth images into the costmap the planner uses.
// Layers: static (the latched `map`, optional), obstacles from depth, Nav2's
// inflation. Publishes `costmap` (nav_msgs/OccupancyGrid, latched, Nav2's
// value conversion, frame `global_frame`) at `publish_frequency`.
//
// Inputs: depth as realsense-ros publishes it (16UC1 mm or 32FC1 m) with its
// camera_info; the robot pose from /tf (map → odom → base_link) or an
// Odometry topic; the camera mount from parameters or /tf_static. Frames that
// cannot be used are dropped with one rate-limited log line each and counted.
#include <alphanav_msgs/msg/CostmapStats.h>
#include <nav_msgs/msg/OccupancyGrid.h>
#include <nav_msgs/msg/Odometry.h>
#include <sensor_msgs/msg/CameraInfo.h>
#include <sensor_msgs/msg/Image.h>
#include <tf2_msgs/msg/TFMessage.h>

#include <cmath>
#include <map>
#include <optional>

#include "alphanav/costmap_2d/costmap_layers.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/tf_buffer/transform_buffer.hpp"

namespace alphanav::components {

using planner_core::Costmap;

namespace {
runtime::QoS qos_named(const std::string& name) {
  if (name == "sensor_data") return runtime::QoS::sensor_data();
  if (name == "realsense_default") return runtime::QoS::realsense_default();
  if (name == "latched") return runtime::QoS::latched();
  return runtime::QoS::default_profile();
}

}  // namespace

class CostmapBuilder : public runtime::Node {
 public:
  explicit CostmapBuilder(runtime::NodeOptions options) : Node(std::move(options)) {
    global_frame_ = declare_parameter<std::string>("global_frame", "map");
    base_frame_ = declare_parameter<std::string>("robot_base_frame", "base_link");
    const auto depth_topic =
        declare_parameter<std::string>("depth_topic", "/camera/camera/depth/image_rect_raw", {"sensor_msgs/Image"});
    const auto info_topic = declare_parameter<std::string>("camera_info_topic", "/camera/camera/depth/camera_info");
    const auto depth_qos =
        declare_parameter<std::string>("depth_qos", "sensor_data",
                                       {"QoS of the depth subscription (best effort matches any camera)",
                                        {},
                                        {},
                                        {"sensor_data", "default", "realsense_default"}});
    depth_scale_ = declare_parameter("depth_scale", 0.001, {"metres per unit of 16UC1 depth", 1e-6, 1.0, {}});
    camera_from_tf_ =
        declare_parameter("camera_from_tf", false, {"camera mount from /tf_static instead of parameters"});
    const auto xyz = declare_parameter<std::vector<double>>("camera_mount.xyz", {0.1, 0.0, 0.1},
                                                            {"camera_link in robot_base_frame [m]"});
    const auto rpy = declare_parameter<std::vector<double>>("camera_mount.rpy", {0.0, 0.0, 0.0},
                                                            {"camera_link roll, pitch, yaw [rad]"});
    if (xyz.size() != 3 || rpy.size() != 3)
      throw runtime::ParameterError("node " + fqn() + ": camera_mount.xyz and camera_mount.rpy need 3 numbers each");
    base_T_camera_ = costmap_2d::optical_in_base({xyz[0], xyz[1], xyz[2]}, {rpy[0], rpy[1], rpy[2]});
    const auto pose_source = declare_parameter<std::string>(
        "pose_source", "tf", {"robot pose from /tf or an Odometry topic", {}, {}, {"tf", "odom"}});
    const auto odom_topic = declare_parameter<std::string>("odom_topic", "odom");
    transform_tolerance_ =
        declare_parameter("transform_tolerance", 0.5, {"max pose age vs the image [s]", 0.0, 60.0, {}});
    const bool use_static_map = declare_parameter("use_static_map", true, {"static layer from the latched map topic"});
    const auto map_topic = declare_parameter<std::string>("map_topic", "map");
    const double width = declare_parameter("width", 10.0, {"costmap size without a static map [m]", 0.1, 1e4, {}});
    const double height = declare_parameter("height", 10.0, {"[m]", 0.1, 1e4, {}});
    const double resolution = declare_parameter("resolution", 0.05, {"[m/cell]", 0.005, 10.0, {}});
    const double origin_x = declare_parameter("origin_x", -5.0, {"[m]"});
    const double origin_y = declare_parameter("origin_y", -5.0, {"[m]"});
    costmap_2d::LayersParams lp;
    auto& ob = lp.obstacles;
    ob.min_range = declare_parameter("min_range", ob.min_range, {"[m]", 0.0, 100.0, {}});
    ob.max_range = declare_parameter("max_range", ob.max_range, {"[m]", 0.01, 100.0, {}});
    ob.min_obstacle_height = declare_parameter("min_obstacle_height", ob.min_obstacle_height, {"[m]", -10.0, 10.0, {}});
    ob.max_obstacle_height = declare_parameter("max_obstacle_height", ob.max_obstacle_height, {"[m]", -10.0, 10.0, {}});
    ob.window = declare_parameter("window", ob.window, {"marking/clearing half-size [m]", 0.1, 100.0, {}});
    ob.pixel_stride = static_cast<int>(declare_parameter<std::int64_t>("pixel_stride", 2, {"", 1.0, 64.0, {}}));
    ob.min_points =
        static_cast<int>(declare_parameter<std::int64_t>("min_points", 2, {"points to mark a cell", 1.0, 1e4, {}}));
    ob.mark_frames = static_cast<int>(declare_parameter<std::int64_t>(
        "mark_frames", 1, {"frames in a row that must mark a cell before it turns lethal", 1.0, 255.0, {}}));
    ob.clear_frames = static_cast<int>(declare_parameter<std::int64_t>(
        "clear_frames", 1, {"frames in a row that must see through a cell before it turns free", 1.0, 255.0, {}}));
    auto& inf = lp.inflation;
    inf.inscribed_radius = declare_parameter("robot_radius", inf.inscribed_radius, {"[m]", 0.0, 10.0, {}});
    inf.inflation_radius = declare_parameter("inflation_radius", inf.inflation_radius, {"[m]", 0.0, 50.0, {}});
    inf.cost_scaling_factor =
        declare_parameter("cost_scaling_factor", inf.cost_scaling_factor, {"[1/m]", 1e-6, 1e3, {}});
    lp.track_unknown_space = declare_parameter("track_unknown_space", true);
    lp.static_match_distance = declare_parameter(
        "static_match_distance", 0.0,
        {"[m] depth points this close to a static obstacle are that obstacle (0: off; at most robot_radius)",
         0.0,
         1.0,
         {}});
    const double frequency = declare_parameter("publish_frequency", 1.0, {"[Hz]", 0.01, 100.0, {}});
    depth_timeout_ = declare_parameter(
        "depth_timeout", 0.0,
        {"no usable depth for this long: stop refreshing the costmap so planners see it stale [s] (0: off)",
         0.0,
         1e4,
         {}});
    const auto costmap_topic = declare_parameter<std::string>("costmap_topic", "costmap");
    if (ob.min_range >= ob.max_range)
      throw runtime::ParameterError("node " + fqn() + ": min_range must be below max_range");
    if (ob.min_obstacle_height >= ob.max_obstacle_height)
      throw runtime::ParameterError("node " + fqn() + ": min_obstacle_height must be below max_obstacle_height");
    if (lp.static_match_distance > inf.inscribed_radius)
      throw runtime::ParameterError("node " + fqn() + ": static_match_distance " +
                                    std::to_string(lp.static_match_distance) + " must be <= robot_radius " +
                                    std::to_string(inf.inscribed_radius) +
                                    " (only cells the robot cannot enter anyway may be explained away)");
    if (inf.inflation_radius < inf.inscribed_radius)
      throw runtime::ParameterError("node " + fqn() + ": inflation_radius must be >= robot_radius");
    params_ = lp;

    if (!use_static_map) {
      const Costmap blank(static_cast<int>(std::lround(width / resolution)),
                          static_cast<int>(std::lround(height / resolution)), resolution, origin_x, origin_y,
                          lp.track_unknown_space ? planner_core::cost::kUnknown : 0);
      layers_.emplace(blank, params_);
    } else {
      map_sub_ = create_subscription<nav_msgs::msg::OccupancyGrid>(
          map_topic, runtime::QoS::latched(), [this](const nav_msgs::msg::OccupancyGrid& m) { on_map(m); });
    }
    costmap_pub_ = create_publisher<nav_msgs::msg::OccupancyGrid>(costmap_topic, runtime::QoS::latched());
    stats_pub_ =
        create_publisher<alphanav_msgs::msg::CostmapStats>(costmap_topic + "/stats", runtime::QoS::default_profile());
    info_sub_ = create_subscription<sensor_msgs::msg::CameraInfo>(
        info_topic, qos_named(depth_qos), [this](const sensor_msgs::msg::CameraInfo& c) { on_camera_info(c); });
    depth_sub_ = create_subscription<sensor_msgs::msg::Image>(
        depth_topic, qos_named(depth_qos), [this](const sensor_msgs::msg::Image& im) { on_depth(im); });
    tf_sub_ = create_subscription<tf2_msgs::msg::TFMessage>(
        "/tf", runtime::QoS::default_profile(), [this](const tf2_msgs::msg::TFMessage& m) { tf_.set(m, false); });
    tf_static_sub_ = create_subscription<tf2_msgs::msg::TFMessage>(
        "/tf_static", runtime::QoS::latched(), [this](const tf2_msgs::msg::TFMessage& m) { tf_.set(m, true); });
    if (pose_source == "odom")
      odom_sub_ = create_subscription<nav_msgs::msg::Odometry>(
          odom_topic, runtime::QoS::default_profile(), [this](const nav_msgs::msg::Odometry& o) { on_odom(o); });
    publish_timer_ = create_timer(std::chrono::duration<double>(1.0 / frequency), [this] { publish(); });
  }

  /// The latest costs, shareable with an in-process planner (immutable copy).
  std::shared_ptr<const Costmap> snapshot() const {
    std::lock_guard<std::mutex> lock(snapshot_mutex_);
    return snapshot_;
  }
  std::size_t frames_used() const { return frames_used_; }

 private:
  void drop(const std::string& reason, const std::string& detail) {
    ++dropped_[reason];
    throttled_.log(logger(), runtime::LogLevel::Warn, reason,
                   "dropping depth frame: " + detail + " (" + std::to_string(dropped_[reason]) + " so far)");
  }

  void on_map(const nav_msgs::msg::OccupancyGrid& m) {
    try {
      const Costmap map = ros_conversions::to_costmap(m);
      if (m.header().frame_id() != global_frame_)
        throw ros_conversions::ConversionError("frame '" + m.header().frame_id() + "', expected '" + global_frame_ +
                                               "'");
      if (layers_)
        layers_->set_static(map);
      else
        layers_.emplace(map, params_);
      logger().info("static map " + std::to_string(map.width) + " x " + std::to_string(map.height) + " at " +
                    std::to_string(map.resolution) + " m/cell");
      changed_ = true;
    } catch (const ros_conversions::ConversionError& e) {
      logger().error(std::string("ignoring the map: ") + e.what());
    }
  }

  void on_camera_info(const sensor_msgs::msg::CameraInfo& c) {
    intrinsics_ = costmap_2d::PinholeIntrinsics{
        static_cast<int>(c.width()), static_cast<int>(c.height()), c.k()[0], c.k()[4], c.k()[2], c.k()[5]};
  }

  void on_odom(const nav_msgs::msg::Odometry& o) {
    const auto& p = o.pose().pose();
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translate(Eigen::Vector3d(p.position().x(), p.position().y(), p.position().z()));
    t.rotate(Eigen::Quaterniond(p.orientation().w(), p.orientation().x(), p.orientation().y(), p.orientation().z())
                 .normalized());
    tf_.set(o.header().frame_id(), o.child_frame_id().empty() ? base_frame_ : o.child_frame_id(), t,
            ros_conversions::to_seconds(o.header().stamp()), false);
  }

  void on_depth(const sensor_msgs::msg::Image& im) {
    if (!layers_) return drop("no_map", "no static map received yet on the map topic");
    if (!intrinsics_) return drop("no_camera_info", "no camera_info received yet");
    costmap_2d::DepthImage d;
    d.width = static_cast<int>(im.width());
    d.height = static_cast<int>(im.height());
    d.step = im.step();
    d.data = im.data().data();
    d.big_endian = im.is_bigendian() != 0;
    d.depth_scale = depth_scale_;
    if (im.encoding() == "16UC1" || im.encoding() == "mono16")
      d.encoding = costmap_2d::DepthEncoding::k16UC1;
    else if (im.encoding() == "32FC1")
      d.encoding = costmap_2d::DepthEncoding::k32FC1;
    else
      return drop("encoding", "encoding '" + im.encoding() + "' (expected 16UC1 or 32FC1)");
    const std::string bad = costmap_2d::validate_depth(d, im.data().size(), *intrinsics_);
    if (!bad.empty()) return drop("malformed", bad);
    const double stamp = ros_conversions::to_seconds(im.header().stamp());
    Eigen::Isometry3d map_T_base, base_T_cam = base_T_camera_;
    try {
      map_T_base = tf_.lookup(global_frame_, base_frame_, stamp, transform_tolerance_);
      if (camera_from_tf_) base_T_cam = tf_.lookup(base_frame_, im.header().frame_id(), stamp, transform_tolerance_);
    } catch (const tf_buffer::TransformError& e) {
      return drop("pose", e.what());
    }
    if (!map_T_base.matrix().allFinite()) return drop("pose", "the robot pose is not finite");
    const Eigen::Isometry3d map_T_cam = map_T_base * base_T_cam;
    const auto t0 = std::chrono::steady_clock::now();
    const auto box = layers_->add_depth(d, *intrinsics_, map_T_cam, map_T_base.translation().head<2>());
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    update_ms_last_ = ms;
    update_ms_total_ += ms;
    update_ms_max_ = std::max(update_ms_max_, ms);
    ++frames_used_;
    last_frame_ = runtime::node_clock::now_s();
    if (!box.empty()) changed_ = true;
  }

  void publish() {
    if (!layers_) return;
    if (depth_timeout_ > 0 && runtime::node_clock::now_s() - last_frame_ > depth_timeout_) {
      // A costmap without fresh depth must not look fresh: let it go stale.
      throttled_.log(logger(), runtime::LogLevel::Warn, "depth_timeout",
                     "no usable depth frame for " + std::to_string(depth_timeout_) + " s: costmap not refreshed");
      return;
    }
    if (changed_ || !published_once_) {
      auto snap = layers_->snapshot();
      {
        std::lock_guard<std::mutex> lock(snapshot_mutex_);
        snapshot_ = snap;
      }
      message_ = ros_conversions::to_occupancy_grid(*snap, global_frame_, ros_conversions::now());
      changed_ = false;
    } else {
      message_.header().stamp(ros_conversions::now());  // unchanged costs, fresh stamp: not stale
    }
    costmap_pub_->publish(message_);
    published_once_ = true;
    alphanav_msgs::msg::CostmapStats st;
    st.header() = message_.header();
    st.frames_used(frames_used_);
    std::size_t dropped = 0;
    for (const auto& [reason, n] : dropped_) dropped += n;
    st.frames_dropped(dropped);
    st.update_ms_last(update_ms_last_);
    st.update_ms_mean(frames_used_ ? update_ms_total_ / static_cast<double>(frames_used_) : 0.0);
    st.update_ms_max(update_ms_max_);
    stats_pub_->publish(st);
  }

  std::string global_frame_, base_frame_;
  double depth_scale_ = 0.001, transform_tolerance_ = 0.5;
  bool camera_from_tf_ = false;
  Eigen::Isometry3d base_T_camera_;
  costmap_2d::LayersParams params_;
  std::optional<costmap_2d::CostmapLayers> layers_;
  std::optional<costmap_2d::PinholeIntrinsics> intrinsics_;
  tf_buffer::TransformBuffer tf_;
  bool changed_ = false, published_once_ = false;
  std::size_t frames_used_ = 0;
  double update_ms_last_ = 0, update_ms_total_ = 0, update_ms_max_ = 0;  // [ms] wall time per depth frame
  double depth_timeout_ = 0;
  double last_frame_ = runtime::node_clock::now_s();  // [s] node time
  std::map<std::string, std::size_t> dropped_;
  runtime::ThrottledLog throttled_{std::chrono::seconds(5)};
  nav_msgs::msg::OccupancyGrid message_;
  mutable std::mutex snapshot_mutex_;
  std::shared_ptr<const Costmap> snapshot_;
  std::shared_ptr<runtime::Subscription<nav_msgs::msg::OccupancyGrid>> map_sub_;
  std::shared_ptr<runtime::Subscription<sensor_msgs::msg::CameraInfo>> info_sub_;
  std::shared_ptr<runtime::Subscription<sensor_msgs::msg::Image>> depth_sub_;
  std::shared_ptr<runtime::Subscription<tf2_msgs::msg::TFMessage>> tf_sub_, tf_static_sub_;
  std::shared_ptr<runtime::Subscription<nav_msgs::msg::Odometry>> odom_sub_;
  std::shared_ptr<runtime::Publisher<nav_msgs::msg::OccupancyGrid>> costmap_pub_;
  std::shared_ptr<runtime::Publisher<alphanav_msgs::msg::CostmapStats>> stats_pub_;
  std::unique_ptr<runtime::Timer> publish_timer_;
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::CostmapBuilder, "costmap_builder")
