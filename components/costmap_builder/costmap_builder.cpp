// costmap_builder: turns depth images into the costmap the planner uses.
// Layers: static (the latched `map`, optional), obstacles from depth, Nav2's
// inflation. Publishes `costmap` (nav_msgs/OccupancyGrid, latched, Nav2's
// value conversion, frame `global_frame`) and `costmap_raw` (nav2_msgs/Costmap,
// the raw costs) at `publish_frequency`; with always_send_full_costmap false,
// between whole maps the changed window on `costmap_updates` and
// `costmap_raw_updates`, as Nav2's Costmap2DPublisher.
//
// Inputs: depth as realsense-ros publishes it (16UC1 mm or 32FC1 m), raw or
// as image_transport's compressedDepth (depth_transport), with its
// camera_info, through librealsense's filters when enabled (16UC1); the robot pose from /tf (map → odom → base_link) or
// an Odometry topic; the camera mount from parameters or /tf_static. Parameters: costmap_builder_params.hpp. Frames
// that cannot be used are dropped with one rate-limited log line each and counted.
#include <alphanav_msgs/msg/CostmapStats.h>
#include <map_msgs/msg/OccupancyGridUpdate.h>
#include <nav2_msgs/msg/Costmap.h>
#include <nav2_msgs/msg/CostmapUpdate.h>
#include <nav_msgs/msg/OccupancyGrid.h>
#include <nav_msgs/msg/Odometry.h>
#include <sensor_msgs/msg/CameraInfo.h>
#include <sensor_msgs/msg/CompressedImage.h>
#include <sensor_msgs/msg/Image.h>
#include <tf2_msgs/msg/TFMessage.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>

#include "alphanav/costmap_2d/costmap_layers.hpp"
#include "alphanav/depth_filters/compressed_depth.hpp"
#include "alphanav/planner_core/snapshot_history.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/ros_conversions/costmap_messages.hpp"
#include "alphanav/ros_conversions/message_checks.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/tf_buffer/transform_buffer.hpp"
#include "costmap_builder_params.hpp"
#include "depth_messages.hpp"
#include "pose_history.hpp"
#include "shared/tf_intake.hpp"

namespace alphanav::components {

using planner_core::Costmap;

class CostmapBuilder : public runtime::Node {
 public:
  explicit CostmapBuilder(runtime::NodeOptions options) : Node(std::move(options)) {
    const CostmapBuilderParams p = declare_costmap_builder_params(parameters().scope());
    global_frame_ = p.global_frame;
    base_frame_ = p.robot_base_frame;
    depth_scale_ = p.depth_scale;
    filters_ = depth_filters::FilterChain(p.filters);
    max_camera_motion_ = p.max_camera_motion;
    camera_from_tf_ = p.camera_from_tf;
    base_T_camera_ = optical_in_base(p.camera_mount);  // the simulator's mount helper too
    transform_tolerance_ = p.transform_tolerance;
    depth_timeout_ = p.depth_timeout;
    params_ = p.layers;
    const auto depth_qos = runtime::QoS::from_name(p.depth_qos, "node " + fqn() + ": parameter 'depth_qos'");

    if (!p.use_static_map) {
      const Costmap blank(static_cast<int>(std::lround(p.width / p.resolution)),
                          static_cast<int>(std::lround(p.height / p.resolution)), p.resolution, p.origin_x, p.origin_y,
                          params_.track_unknown_space ? planner_core::cost::kUnknown : 0);
      layers_.emplace(blank, params_);
    } else {
      map_sub_ = create_subscription<nav_msgs::msg::OccupancyGrid>(
          p.map_topic, runtime::QoS::latched(), [this](const nav_msgs::msg::OccupancyGrid& m) { on_map(m); });
    }
    costmap_pub_ = create_publisher<nav_msgs::msg::OccupancyGrid>(p.costmap_topic, runtime::QoS::latched());
    raw_pub_ = create_publisher<nav2_msgs::msg::Costmap>(p.costmap_topic + "_raw", runtime::QoS::latched());
    always_full_ = p.always_send_full_costmap;
    if (!always_full_) {
      updates_pub_ =
          create_publisher<map_msgs::msg::OccupancyGridUpdate>(p.costmap_topic + "_updates", runtime::QoS::latched());
      raw_updates_pub_ =
          create_publisher<nav2_msgs::msg::CostmapUpdate>(p.costmap_topic + "_raw_updates", runtime::QoS::latched());
    }
    stats_pub_ =
        create_publisher<alphanav_msgs::msg::CostmapStats>(p.costmap_topic + "/stats", runtime::QoS::default_profile());
    info_sub_ = create_subscription<sensor_msgs::msg::CameraInfo>(
        p.camera_info_topic, depth_qos,
        [this](const sensor_msgs::msg::CameraInfo& c, const runtime::MessageInfo& i) { on_camera_info(c, i); });
    if (p.depth_transport == "compressedDepth")
      compressed_sub_ = create_subscription<sensor_msgs::msg::CompressedImage>(
          p.depth_topic + "/compressedDepth", depth_qos,
          [this](const sensor_msgs::msg::CompressedImage& c) { on_compressed_depth(c); });
    else
      depth_sub_ = create_subscription<sensor_msgs::msg::Image>(
          p.depth_topic, depth_qos, [this](const sensor_msgs::msg::Image& im) { on_depth(im); });
    tf_sub_ = create_subscription<tf2_msgs::msg::TFMessage>(
        "/tf", runtime::QoS::default_profile(),
        [this](const tf2_msgs::msg::TFMessage& m, const runtime::MessageInfo& i) { on_tf(m, i); });
    tf_static_sub_ = create_subscription<tf2_msgs::msg::TFMessage>(
        "/tf_static", runtime::QoS::latched(),
        [this](const tf2_msgs::msg::TFMessage& m, const runtime::MessageInfo& i) {
          tf_intake_.add(tf_static_sub_->topic(), m, i, true);
        });
    if (p.pose_source == "odom")
      odom_sub_ = create_subscription<nav_msgs::msg::Odometry>(
          p.odom_topic, runtime::QoS::default_profile(),
          [this](const nav_msgs::msg::Odometry& o, const runtime::MessageInfo& i) { on_odom(o, i); });
    publish_timer_ = create_timer(std::chrono::duration<double>(1.0 / p.publish_frequency), [this] { publish(); });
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
      full_due_ = true;  // a new static map: its geometry may have changed
    } catch (const ros_conversions::ConversionError& e) {
      logger().error(std::string("ignoring the map: ") + e.what());
    }
  }

