// depth_player: replays a folder of 16-bit PNG depth frames (sorted by name)
// with a camera_info YAML, as realsense-ros publishes a live camera: 16UC1
// sensor_msgs/Image on `depth_topic` and sensor_msgs/CameraInfo beside it,
// frame camera_depth_optical_frame. Optionally publishes a fixed robot pose
// on /tf (map → odom → base_link) so a costmap can be built from the frames.
#include <geometry_msgs/msg/TransformStamped.h>
#include <sensor_msgs/msg/CameraInfo.h>
#include <sensor_msgs/msg/CompressedImage.h>
#include <sensor_msgs/msg/Image.h>
#include <tf2_msgs/msg/TFMessage.h>

#include <algorithm>
#include <filesystem>

#include "alphanav/depth_filters/compressed_depth.hpp"
#include "alphanav/map_io/map_io.hpp"
#include "alphanav/ros_conversions/camera_messages.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/errors.hpp"

namespace alphanav::components {

namespace fs = std::filesystem;

namespace {

struct DepthPlayerParams {
  std::string folder;            ///< folder of 16-bit PNG depth frames [mm] (required)
  std::string camera_info_yaml;  ///< ROS camera_info YAML (empty: folder/camera_info.yaml)
  double rate = 15.0;            ///< [Hz] frames per second
  bool loop = true;              ///< start over after the last frame (else: shut down)
  std::string frame_id = ros_conversions::kDepthOpticalFrame;
  std::string depth_topic = "/camera/camera/depth/image_rect_raw";
  std::string camera_info_topic = "/camera/camera/depth/camera_info";
  std::string depth_qos = "realsense_default";  ///< QoS of both publishers (runtime::QoS::from_name)
  std::string depth_transport =
      "raw";                ///< raw (Image on depth_topic) or compressedDepth (on <depth_topic>/compressedDepth)
  bool publish_tf = false;  ///< publish robot_pose on /tf (map -> odom -> base_link)
  std::vector<double> robot_pose = {0.0, 0.0, 0.0};  ///< x [m], y [m], yaw [rad] in map
};

DepthPlayerParams declare_depth_player_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  DepthPlayerParams out;
  out.folder = p.declare("folder", out.folder, describe("folder of 16-bit PNG depth frames").input_file());
  out.camera_info_yaml = p.declare("camera_info_yaml", out.camera_info_yaml,
                                   describe("ROS camera_info YAML (default: folder/camera_info.yaml)").input_file());
  out.rate = p.declare("rate", out.rate, describe("frames per second [Hz]").range(0.01, 200.0));
  out.loop = p.declare("loop", out.loop, describe("start over after the last frame (else: shut down)"));
  out.frame_id = p.declare("frame_id", out.frame_id, describe("frame of the images and camera_info"));
  out.depth_topic = p.declare("depth_topic", out.depth_topic, describe("sensor_msgs/Image, 16UC1 [mm]"));
  out.camera_info_topic = p.declare("camera_info_topic", out.camera_info_topic, describe("sensor_msgs/CameraInfo"));
  // The costmap builder's name for the same thing (it subscribes what this publishes).
  p.renamed("qos", "depth_qos");
  out.depth_qos = p.declare(
      "depth_qos", out.depth_qos,
      describe("as realsense-ros under Fast DDS, or sensor_data").choices({"realsense_default", "sensor_data"}));
  out.depth_transport = p.declare<std::string>(
      "depth_transport", out.depth_transport,
      describe("raw: sensor_msgs/Image on depth_topic; compressedDepth: sensor_msgs/CompressedImage on "
               "<depth_topic>/compressedDepth, as image_transport's compressed_depth")
          .choices({"raw", "compressedDepth"}));
  out.publish_tf =
      p.declare("publish_tf", out.publish_tf, describe("publish robot_pose on /tf (map -> odom -> base_link)"));
  out.robot_pose = p.declare("robot_pose", out.robot_pose, describe("x [m], y [m], yaw [rad] in map").array_length(3));
  if (out.folder.empty()) throw p.invalid("folder", "is required");
  return out;
}

}  // namespace

