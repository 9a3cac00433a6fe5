#include "alphanav/depth_filters/compressed_depth.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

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
  const cv::Mat bytes(1, static_cast<int>(size - kHeaderSize), CV_8U, const_cast<std::uint8_t*>(data + kHeaderSize));
  const cv::Mat img = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  if (img.empty()) throw CompressedDepthError("compressedDepth: the PNG after the header does not decode");
  if (img.type() != CV_16UC1)
    throw CompressedDepthError("compressedDepth: the PNG is not 16-bit single-channel (OpenCV type " +
                               std::to_string(img.type()) + ")");
  DecodedDepth out;
  out.width = img.cols;
  out.height = img.rows;
  out.data.resize(static_cast<std::size_t>(img.cols) * static_cast<std::size_t>(img.rows));
  for (int v = 0; v < img.rows; ++v)
    std::memcpy(out.data.data() + static_cast<std::size_t>(v) * static_cast<std::size_t>(img.cols), img.ptr(v),
                static_cast<std::size_t>(img.cols) * 2);
  return out;
}

std::vector<std::uint8_t> encode_compressed_depth(const std::uint16_t* depth, int width, int height, int png_level) {
  const cv::Mat img(height, width, CV_16UC1, const_cast<std::uint16_t*>(depth));
  std::vector<std::uint8_t> png;
  if (!cv::imencode(".png", img, png, {cv::IMWRITE_PNG_COMPRESSION, png_level}))
    throw CompressedDepthError("compressedDepth: OpenCV could not encode a " + std::to_string(width) + "x" +
                               std::to_string(height) + " PNG");
  std::vector<std::uint8_t> out(kHeaderSize + png.size(), 0);  // coding 0 (PNG), quantization unused for 16UC1
  std::copy(png.begin(), png.end(), out.begin() + static_cast<std::ptrdiff_t>(kHeaderSize));
  return out;
}

}  // namespace alphanav::depth_filters