  // A camera_info that cannot be used is dropped; the last good one stays.
  void on_camera_info(const sensor_msgs::msg::CameraInfo& c, const runtime::MessageInfo& info) {
    costmap_2d::PinholeIntrinsics k;
    if (const std::string problem = intrinsics_from(c, k); !problem.empty())
      return warn_dropped(info_sub_->topic(), info, "camera_info " + problem);
    intrinsics_ = k;
  }

  void on_tf(const tf2_msgs::msg::TFMessage& m, const runtime::MessageInfo& info) {
    tf_intake_.add(tf_sub_->topic(), m, info, false);
    for (const auto& t : m.transforms())
      if (strip_slash(t.child_frame_id()) == strip_slash(base_frame_))
        record_pose(ros_conversions::to_seconds(t.header().stamp()));
  }

  // The robot's pose at `stamp`, the stamp of a new transform of the robot base, into the history.
  void record_pose(double stamp) {
    try {
      const Eigen::Isometry3d map_T_base = tf_.lookup(global_frame_, base_frame_, stamp, transform_tolerance_);
      if (map_T_base.matrix().allFinite()) poses_.add(stamp, map_T_base);
    } catch (const tf_buffer::TransformError&) {
      // Not connected yet (or a stale link): on_depth reports it for the frames it costs.
    }
  }

  static std::string strip_slash(const std::string& frame) {
    return !frame.empty() && frame[0] == '/' ? frame.substr(1) : frame;
  }

  // map_T_base at the image's `stamp`: from the pose history (the pose when the
  // frame was taken, however late it arrived); while the history is empty, the
  // transform buffer's newest (which also names what is missing).
  Eigen::Isometry3d pose_at(double stamp) const {
    Eigen::Isometry3d map_T_base;
    switch (poses_.at(stamp, transform_tolerance_, map_T_base)) {
      case PoseHistory::Lookup::kOk:
        return map_T_base;
      case PoseHistory::Lookup::kEmpty:
        return tf_.lookup(global_frame_, base_frame_, stamp, transform_tolerance_);
      case PoseHistory::Lookup::kTooOld:
        throw tf_buffer::TransformError("the frame's stamp " + std::to_string(stamp) +
                                        " s is older than the pose history (oldest " + std::to_string(poses_.oldest()) +
                                        " s)");
      case PoseHistory::Lookup::kTooNew:
        break;
    }
    throw tf_buffer::TransformError("the newest robot pose is " + std::to_string(stamp - poses_.newest()) +
                                    " s old at the frame's stamp (transform_tolerance " +
                                    std::to_string(transform_tolerance_) + " s)");
  }

