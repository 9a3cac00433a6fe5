// image_transport's compressedDepth: the format string up to the first NUL,
// the payload after it. A frame or a CompressedDepthError.
// Set ALPHANAV_FUZZ_SEEDS=DIR to write a valid 16×8 frame there.
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <vector>

#include "alphanav/depth_filters/compressed_depth.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* dir = std::getenv("ALPHANAV_FUZZ_SEEDS");
  if (dir == nullptr) return 0;
  std::vector<std::uint16_t> depth(16 * 8);
  for (std::size_t i = 0; i < depth.size(); ++i) depth[i] = static_cast<std::uint16_t>(500 + 13 * i);
  const auto payload = alphanav::depth_filters::encode_compressed_depth(depth.data(), 16, 8);
  std::ofstream f(std::string(dir) + "/seed_16uc1", std::ios::binary);
  const std::string format = "16UC1; compressedDepth png";
  f.write(format.c_str(), static_cast<std::streamsize>(format.size() + 1));
  f.write(reinterpret_cast<const char*>(payload.data()), static_cast<std::streamsize>(payload.size()));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const void* nul = std::memchr(data, 0, size);
  const std::size_t n = nul ? static_cast<std::size_t>(static_cast<const std::uint8_t*>(nul) - data) : size;
  const std::string format(reinterpret_cast<const char*>(data), n);
  const std::size_t rest = n < size ? n + 1 : size;
  try {
    alphanav::depth_filters::decode_compressed_depth(format, data + rest, size - rest);
  } catch (const alphanav::depth_filters::CompressedDepthError&) {
  }
  return 0;
}
