#include "alphanav/ros_conversions/camera_messages.hpp"

#include <algorithm>

#include "alphanav/ros_conversions/conversions.hpp"

namespace alphanav::ros_conversions {

std_msgs::msg::Header make_header(const builtin_interfaces::msg::Time& stamp, const std::string& frame_id) {
  std_msgs::msg::Header h;
  h.stamp(stamp);
  h.frame_id(frame_id);
  return h;
}

map_io::CameraCalibration pinhole_calibration(int width, int height, double fx, double fy, double cx, double cy) {
  map_io::CameraCalibration c;
  c.width = width;
  c.height = height;
  c.distortion_model = "plumb_bob";
  c.d = {0, 0, 0, 0, 0};
  c.k = {fx, 0, cx, 0, fy, cy, 0, 0, 1};
  c.r = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  c.p = {fx, 0, cx, 0, 0, fy, cy, 0, 0, 0, 1, 0};
  return c;
}

sensor_msgs::msg::CameraInfo to_camera_info(const std_msgs::msg::Header& header,
                                            const map_io::CameraCalibration& calibration) {
  auto check = [](const char* field, const std::vector<double>& v, std::size_t n) {
    if (v.size() != n)
      throw ConversionError(std::string("camera calibration: ") + field + " has " + std::to_string(v.size()) +
                            " elements, needs " + std::to_string(n));
  };
  check("k", calibration.k, 9);
  check("r", calibration.r, 9);
  check("p", calibration.p, 12);
  if (calibration.width <= 0 || calibration.height <= 0)
    throw ConversionError("camera calibration: size " + std::to_string(calibration.width) + " x " +
                          std::to_string(calibration.height) + " is not positive");
  sensor_msgs::msg::CameraInfo ci;
  ci.header(header);
  ci.width(static_cast<std::uint32_t>(calibration.width));
  ci.height(static_cast<std::uint32_t>(calibration.height));
  ci.distortion_model(calibration.distortion_model);
  ci.d(calibration.d);
  std::copy(calibration.k.begin(), calibration.k.end(), ci.k().begin());
  std::copy(calibration.r.begin(), calibration.r.end(), ci.r().begin());
  std::copy(calibration.p.begin(), calibration.p.end(), ci.p().begin());
  return ci;
}

sensor_msgs::msg::Image to_depth_image_16uc1(const std_msgs::msg::Header& header, std::uint32_t width,
                                             std::uint32_t height, const std::vector<std::uint16_t>& depth_mm) {
  if (depth_mm.size() != std::size_t{width} * height)
    throw ConversionError("depth image: " + std::to_string(depth_mm.size()) + " values for " + std::to_string(width) +
                          " x " + std::to_string(height) + " pixels");
  sensor_msgs::msg::Image im;
  im.header(header);
  im.width(width);
  im.height(height);
  im.encoding("16UC1");
  im.is_bigendian(0);
  im.step(width * 2);
  std::vector<std::uint8_t> bytes(depth_mm.size() * 2);
  for (std::size_t i = 0; i < depth_mm.size(); ++i) {
    bytes[2 * i] = static_cast<std::uint8_t>(depth_mm[i] & 0xFF);
    bytes[2 * i + 1] = static_cast<std::uint8_t>(depth_mm[i] >> 8);
  }
  im.data(std::move(bytes));
  return im;
}

}  // namespace alphanav::ros_conversions
