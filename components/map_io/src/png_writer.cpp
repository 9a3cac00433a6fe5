#include <png.h>

#include <cstdio>
#include <memory>

#include "alphanav/map_io/map_io.hpp"
#include "png_write_rows.hpp"

namespace alphanav::map_io {

namespace detail {

void write_png_rows(const std::string& path, int width, int height, int bit_depth, int color_type, bool swap16,
                    const std::function<const std::uint8_t*(int)>& row) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!file) throw MapFileError(path + ": cannot write PNG");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw MapFileError(path + ": libpng init failed");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw MapFileError(path + ": PNG encoding failed");
  }
  png_init_io(png, file.get());
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), bit_depth, color_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (swap16) png_set_swap(png);
  for (int y = 0; y < height; ++y) png_write_row(png, row(y));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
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
