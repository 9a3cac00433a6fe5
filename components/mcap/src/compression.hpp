// A chunk's records compressed and back: zstd (libzstd) and lz4 in LZ4's
// frame format (liblz4), which is what MCAP's "lz4" means.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "alphanav/mcap/records.hpp"

namespace alphanav::mcap {

std::vector<std::uint8_t> compress(Compression c, const std::vector<std::uint8_t>& in);
/// Throws McapError (naming `what`) when the bytes do not decompress to
/// exactly `uncompressed_size` bytes.
std::vector<std::uint8_t> decompress(Compression c, const std::uint8_t* in, std::size_t size,
                                     std::uint64_t uncompressed_size, const std::string& what);

}  // namespace alphanav::mcap
