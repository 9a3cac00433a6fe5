#include <fstream>
#include <sstream>

#include <filesystem>

#include "alphanav/map_io/map_io.hpp"
#include "size_checks.hpp"

namespace alphanav::map_io {
namespace {

// Next header token of a PGM, skipping whitespace and # comments.
std::string token(std::istream& in, const std::string& path) {
  std::string t;
  int c;
  while ((c = in.get()) != EOF) {
    if (c == '#') {
      while ((c = in.get()) != EOF && c != '\n') {
      }
      continue;
    }
    if (std::isspace(c)) {
      if (!t.empty()) return t;
      continue;
    }
    t.push_back(static_cast<char>(c));
  }
  if (t.empty()) throw MapFileError(path + ": truncated PGM header");
  return t;
}

int header_int(std::istream& in, const std::string& path, const char* what) {
  const std::string t = token(in, path);
  try {
    std::size_t used = 0;
    const int v = std::stoi(t, &used);
    if (used != t.size() || v <= 0) throw std::invalid_argument(t);
    return v;
  } catch (const std::exception&) {
    throw MapFileError(path + ": PGM " + what + " '" + t + "' is not a positive integer");
  }
}

}  // namespace

GreyImage read_pgm(const std::string& path, std::size_t max_cells) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw MapFileError(path + ": is a directory, not a PGM image");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MapFileError(path + ": cannot open image");
  const std::string magic = token(in, path);
  if (magic != "P5" && magic != "P2")
    throw MapFileError(path + ": not a PGM image (magic '" + magic + "', expected P5 or P2)");
  GreyImage img;
  img.width = header_int(in, path, "width");
  img.height = header_int(in, path, "height");
  const int maxval = header_int(in, path, "maxval");
  if (maxval > 65535) throw MapFileError(path + ": PGM maxval " + std::to_string(maxval) + " > 65535");
  const std::size_t n = detail::checked_cells(path, "PGM", img.width, img.height, max_cells);
  const std::string claim = std::to_string(img.width) + "x" + std::to_string(img.height);
  // P5: the pixels, bpp bytes each; P2: a digit and a separator per pixel, less the last separator.
  detail::require_bytes(path, "PGM", in, magic == "P5" ? n * (maxval > 255 ? 2 : 1) : 2 * n - 1, claim);
  img.pixels.resize(n);
  auto scale = [maxval](unsigned v) {
    return static_cast<std::uint8_t>(maxval == 255 ? v : (v * 255u + static_cast<unsigned>(maxval) / 2) / maxval);
  };
  if (magic == "P5") {
    const std::size_t bpp = maxval > 255 ? 2 : 1;
    std::vector<unsigned char> raw(n * bpp);
    in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size()));
    if (static_cast<std::size_t>(in.gcount()) != raw.size())
      throw MapFileError(path + ": PGM data truncated (" + std::to_string(in.gcount()) + " of " +
                         std::to_string(raw.size()) + " bytes)");
    for (std::size_t i = 0; i < n; ++i)
      img.pixels[i] = bpp == 1 ? scale(raw[i]) : scale(static_cast<unsigned>(raw[2 * i] << 8 | raw[2 * i + 1]));
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      unsigned v;
      if (!(in >> v) || v > static_cast<unsigned>(maxval))
        throw MapFileError(path + ": PGM (ASCII) pixel " + std::to_string(i) + " missing or > maxval");
      img.pixels[i] = scale(v);
    }
  }
  return img;
}

void write_pgm(const std::string& path, const GreyImage& image) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw MapFileError(path + ": cannot write image");
  out << "P5\n" << image.width << " " << image.height << "\n255\n";
  out.write(reinterpret_cast<const char*>(image.pixels.data()), static_cast<std::streamsize>(image.pixels.size()));
  if (!out) throw MapFileError(path + ": write failed");
}

}  // namespace alphanav::map_io
