// A depth image as sensor_msgs/Image carries it, viewed without copying, and
// the pinhole camera it came from (sensor_msgs/CameraInfo K, rectified).
// Depth is Z along the optical axis (REP-103 optical frame: x right, y down,
// z forward), not a radial range.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "alphanav/costmap_2d/camera_model.hpp"

namespace alphanav::costmap_2d {

enum class DepthEncoding {
  k16UC1,  ///< uint16, `depth_scale` metres per unit (realsense-ros: 1 mm), 0 = no data
  k32FC1,  ///< float metres, NaN/inf/0 = no data
};

struct DepthImage {
  int width = 0;         ///< [px]
  int height = 0;        ///< [px]
  std::size_t step = 0;  ///< bytes per row
  DepthEncoding encoding = DepthEncoding::k16UC1;
  const std::uint8_t* data = nullptr;
  double depth_scale = 0.001;  ///< [m/unit] for 16UC1
  bool big_endian = false;     ///< sensor_msgs/Image is_bigendian

  /// Depth of pixel (u, v) [m]; 0 when it carries no data.
  double depth(int u, int v) const;
};

/// A 16UC1 view of `mm` (millimetres, row-major, `w` × `h`); `mm` must outlive it.
DepthImage depth_view(const std::vector<std::uint16_t>& mm, int w, int h);

/// Why an image cannot be used; empty when it can (checks encoding sizes,
/// step ≥ width·bpp, data size ≥ step·height, intrinsics matching and sane).
std::string validate_depth(const DepthImage& image, std::size_t data_size, const PinholeIntrinsics& k);

}  // namespace alphanav::costmap_2d