  void on_odom(const nav_msgs::msg::Odometry& o, const runtime::MessageInfo& info) {
    if (const std::string bad = ros_conversions::non_finite_field(o); !bad.empty())
      return warn_dropped(odom_sub_->topic(), info, bad + " is not finite");
    const auto& p = o.pose().pose();
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translate(Eigen::Vector3d(p.position().x(), p.position().y(), p.position().z()));
    t.rotate(Eigen::Quaterniond(p.orientation().w(), p.orientation().x(), p.orientation().y(), p.orientation().z())
                 .normalized());
    const std::string child = o.child_frame_id().empty() ? base_frame_ : o.child_frame_id();
    tf_.set(o.header().frame_id(), child, t, ros_conversions::to_seconds(o.header().stamp()), false);
    if (strip_slash(child) == strip_slash(base_frame_)) record_pose(ros_conversions::to_seconds(o.header().stamp()));
  }

  void on_depth(const sensor_msgs::msg::Image& im) {
    if (!layers_) return drop("no_map", "no static map received yet on the map topic");
    if (!intrinsics_) return drop("no_camera_info", "no camera_info received yet");
    costmap_2d::DepthImage d;
    if (const std::string problem = depth_view_of(im, depth_scale_, d); !problem.empty())
      return drop("encoding", problem);
    use_depth(d, im.data().size(), im.header());
  }

  // image_transport's compressedDepth: decoded (a 16UC1 PNG) into a buffer kept for the next frame too.
  void on_compressed_depth(const sensor_msgs::msg::CompressedImage& c) {
    if (!layers_) return drop("no_map", "no static map received yet on the map topic");
    if (!intrinsics_) return drop("no_camera_info", "no camera_info received yet");
    try {
      decoded_ = depth_filters::decode_compressed_depth(c.format(), c.data().data(), c.data().size());
    } catch (const depth_filters::CompressedDepthError& e) {
      return drop("compressed", e.what());
    }
    costmap_2d::DepthImage d = costmap_2d::depth_view(decoded_.data, decoded_.width, decoded_.height);
    d.depth_scale = depth_scale_;
    use_depth(d, decoded_.data.size() * 2, c.header());
  }

  // One frame, raw or decoded: checked, filtered (16UC1), then into the layers at its pose.
  void use_depth(costmap_2d::DepthImage d, std::size_t data_size, const std_msgs::msg::Header& header) {
    const std::string bad = costmap_2d::validate_depth(d, data_size, *intrinsics_);
    if (!bad.empty()) return drop("malformed", bad);
    const double stamp = ros_conversions::to_seconds(header.stamp());
    Eigen::Isometry3d map_T_base, base_T_cam = base_T_camera_;
    try {
      map_T_base = pose_at(stamp);
      if (camera_from_tf_) base_T_cam = tf_.lookup(base_frame_, header.frame_id(), stamp, transform_tolerance_);
    } catch (const tf_buffer::TransformError& e) {
      return drop("pose", e.what());
    }
    if (!map_T_base.matrix().allFinite()) return drop("pose", "the robot pose is not finite");
    const Eigen::Isometry3d map_T_cam = map_T_base * base_T_cam;
    costmap_2d::PinholeIntrinsics k = *intrinsics_;
    if (filters_.params().any()) {
      if (d.encoding != costmap_2d::DepthEncoding::k16UC1 || d.big_endian) {
        throttled_.log(logger(), runtime::LogLevel::Warn, "filters",
                       "the depth filters take 16UC1 little endian: this frame goes in unfiltered");
      } else {
        // The temporal filter holds for a still camera (librealsense's premise): frames taken
        // after the camera moved start it over, so no pixel blends two points of the world.
        if (last_camera_ && camera_motion(*last_camera_, map_T_cam) > max_camera_motion_) filters_.reset();
        last_camera_ = map_T_cam;
        filtered_ = filters_.apply(d.data, d.width, d.height, d.step, k);
        k = filtered_.k;
        d = costmap_2d::depth_view(filtered_.data, filtered_.width, filtered_.height);
        d.depth_scale = depth_scale_;
      }
    }
    const auto t0 = std::chrono::steady_clock::now();
    const auto box = layers_->add_depth(d, k, map_T_cam, map_T_base.translation().head<2>());
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    update_ms_last_ = ms;
    update_ms_total_ += ms;
    update_ms_max_ = std::max(update_ms_max_, ms);
    ++frames_used_;
    last_frame_ = runtime::node_clock::now_s();
    if (!box.empty()) {
      changed_ = true;
      pending_ = planner_core::box_union(pending_, box);
    }
  }

