// sensor_msgs → costmap_2d: what costmap_builder takes from a camera_info and
// a depth image, with the checks it runs on a peer's message. Apart from the
// node so that fuzz/fuzz_messages runs the very same code on hostile bytes.
#pragma once

#include <sensor_msgs/msg/CameraInfo.h>
#include <sensor_msgs/msg/Image.h>

#include <algorithm>
#include <cstdint>
#include <string>

#include "alphanav/costmap_2d/camera_model.hpp"
#include "alphanav/costmap_2d/depth_image.hpp"
#include "alphanav/ros_conversions/message_checks.hpp"

namespace alphanav::components {

/// The pinhole intrinsics of `c` (K's fx, fy, cx, cy [px], size [px]) into
/// `out`; "" or why they are unusable (a non-finite field, a bad size or focal length).
inline std::string intrinsics_from(const sensor_msgs::msg::CameraInfo& c, costmap_2d::PinholeIntrinsics& out) {
  if (const std::string bad = ros_conversions::non_finite_field(c); !bad.empty()) return bad + " is not finite";
  const costmap_2d::PinholeIntrinsics k{static_cast<int>(std::min<std::uint32_t>(c.width(), INT32_MAX)),
                                        static_cast<int>(std::min<std::uint32_t>(c.height(), INT32_MAX)),
                                        c.k()[0],
                                        c.k()[4],
                                        c.k()[2],
                                        c.k()[5]};
  if (std::string problem = costmap_2d::intrinsics_problem(k); !problem.empty()) return problem;
  out = k;
  return "";
}

/// A view of `im`'s pixels (16UC1 or mono16: `depth_scale` [m] per unit;
/// 32FC1: metres) into `out`, not yet checked against the camera (validate_depth
/// does that); "" or why it cannot be one (the encoding).
inline std::string depth_view_of(const sensor_msgs::msg::Image& im, double depth_scale, costmap_2d::DepthImage& out) {
  costmap_2d::DepthImage d;
  d.width = static_cast<int>(std::min<std::uint32_t>(im.width(), INT32_MAX));
  d.height = static_cast<int>(std::min<std::uint32_t>(im.height(), INT32_MAX));
  d.step = im.step();
  d.data = im.data().data();
  d.big_endian = im.is_bigendian() != 0;
  d.depth_scale = depth_scale;
  if (im.encoding() == "16UC1" || im.encoding() == "mono16")
    d.encoding = costmap_2d::DepthEncoding::k16UC1;
  else if (im.encoding() == "32FC1")
    d.encoding = costmap_2d::DepthEncoding::k32FC1;
  else
    return "encoding '" + im.encoding() + "' (expected 16UC1 or 32FC1)";
  out = d;
  return "";
}

}  // namespace alphanav::components
