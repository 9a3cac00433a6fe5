#include "compression.hpp"

#include <lz4frame.h>
// ZSTD_decompressBound is in zstd's "static linking" section; libzstd.so 1.5 exports it.
#define ZSTD_STATIC_LINKING_ONLY
#include <zstd.h>

namespace alphanav::mcap {

const char* compression_name(Compression c) {
  switch (c) {
    case Compression::kZstd:
      return "zstd";
    case Compression::kLz4:
      return "lz4";
    default:
      return "";
  }
}

Compression parse_compression(const std::string& name) {
  if (name.empty()) return Compression::kNone;
  if (name == "zstd") return Compression::kZstd;
  if (name == "lz4") return Compression::kLz4;
  throw McapError("unknown chunk compression '" + name + "' (this reader knows none, zstd, lz4)");
}

std::vector<std::uint8_t> compress(Compression c, const std::vector<std::uint8_t>& in) {
  if (c == Compression::kNone) return in;
  std::vector<std::uint8_t> out;
  if (c == Compression::kZstd) {
    out.resize(ZSTD_compressBound(in.size()));
    // Level 1: a recorder keeps up with a depth camera on a Pi (rosbag2's "fast" preset is zstd too).
    const std::size_t n = ZSTD_compress(out.data(), out.size(), in.data(), in.size(), 1);
    if (ZSTD_isError(n)) throw McapError(std::string("zstd compression failed: ") + ZSTD_getErrorName(n));
    out.resize(n);
    return out;
  }
  LZ4F_preferences_t prefs{};
  prefs.frameInfo.contentSize = in.size();
  out.resize(LZ4F_compressFrameBound(in.size(), &prefs));
  const std::size_t n = LZ4F_compressFrame(out.data(), out.size(), in.data(), in.size(), &prefs);
  if (LZ4F_isError(n)) throw McapError(std::string("lz4 compression failed: ") + LZ4F_getErrorName(n));
  out.resize(n);
  return out;
}

std::vector<std::uint8_t> decompress(Compression c, const std::uint8_t* in, std::size_t size,
                                     std::uint64_t uncompressed_size, const std::string& what) {
  if (uncompressed_size > (std::uint64_t{1} << 32))
    throw McapError(what + ": an uncompressed size of " + std::to_string(uncompressed_size) +
                    " bytes is not believable");
  // The chunk's word for its size is checked against what its bytes can hold
  // before anything is allocated: a few bytes saying "4 GB" must not take
  // 4 GB (found by fuzz/fuzz_mcap).
  std::uint64_t most = size;
  if (c == Compression::kZstd) {
    most = ZSTD_decompressBound(in, size);
    if (most == ZSTD_CONTENTSIZE_ERROR) throw McapError(what + ": zstd: not a zstd frame");
  } else if (c == Compression::kLz4) {
    most = static_cast<std::uint64_t>(size) * 255 + 64;  // LZ4's longest match run: 255 bytes out per byte in
  }
  if (uncompressed_size > most)
    throw McapError(what + ": the chunk says " + std::to_string(uncompressed_size) + " bytes uncompressed, but its " +
                    std::to_string(size) + " bytes can hold at most " + std::to_string(most));
  std::vector<std::uint8_t> out(static_cast<std::size_t>(uncompressed_size));
  if (c == Compression::kNone) {
    if (size != uncompressed_size)
      throw McapError(what + ": " + std::to_string(size) + " bytes where the chunk says " +
                      std::to_string(uncompressed_size));
    out.assign(in, in + size);
    return out;
  }
  if (c == Compression::kZstd) {
    const std::size_t n = ZSTD_decompress(out.data(), out.size(), in, size);
    if (ZSTD_isError(n)) throw McapError(what + ": zstd: " + ZSTD_getErrorName(n));
    if (n != uncompressed_size)
      throw McapError(what + ": zstd gave " + std::to_string(n) + " bytes where the chunk says " +
                      std::to_string(uncompressed_size));
    return out;
  }
  LZ4F_dctx* ctx = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) throw McapError(what + ": lz4: no context");
  std::size_t done = 0, read = 0;
  std::size_t result = 1;
  while (result != 0 && read < size) {
    std::size_t out_room = out.size() - done, in_left = size - read;
    result = LZ4F_decompress(ctx, out.data() + done, &out_room, in + read, &in_left, nullptr);
    if (LZ4F_isError(result)) {
      LZ4F_freeDecompressionContext(ctx);
      throw McapError(what + ": lz4: " + LZ4F_getErrorName(result));
    }
    done += out_room;
    read += in_left;
    if (out_room == 0 && in_left == 0) break;
  }
  LZ4F_freeDecompressionContext(ctx);
  if (done != uncompressed_size || result != 0)
    throw McapError(what + ": lz4 gave " + std::to_string(done) + " bytes" +
                    (result != 0 ? " (frame incomplete)" : "") + " where the chunk says " +
                    std::to_string(uncompressed_size));
  return out;
}

}  // namespace alphanav::mcap
