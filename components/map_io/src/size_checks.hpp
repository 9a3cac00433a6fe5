// What every map_io reader checks before it allocates what a header claims.
#pragma once

#include <cstddef>
#include <istream>
#include <string>

#include "alphanav/map_io/map_io.hpp"

namespace alphanav::map_io::detail {

/// Throws MapFileError naming `path` unless width × height ≤ max_cells.
inline std::size_t checked_cells(const std::string& path, const char* what, int width, int height,
                                 std::size_t max_cells) {
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (n > max_cells)
    throw MapFileError(path + ": " + what + " header says " + std::to_string(width) + "x" + std::to_string(height) +
                       " = " + std::to_string(n) + " cells, more than max_map_cells (" + std::to_string(max_cells) +
                       "); raise max_map_cells to load a map this large");
  return n;
}

/// Bytes from the stream's position to its end (the stream's position is kept).
inline std::size_t bytes_left(std::istream& in) {
  const auto here = in.tellg();
  in.seekg(0, std::ios::end);
  const auto end = in.tellg();
  in.seekg(here);
  return here < 0 || end < here ? 0 : static_cast<std::size_t>(end - here);
}

/// Throws MapFileError naming `path` unless the file still holds `needed` bytes.
inline void require_bytes(const std::string& path, const char* what, std::istream& in, std::size_t needed,
                          const std::string& claim) {
  const std::size_t left = bytes_left(in);
  if (left < needed)
    throw MapFileError(path + ": " + what + " data truncated: the header says " + claim + " (at least " +
                       std::to_string(needed) + " bytes of data) but the file holds only " + std::to_string(left) +
                       " bytes after it");
}

}  // namespace alphanav::map_io::detail
