// CRC-32 (ISO-HDLC, as zlib's crc32 and MCAP's CRC fields), incremental.
#pragma once

#include <cstddef>
#include <cstdint>

namespace alphanav::mcap {

/// Continues `crc` (0 to start) over `size` bytes.
std::uint32_t crc32_update(std::uint32_t crc, const void* data, std::size_t size);

}  // namespace alphanav::mcap
