// depth_player: replays a folder of 16-bit PNG depth frames (sorted by name)
// with a camera_info YAML, as realsense-ros publishes a live camera: 16UC1
// sensor_msgs/Image on `depth_topic` and sensor_msgs/CameraInfo beside it,
// frame camera_depth_optical_frame. Optionally publishes a fixed robot pose
// on /tf (map → odom → base_link) so a costmap can be built from the frames.
#include <geometry_msgs/msg/TransformStamped.h>
#include <sensor_msgs/msg/CameraInfo.h>
#include <sensor_msgs/msg/Image.h>
#include <tf2_msgs/msg/TFMessage.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "alphanav/map_io/map_io.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/errors.hpp"

namespace alphanav::components {

namespace fs = std::filesystem;

class DepthPlayer : public runtime::Node {
 public:
  explicit DepthPlayer(runtime::NodeOptions options) : Node(std::move(options)) {
    const auto folder = declare_parameter<std::string>("folder", "", {"folder of 16-bit PNG depth frames"});
    auto info_yaml = declare_parameter<std::string>("camera_info_yaml", "",
                                                    {"ROS camera_info YAML (default: folder/camera_info.yaml)"});
    const double rate = declare_parameter("rate", 15.0, {"frames per second [Hz]", 0.01, 200.0, {}});
    loop_ = declare_parameter("loop", true, {"start over after the last frame (else: shut down)"});
    frame_id_ = declare_parameter<std::string>("frame_id", "camera_depth_optical_frame");
    const auto depth_topic = declare_parameter<std::string>("depth_topic", "/camera/camera/depth/image_rect_raw");
    const auto info_topic = declare_parameter<std::string>("camera_info_topic", "/camera/camera/depth/camera_info");
    const auto qos = declare_parameter<std::string>(
        "qos", "realsense_default",
        {"as realsense-ros under Fast DDS, or sensor_data", {}, {}, {"realsense_default", "sensor_data"}});
    publish_tf_ = declare_parameter("publish_tf", false, {"publish robot_pose on /tf (map -> odom -> base_link)"});
    pose_ = declare_parameter<std::vector<double>>("robot_pose", {0.0, 0.0, 0.0}, {"x [m], y [m], yaw [rad] in map"});
    if (pose_.size() != 3) throw runtime::ParameterError("node " + fqn() + ": robot_pose needs 3 numbers (x, y, yaw)");
    if (folder.empty()) throw runtime::ParameterError("node " + fqn() + ": parameter 'folder' is required");
    if (!fs::is_directory(folder))
      throw runtime::ConfigError("node " + fqn() + ": parameter 'folder': " + folder + " is not a directory");
    if (info_yaml.empty()) info_yaml = (fs::path(folder) / "camera_info.yaml").string();
    try {
      calibration_ = map_io::load_camera_info_yaml(info_yaml);
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(folder))
        if (e.is_regular_file() && e.path().extension() == ".png") files.push_back(e.path());
      std::sort(files.begin(), files.end());
      if (files.empty()) throw map_io::MapFileError(folder + ": no .png frames");
      for (const auto& f : files) {
        auto img = map_io::read_png16(f.string());
        if (img.width != calibration_.width || img.height != calibration_.height)
          throw map_io::MapFileError(f.string() + ": " + std::to_string(img.width) + " x " +
                                     std::to_string(img.height) + " does not match " + info_yaml + " (" +
                                     std::to_string(calibration_.width) + " x " + std::to_string(calibration_.height) +
                                     ")");
        frames_.push_back(std::move(img));
      }
    } catch (const map_io::MapFileError& e) {
      throw runtime::ConfigError("node " + fqn() + ": " + e.what());
    }
    const runtime::QoS q = qos == "sensor_data" ? runtime::QoS::sensor_data() : runtime::QoS::realsense_default();
    depth_pub_ = create_publisher<sensor_msgs::msg::Image>(depth_topic, q);
    info_pub_ = create_publisher<sensor_msgs::msg::CameraInfo>(info_topic, q);
    if (publish_tf_) tf_pub_ = create_publisher<tf2_msgs::msg::TFMessage>("/tf", runtime::QoS::default_profile());
    timer_ = create_timer(std::chrono::duration<double>(1.0 / rate), [this] { tick(); });
    logger().info("playing " + std::to_string(frames_.size()) + " frame(s) from " + folder + " at " +
                  std::to_string(rate) + " Hz on " + depth_pub_->topic());
  }

 private:
  void tick() {
    if (next_ == frames_.size()) {
      if (!loop_) {
        timer_->cancel();
        runtime::request_shutdown("depth_player played every frame");
        return;
      }
      next_ = 0;
    }
    const auto& f = frames_[next_++];
    const auto stamp = ros_conversions::now();
    if (publish_tf_) publish_pose(stamp);
    sensor_msgs::msg::CameraInfo ci;
    ci.header().stamp(stamp);
    ci.header().frame_id(frame_id_);
    ci.width(static_cast<std::uint32_t>(calibration_.width));
    ci.height(static_cast<std::uint32_t>(calibration_.height));
    ci.distortion_model(calibration_.distortion_model);
    ci.d(calibration_.d);
    std::copy(calibration_.k.begin(), calibration_.k.end(), ci.k().begin());
    std::copy(calibration_.r.begin(), calibration_.r.end(), ci.r().begin());
    std::copy(calibration_.p.begin(), calibration_.p.end(), ci.p().begin());
    sensor_msgs::msg::Image im;
    im.header() = ci.header();
    im.width(ci.width());
    im.height(ci.height());
    im.encoding("16UC1");
    im.is_bigendian(0);
    im.step(ci.width() * 2);
    std::vector<std::uint8_t> bytes(f.pixels.size() * 2);
    std::memcpy(bytes.data(), f.pixels.data(), bytes.size());  // little-endian hosts (x86-64, arm64)
    im.data(std::move(bytes));
    info_pub_->publish(ci);
    depth_pub_->publish(im);
  }

  void publish_pose(const builtin_interfaces::msg::Time& stamp) {
    tf_pub_->publish(ros_conversions::planar_pose_tf(stamp, pose_[0], pose_[1], pose_[2]));
  }

  map_io::CameraCalibration calibration_;
  std::vector<map_io::Depth16Image> frames_;
  std::size_t next_ = 0;
  bool loop_ = true, publish_tf_ = false;
  std::vector<double> pose_;
  std::string frame_id_;
  std::shared_ptr<runtime::Publisher<sensor_msgs::msg::Image>> depth_pub_;
  std::shared_ptr<runtime::Publisher<sensor_msgs::msg::CameraInfo>> info_pub_;
  std::shared_ptr<runtime::Publisher<tf2_msgs::msg::TFMessage>> tf_pub_;
  std::unique_ptr<runtime::Timer> timer_;
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::DepthPlayer, "depth_player")
