// compressedDepth: how image_transport's compressed_depth plugin codes a
// 16UC1 depth image in a sensor_msgs/CompressedImage (what users record and
// stream over Wi-Fi): format "16UC1; compressedDepth png", data = a 12-byte
// ConfigHeader (int32 format: 0 PNG, 1 RVL; float depthQuantA, depthQuantB,
// used only for 32FC1) then the PNG of the image (libpng, through map_io).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace alphanav::depth_filters {

inline constexpr const char* kCompressedDepthFormat = "16UC1; compressedDepth png";

/// A CompressedImage that is not a compressedDepth 16UC1 PNG, or a PNG that
/// does not decode: the text says which (format string, header, size).
class CompressedDepthError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DecodedDepth {
  std::vector<std::uint16_t> data;  ///< row-major, raw units (mm for realsense-ros)
  int width = 0, height = 0;        ///< [px]
};

/// Decodes `data` of a CompressedImage whose format is `format`. Throws CompressedDepthError.
DecodedDepth decode_compressed_depth(const std::string& format, const std::uint8_t* data, std::size_t size);
/// The CompressedImage data for a 16UC1 image (PNG at `png_level` 1..9).
std::vector<std::uint8_t> encode_compressed_depth(const std::uint16_t* depth, int width, int height, int png_level = 1);

}  // namespace alphanav::depth_filters