class DepthPlayer : public runtime::Node {
 public:
  explicit DepthPlayer(runtime::NodeOptions options)
      : Node(std::move(options)), params_(declare_depth_player_params(parameters().scope())) {
    const std::string& folder = params_.folder;
    if (!fs::is_directory(folder))
      throw runtime::ConfigError("node " + fqn() + ": parameter 'folder': " + folder + " is not a directory");
    const std::string info_yaml =
        params_.camera_info_yaml.empty() ? (fs::path(folder) / "camera_info.yaml").string() : params_.camera_info_yaml;
    try {
      calibration_ = map_io::load_camera_info_yaml(info_yaml);
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(folder))
        if (e.is_regular_file() && e.path().extension() == ".png") files.push_back(e.path());
      std::sort(files.begin(), files.end());
      if (files.empty()) throw map_io::MapFileError(folder + ": no .png frames");
      for (const auto& f : files) {
        auto img = map_io::read_png16(f.string());
        // An 8-bit PNG is a picture, not depth: played as millimetres it would put every
        // obstacle within 0.255 m of the camera.
        if (img.file_bit_depth != 16)
          throw map_io::MapFileError(f.string() + ": a " + std::to_string(img.file_bit_depth) +
                                     "-bit PNG; depth frames are 16-bit greyscale in sensor units (mm)");
        if (img.width != calibration_.width || img.height != calibration_.height)
          throw map_io::MapFileError(f.string() + ": " + std::to_string(img.width) + " x " +
                                     std::to_string(img.height) + " does not match " + info_yaml + " (" +
                                     std::to_string(calibration_.width) + " x " + std::to_string(calibration_.height) +
                                     ")");
        frames_.push_back(std::move(img));
      }
      // A calibration the messages cannot carry fails here, not on the first frame.
      ros_conversions::to_camera_info({}, calibration_);
    } catch (const map_io::MapFileError& e) {
      throw runtime::ConfigError("node " + fqn() + ": " + e.what());
    } catch (const ros_conversions::ConversionError& e) {
      throw runtime::ConfigError("node " + fqn() + ": " + info_yaml + ": " + e.what());
    }
    const runtime::QoS qos = runtime::QoS::from_name(params_.depth_qos, "node " + fqn() + ": parameter 'depth_qos'");
    if (params_.depth_transport == "compressedDepth")
      compressed_pub_ =
          create_publisher<sensor_msgs::msg::CompressedImage>(params_.depth_topic + "/compressedDepth", qos);
    else
      depth_pub_ = create_publisher<sensor_msgs::msg::Image>(params_.depth_topic, qos);
    info_pub_ = create_publisher<sensor_msgs::msg::CameraInfo>(params_.camera_info_topic, qos);
    if (params_.publish_tf)
      tf_pub_ = create_publisher<tf2_msgs::msg::TFMessage>("/tf", runtime::QoS::default_profile());
    timer_ = create_timer(std::chrono::duration<double>(1.0 / params_.rate), [this] { tick(); });
    logger().info("playing " + std::to_string(frames_.size()) + " frame(s) from " + folder + " at " +
                  std::to_string(params_.rate) + " Hz on " +
                  (depth_pub_ ? depth_pub_->topic() : compressed_pub_->topic()));
  }

 private:
  void tick() {
    if (next_ == frames_.size()) {
      if (!params_.loop) {
        timer_->cancel();
        runtime::request_shutdown("depth_player played every frame");
        return;
      }
      next_ = 0;
    }
    const auto& f = frames_[next_++];
    const auto stamp = ros_conversions::now();
    if (params_.publish_tf) {
      const auto& pose = params_.robot_pose;
      tf_pub_->publish(ros_conversions::planar_pose_tf(stamp, pose[0], pose[1], pose[2]));
    }
    const auto header = ros_conversions::make_header(stamp, params_.frame_id);
    const auto info = ros_conversions::to_camera_info(header, calibration_);
    info_pub_->publish(info);
    if (compressed_pub_) {
      sensor_msgs::msg::CompressedImage c;
      c.header(header);
      c.format(depth_filters::kCompressedDepthFormat);
      c.data(depth_filters::encode_compressed_depth(f.pixels.data(), static_cast<int>(info.width()),
                                                    static_cast<int>(info.height())));
      compressed_pub_->publish(c);
      return;
    }
    depth_pub_->publish(ros_conversions::to_depth_image_16uc1(header, info.width(), info.height(), f.pixels));
  }

  DepthPlayerParams params_;
  map_io::CameraCalibration calibration_;
  std::vector<map_io::Depth16Image> frames_;
  std::size_t next_ = 0;
  std::shared_ptr<runtime::Publisher<sensor_msgs::msg::Image>> depth_pub_;
  std::shared_ptr<runtime::Publisher<sensor_msgs::msg::CompressedImage>> compressed_pub_;
  std::shared_ptr<runtime::Publisher<sensor_msgs::msg::CameraInfo>> info_pub_;
  std::shared_ptr<runtime::Publisher<tf2_msgs::msg::TFMessage>> tf_pub_;
  std::unique_ptr<runtime::Timer> timer_;
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::DepthPlayer, "depth_player")
