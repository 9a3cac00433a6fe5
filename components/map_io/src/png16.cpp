#include <png.h>

#include <cstdio>
#include <cstring>
#include <memory>

#include "alphanav/map_io/map_io.hpp"
#include "png_write_rows.hpp"
#include "size_checks.hpp"

namespace alphanav::map_io {

namespace {
struct Source {
  const std::uint8_t* data;
  std::size_t size, at;
};
void source_read(png_structp png, png_bytep out, png_size_t n) {
  auto* s = static_cast<Source*>(png_get_io_ptr(png));
  if (n > s->size - s->at) png_error(png, "the PNG ends early");
  std::memcpy(out, s->data + s->at, n);
  s->at += n;
}
}  // namespace

// The file is read whole, then decoded as any PNG in memory.
Depth16Image read_png16(const std::string& path, std::size_t max_pixels) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw MapFileError(path + ": cannot open PNG");
  std::vector<std::uint8_t> bytes;
  std::uint8_t buf[65536];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, file.get())) > 0;) bytes.insert(bytes.end(), buf, buf + n);
  return decode_png16(bytes.data(), bytes.size(), path, max_pixels);
}

Depth16Image decode_png16(const std::uint8_t* data, std::size_t size, const std::string& what, std::size_t max_pixels) {
  if (size < 8 || png_sig_cmp(data, 0, 8) != 0) throw MapFileError(what + ": not a PNG file");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw MapFileError(what + ": libpng init failed");
  }
  // Everything with a destructor lives from before setjmp: libpng's longjmp
  // back here skips the destructors of what was made after it (a leak found
  // by fuzz/fuzz_compressed_depth: the row buffer of a PNG cut short).
  Depth16Image img;
  std::vector<png_byte> row;
  Source source{data, size, 8};
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw MapFileError(what + ": corrupt PNG data");
  }
  png_set_read_fn(png, &source, source_read);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  const auto color = png_get_color_type(png, info);
  const int depth = png_get_bit_depth(png, info);
  if (color != PNG_COLOR_TYPE_GRAY) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw MapFileError(what + ": PNG is not single-channel greyscale (a depth image must be)");
  }
  if (depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (depth == 16) png_set_swap(png);  // PNG stores big-endian; we want host order
  png_read_update_info(png, info);
  img.width = static_cast<int>(png_get_image_width(png, info));
  img.height = static_cast<int>(png_get_image_height(png, info));
  img.file_bit_depth = depth;
  try {
    const std::size_t n = detail::checked_cells(what, "PNG", img.width, img.height, max_pixels);
    // zlib cannot inflate more than 1032 bytes from one: the bytes cannot hold more pixels than that.
    const std::size_t raw_bytes = n * static_cast<std::size_t>(depth > 8 ? 2 : 1);
    if (raw_bytes / 1032 > size)
      throw MapFileError(what + ": PNG header says " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                         " (" + std::to_string(raw_bytes) + " bytes of pixels) but there are only " +
                         std::to_string(size) + " bytes, less than any compression could make of it");
  } catch (...) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw;
  }
  img.pixels.resize(static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height));
  row.resize(png_get_rowbytes(png, info));
  for (int y = 0; y < img.height; ++y) {
    png_read_row(png, row.data(), nullptr);
    for (int x = 0; x < img.width; ++x) {
      std::uint16_t v;
      if (depth == 16)
        std::memcpy(&v, &row[static_cast<std::size_t>(x) * 2], 2);
      else
        v = row[static_cast<std::size_t>(x)];
      img.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)] = v;
    }
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return img;
}

std::vector<std::uint8_t> encode_png16(const Depth16Image& image, int level) {
  return detail::encode_png_rows(image.width, image.height, 16, PNG_COLOR_TYPE_GRAY, true, level, [&](int y) {
    return reinterpret_cast<const std::uint8_t*>(
        &image.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width)]);
  });
}

void write_png16(const std::string& path, const Depth16Image& image) {
  detail::write_png_rows(path, image.width, image.height, 16, PNG_COLOR_TYPE_GRAY, true, [&](int y) {
    return reinterpret_cast<const std::uint8_t*>(
        &image.pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width)]);
  });
}

}  // namespace alphanav::map_io
