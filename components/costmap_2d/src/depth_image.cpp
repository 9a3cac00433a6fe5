#include "alphanav/costmap_2d/depth_image.hpp"

#include <cmath>
#include <cstring>

namespace alphanav::costmap_2d {

double DepthImage::depth(int u, int v) const {
  const std::uint8_t* p = data + static_cast<std::size_t>(v) * step;
  if (encoding == DepthEncoding::k16UC1) {
    const std::uint8_t* q = p + static_cast<std::size_t>(u) * 2;
    const unsigned raw = big_endian ? (unsigned{q[0]} << 8 | q[1]) : (unsigned{q[1]} << 8 | q[0]);
    return raw * depth_scale;
  }
  float f;
  std::memcpy(&f, p + static_cast<std::size_t>(u) * 4, 4);
  if (big_endian) {
    std::uint32_t bits;
    std::memcpy(&bits, &f, 4);
    bits = __builtin_bswap32(bits);
    std::memcpy(&f, &bits, 4);
  }
  return std::isfinite(f) && f > 0.0f ? static_cast<double>(f) : 0.0;
}

std::string validate_depth(const DepthImage& image, std::size_t data_size, const PinholeIntrinsics& k) {
  if (image.width <= 0 || image.height <= 0)
    return "image is empty (" + std::to_string(image.width) + " x " + std::to_string(image.height) + ")";
  const std::size_t bpp = image.encoding == DepthEncoding::k16UC1 ? 2 : 4;
  if (image.step < static_cast<std::size_t>(image.width) * bpp)
    return "step " + std::to_string(image.step) + " < width " + std::to_string(image.width) + " x " +
           std::to_string(bpp) + " bytes";
  if (data_size < image.step * static_cast<std::size_t>(image.height))
    return "data has " + std::to_string(data_size) + " bytes, step x height needs " +
           std::to_string(image.step * static_cast<std::size_t>(image.height));
  if (k.width != image.width || k.height != image.height)
    return "camera_info is " + std::to_string(k.width) + " x " + std::to_string(k.height) + ", image " +
           std::to_string(image.width) + " x " + std::to_string(image.height);
  if (const std::string problem = intrinsics_problem(k); !problem.empty()) return "camera_info " + problem;
  if (image.encoding == DepthEncoding::k16UC1 && !(image.depth_scale > 0)) return "depth scale must be > 0";
  return {};
}

DepthImage depth_view(const std::vector<std::uint16_t>& mm, int w, int h) {
  DepthImage d;
  d.width = w;
  d.height = h;
  d.step = static_cast<std::size_t>(w) * 2;
  d.encoding = DepthEncoding::k16UC1;
  d.data = reinterpret_cast<const std::uint8_t*>(mm.data());
  return d;
}

}  // namespace alphanav::costmap_2d
