#include "alphanav/depth_filters/compressed_depth.hpp"

#include "alphanav/map_io/map_io.hpp"

#include <algorithm>
#include <cstring>

namespace alphanav::depth_filters {
namespace {
constexpr std::size_t kHeaderSize = 12;  // int32 format, float depthQuantA, float depthQuantB
}

DecodedDepth decode_compressed_depth(const std::string& format, const std::uint8_t* data, std::size_t size) {
  // "16UC1; compressedDepth png" (Humble+), "16UC1; compressedDepth" (older); 32FC1 is coded otherwise.
  const auto semi = format.find(';');
  const std::string encoding = format.substr(0, semi);
  if (semi == std::string::npos || format.find("compressedDepth", semi) == std::string::npos)
    throw CompressedDepthError("format '" + format + "' is not compressedDepth ('" + kCompressedDepthFormat + "')");
  if (encoding != "16UC1" && encoding != "mono16")
    throw CompressedDepthError("format '" + format + "': only 16UC1 compressedDepth is read, not " + encoding);
  if (format.find("rvl") != std::string::npos)
    throw CompressedDepthError("format '" + format + "': RVL is not read (only png)");
  if (size < kHeaderSize + 8)
    throw CompressedDepthError("compressedDepth data of " + std::to_string(size) +
                               " bytes: shorter than its 12-byte header and a PNG");
  std::int32_t coding = 0;
  std::memcpy(&coding, data, 4);
  if (coding != 0)
    throw CompressedDepthError("compressedDepth header says coding " + std::to_string(coding) + ", not 0 (PNG)");
  map_io::Depth16Image img;
  try {
    img = map_io::decode_png16(data + kHeaderSize, size - kHeaderSize, "compressedDepth");
  } catch (const map_io::MapFileError& e) {
    throw CompressedDepthError(std::string(e.what()) + ": the PNG after the header does not decode");
  }
  if (img.file_bit_depth != 16)
    throw CompressedDepthError("compressedDepth: the PNG is " + std::to_string(img.file_bit_depth) +
                               "-bit, not 16-bit single-channel");
  DecodedDepth out;
  out.width = img.width;
  out.height = img.height;
  out.data = std::move(img.pixels);
  return out;
}

std::vector<std::uint8_t> encode_compressed_depth(const std::uint16_t* depth, int width, int height, int png_level) {
  map_io::Depth16Image img;
  img.width = width;
  img.height = height;
  img.pixels.assign(depth, depth + static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  std::vector<std::uint8_t> png;
  try {
    png = map_io::encode_png16(img, png_level);
  } catch (const map_io::MapFileError& e) {
    throw CompressedDepthError("compressedDepth: " + std::string(e.what()));
  }
  std::vector<std::uint8_t> out(kHeaderSize + png.size(), 0);  // coding 0 (PNG), quantization unused for 16UC1
  std::copy(png.begin(), png.end(), out.begin() + static_cast<std::ptrdiff_t>(kHeaderSize));
  return out;
}

}  // namespace alphanav::depth_filters
