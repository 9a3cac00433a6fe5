// What the fuzz targets share: the input as a file, for the parsers that read
// paths (each process its own, in /dev/shm so that it costs no disk).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace alphanav::fuzz {

/// Writes data to `<dir>/<name>` (dir: /dev/shm/alphanav-fuzz-<pid>, made once) and returns the path.
inline std::string as_file(const std::uint8_t* data, std::size_t size, const std::string& name) {
  static const std::string dir = [] {
    const std::string d = "/dev/shm/alphanav-fuzz-" + std::to_string(getpid());
    std::string cmd = "mkdir -p " + d;
    if (std::system(cmd.c_str()) != 0) std::abort();
    return d;
  }();
  const std::string path = dir + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) std::abort();
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace alphanav::fuzz