  // [m] how far the camera went between two poses: its translation plus its rotation over a 1 m lever.
  static double camera_motion(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    const Eigen::Isometry3d d = a.inverse() * b;
    return d.translation().norm() + Eigen::AngleAxisd(d.rotation()).angle();
  }

  void publish() {
    if (!layers_) return;
    if (depth_timeout_ > 0 && runtime::node_clock::now_s() - last_frame_ > depth_timeout_) {
      // A costmap without fresh depth must not look fresh: let it go stale.
      throttled_.log(logger(), runtime::LogLevel::Warn, "depth_timeout",
                     "no usable depth frame for " + std::to_string(depth_timeout_) + " s: costmap not refreshed");
      return;
    }
    const auto stamp = ros_conversions::now();
    std::shared_ptr<const Costmap> snap;
    if (changed_ || !published_once_) {
      snap = layers_->snapshot();
      std::lock_guard<std::mutex> lock(snapshot_mutex_);
      snapshot_ = snap;
    } else {
      std::lock_guard<std::mutex> lock(snapshot_mutex_);
      snap = snapshot_;
    }
    // A reader that joined since the last publish needs the whole map (an
    // update patches what it never got).
    // Counted as DDS' total matches: one reader replacing another between two publishes counts too.
    const std::size_t readers = costmap_pub_->matched_total() + raw_pub_->matched_total();
    const bool full = always_full_ || !published_once_ || full_due_ || readers > full_readers_ ||
                      (pending_.empty() && last_window_.empty());
    full_readers_ = readers;
    if (full) {
      if (changed_ || !published_once_ || grid_stale_)
        message_ = ros_conversions::to_occupancy_grid(*snap, global_frame_, stamp);
      grid_stale_ = false;
      message_.header().stamp(stamp);  // unchanged costs, fresh stamp: not stale
      costmap_pub_->publish(message_);
      raw_pub_->publish(ros_conversions::to_costmap_raw(*snap, global_frame_, stamp));
      full_due_ = false;
      last_window_ = {};
    } else {
      // The window that changed, or (nothing changed) the last one again,
      // fresh-stamped: its readers' costmap does not go stale.
      if (!pending_.empty()) last_window_ = pending_;
      updates_pub_->publish(ros_conversions::to_occupancy_grid_update(*snap, last_window_, global_frame_, stamp));
      raw_updates_pub_->publish(ros_conversions::to_costmap_update(*snap, last_window_, global_frame_, stamp));
      message_.header().stamp(stamp);         // the header the stats carry
      grid_stale_ = grid_stale_ || changed_;  // the next whole map is made anew
    }
    pending_ = {};
    changed_ = false;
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
  depth_filters::FilterChain filters_{{}};
  double max_camera_motion_ = 0.01;               // [m] temporal_filter.max_camera_motion
  std::optional<Eigen::Isometry3d> last_camera_;  // the last filtered frame's camera pose
  depth_filters::FilteredDepth filtered_;         // the last filtered frame (reused)
  depth_filters::DecodedDepth decoded_;           // the last decoded compressedDepth frame (reused)
  tf_buffer::TransformBuffer tf_;
  TfIntake tf_intake_{*this, tf_};
  PoseHistory poses_;  // map_T_base by stamp: each frame is projected with the pose it was taken at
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
  std::shared_ptr<runtime::Subscription<sensor_msgs::msg::CompressedImage>> compressed_sub_;
  std::shared_ptr<runtime::Subscription<tf2_msgs::msg::TFMessage>> tf_sub_, tf_static_sub_;
  std::shared_ptr<runtime::Subscription<nav_msgs::msg::Odometry>> odom_sub_;
  std::shared_ptr<runtime::Publisher<nav_msgs::msg::OccupancyGrid>> costmap_pub_;
  std::shared_ptr<runtime::Publisher<nav2_msgs::msg::Costmap>> raw_pub_;
  std::shared_ptr<runtime::Publisher<map_msgs::msg::OccupancyGridUpdate>> updates_pub_;
  std::shared_ptr<runtime::Publisher<nav2_msgs::msg::CostmapUpdate>> raw_updates_pub_;
  bool always_full_ = true, full_due_ = false, grid_stale_ = false;
  planner_core::CellBox pending_;      // changed since the last publish
  planner_core::CellBox last_window_;  // the last update's window (empty after a whole map)
  std::size_t full_readers_ = 0;       // readers of the whole map ever matched, at the last publish
  std::shared_ptr<runtime::Publisher<alphanav_msgs::msg::CostmapStats>> stats_pub_;
  std::unique_ptr<runtime::Timer> publish_timer_;
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::CostmapBuilder, "costmap_builder")
