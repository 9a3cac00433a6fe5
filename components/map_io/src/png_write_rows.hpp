// One libpng writer for every image type map_io writes.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace alphanav::map_io::detail {

/// Writes a PNG of `height` rows; `row(y)` gives row y's bytes in PNG order
/// (top row first). `swap16`: 16-bit samples are in host (little-endian) order.
void write_png_rows(const std::string& path, int width, int height, int bit_depth, int color_type, bool swap16,
                    const std::function<const std::uint8_t*(int)>& row);
/// The same into memory, at zlib `level`.
std::vector<std::uint8_t> encode_png_rows(int width, int height, int bit_depth, int color_type, bool swap16, int level,
                                          const std::function<const std::uint8_t*(int)>& row);

}  // namespace alphanav::map_io::detail
