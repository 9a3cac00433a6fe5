// The map files: the first byte picks the parser, the rest is the file —
// map yaml (beside a valid 4×4 PGM named m.pgm), PGM, Moving AI .map and
// .scen, camera_info YAML, a 16-bit PNG. Each is a value or a MapFileError.
#include "alphanav/map_io/map_io.hpp"
#include "fuzz_input.hpp"

using namespace alphanav;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint8_t which = data[0] % 6;
  ++data;
  --size;
  constexpr std::size_t kMaxCells = 1u << 20;  // the loaders' cap, smaller: a fuzzer's memory is small
  try {
    switch (which) {
      case 0: {
        static const std::uint8_t pgm[] =
            "P5\n4 4\n255\n\x00\xff\x00\xff\x00\xff\x00\xff\x00\xff\x00\xff\x00\xff\x00\xff";
        fuzz::as_file(pgm, sizeof pgm - 1, "m.pgm");
        map_io::load_occupancy_map(fuzz::as_file(data, size, "map.yaml"), kMaxCells);
        break;
      }
      case 1:
        map_io::read_pgm(fuzz::as_file(data, size, "x.pgm"), kMaxCells);
        break;
      case 2:
        map_io::load_movingai_map(fuzz::as_file(data, size, "x.map"), kMaxCells);
        break;
      case 3:
        map_io::load_movingai_scen(fuzz::as_file(data, size, "x.scen"));
        break;
      case 4:
        map_io::load_camera_info_yaml(fuzz::as_file(data, size, "camera.yaml"));
        break;
      case 5:
        map_io::decode_png16(data, size, "fuzz png", kMaxCells);
        break;
    }
  } catch (const map_io::MapFileError&) {
  }
  return 0;
}
