#include <png.h>

#include <cstdio>
#include <memory>

#include "alphanav/map_io/map_io.hpp"
#include "png_write_rows.hpp"

namespace alphanav::map_io {

namespace detail {

namespace {
struct Sink {
  std::vector<std::uint8_t> bytes;
};
void sink_write(png_structp png, png_bytep data, png_size_t n) {
  auto* s = static_cast<Sink*>(png_get_io_ptr(png));
  s->bytes.insert(s->bytes.end(), data, data + n);
}
void sink_flush(png_structp) {}
}  // namespace

std::vector<std::uint8_t> encode_png_rows(int width, int height, int bit_depth, int color_type, bool swap16, int level,
                                          const std::function<const std::uint8_t*(int)>& row) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw MapFileError("libpng init failed");
  }
  Sink sink;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw MapFileError("PNG encoding failed");
  }
  png_set_write_fn(png, &sink, sink_write, sink_flush);
  png_set_compression_level(png, level);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), bit_depth, color_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (swap16) png_set_swap(png);
  for (int y = 0; y < height; ++y) png_write_row(png, row(y));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return std::move(sink.bytes);
}

// A file is the bytes written out: one encoder for both.
void write_png_rows(const std::string& path, int width, int height, int bit_depth, int color_type, bool swap16,
                    const std::function<const std::uint8_t*(int)>& row) {
  std::vector<std::uint8_t> bytes;
  try {
    bytes = encode_png_rows(width, height, bit_depth, color_type, swap16, 6, row);
  } catch (const MapFileError& e) {
    throw MapFileError(path + ": " + e.what());
  }
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!file || std::fwrite(bytes.data(), 1, bytes.size(), file.get()) != bytes.size())
    throw MapFileError(path + ": cannot write PNG");
}

}  // namespace detail

void write_png(const std::string& path, const RgbImage& image) {
  detail::write_png_rows(path, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, false, [&](int y) {
    return &image.rgb[static_cast<std::size_t>(y) * 3 * static_cast<std::size_t>(image.width)];
  });
}

RgbImage render_costmap(const planner_core::Costmap& map, const std::vector<planner_core::Cell>& path) {
  RgbImage img{map.width, map.height, std::vector<std::uint8_t>(map.size() * 3)};
  auto put = [&](planner_core::Cell c, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    const std::size_t i = (static_cast<std::size_t>(map.height - 1 - c.y) * static_cast<std::size_t>(map.width) +
                           static_cast<std::size_t>(c.x)) *
                          3;
    img.rgb[i] = r;
    img.rgb[i + 1] = g;
    img.rgb[i + 2] = b;
  };
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      const std::uint8_t c = map.at({x, y});
      if (c == planner_core::cost::kUnknown) {
        put({x, y}, 120, 130, 160);
      } else {
        const auto v = static_cast<std::uint8_t>(255 - c);
        put({x, y}, v, v, v);
      }
    }
  for (const auto& c : path)
    if (map.contains(c)) put(c, 230, 20, 20);
  return img;
}

}  // namespace alphanav::map_io
