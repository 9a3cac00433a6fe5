// The depth camera's messages, built once for every publisher of them (the
// simulated D435, the depth player): sensor_msgs/CameraInfo and a 16UC1
// sensor_msgs/Image exactly as realsense-ros publishes its depth stream.
#pragma once

#include <builtin_interfaces/msg/Time.h>
#include <sensor_msgs/msg/CameraInfo.h>
#include <sensor_msgs/msg/Image.h>
#include <std_msgs/msg/Header.h>

#include <cstdint>
#include <string>
#include <vector>

#include "alphanav/map_io/map_io.hpp"

namespace alphanav::ros_conversions {

/// The frame realsense-ros stamps the depth image and its camera_info with
/// (REP-103 optical frame: x right, y down, z forward).
inline const std::string kDepthOpticalFrame = "camera_depth_optical_frame";

std_msgs::msg::Header make_header(const builtin_interfaces::msg::Time& stamp, const std::string& frame_id);

/// An ideal pinhole (focal lengths and principal point [px], size [px]) as
/// realsense-ros describes its rectified depth stream: plumb_bob with five zero
/// coefficients, R = I, P = [K | 0].
map_io::CameraCalibration pinhole_calibration(int width, int height, double fx, double fy, double cx, double cy);

/// The CameraInfo of `calibration`. Throws ConversionError naming the field if
/// k, r or p do not have 9, 9 and 12 elements, or the size is not positive.
sensor_msgs::msg::CameraInfo to_camera_info(const std_msgs::msg::Header& header,
                                            const map_io::CameraCalibration& calibration);

/// A 16UC1 depth image: `depth_mm` row-major from the top row [mm, 0: no
/// data], written little-endian (is_bigendian 0) whatever the host, step
/// 2 × width. Throws ConversionError if depth_mm does not hold width × height values.
sensor_msgs::msg::Image to_depth_image_16uc1(const std_msgs::msg::Header& header, std::uint32_t width,
                                             std::uint32_t height, const std::vector<std::uint16_t>& depth_mm);

}  // namespace alphanav::ros_conversions
