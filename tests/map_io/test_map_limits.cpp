// Map files whose headers claim more than they hold (tests/hostile/README.md):
// each is refused with a message naming the file and the limit, before the
// claimed size is allocated. Every case runs in a process of its own (ctest),
// so the peak RSS measured around the call is the call's.
#include <sys/resource.h>

#include <catch2/catch.hpp>
#include <functional>
#include <string>

#include "alphanav/costmap_2d/inflation.hpp"
#include "alphanav/map_io/map_io.hpp"

using namespace alphanav;

namespace {
const std::string kDir = std::string(ALPHANAV_SOURCE_DIR) + "/tests/hostile/";

long peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

// Runs `load`, which must throw MapFileError whose text holds every one of
// `words`; returns how much the peak RSS grew [MiB] meanwhile.
double refused(const std::function<void()>& load, std::initializer_list<const char*> words) {
  const long before = peak_rss_kb();
  try {
    load();
    FAIL("accepted");
  } catch (const map_io::MapFileError& e) {
    const std::string what = e.what();
    INFO(what);
    for (const char* w : words) CHECK(what.find(w) != std::string::npos);
  }
  return static_cast<double>(peak_rss_kb() - before) / 1024.0;
}
}  // namespace

TEST_CASE("map limits: a PGM header over max_map_cells is refused before allocating") {
  const double grew = refused([] { map_io::read_pgm(kDir + "maps/huge_header.pgm"); },
                              {"huge_header.pgm", "20000x20000", "max_map_cells"});
  CHECK(grew < 32.0);
}

TEST_CASE("map limits: a PGM whose body is shorter than its header is refused before allocating") {
  const double grew = refused([] { map_io::read_pgm(kDir + "maps/lying_header.pgm"); },
                              {"lying_header.pgm", "4000x4000", "holds only 100 bytes"});
  CHECK(grew < 8.0);
}

TEST_CASE("map limits: the cap is a parameter, and a map within it loads") {
  refused([] { map_io::read_pgm(kDir + "maps/tiny.pgm", 3); }, {"tiny.pgm", "2x2 = 4 cells", "max_map_cells (3)"});
  CHECK(map_io::read_pgm(kDir + "maps/tiny.pgm", 4).pixels.size() == 4);
}

TEST_CASE("map limits: a Moving AI map over the cap, or shorter than its header, is refused before allocating") {
  double grew =
      refused([] { map_io::load_movingai_map(kDir + "maps/huge_header.map"); }, {"huge_header.map", "max_map_cells"});
  CHECK(grew < 32.0);
  grew = refused([] { map_io::load_movingai_map(kDir + "maps/lying_header.map"); },
                 {"lying_header.map", "4000x4000", "holds only"});
  CHECK(grew < 8.0);
}

TEST_CASE("map limits: a 16-bit PNG over the cap, or too small to hold its pixels, is refused before allocating") {
  double grew = refused([] { map_io::read_png16(kDir + "depth/huge_header_16bit.png"); },
                        {"huge_header_16bit.png", "max_map_cells"});
  CHECK(grew < 32.0);
  grew = refused([] { map_io::read_png16(kDir + "depth/lying_header_16bit.png"); },
                 {"lying_header_16bit.png", "4000x4000", "compression"});
  CHECK(grew < 8.0);
}

TEST_CASE("map limits: a map YAML with a non-finite origin names the key") {
  refused([] { map_io::load_map_yaml(kDir + "maps/nan_origin.yaml"); }, {"nan_origin.yaml", "'origin'", "finite"});
}

TEST_CASE("map limits: an image that is a directory says so") {
  refused([] { map_io::load_occupancy_map(kDir + "maps/image_is_directory.yaml"); },
          {"image_is_directory.yaml", "key 'image'", "is a directory"});
}

TEST_CASE("map limits: inflation refuses a radius of more cells than it can tabulate, naming the parameter") {
  const auto map = map_io::to_costmap(map_io::load_occupancy_map(kDir + "maps/tiny_resolution.yaml"));
  const long before = peak_rss_kb();
  try {
    costmap_2d::Inflator inflator({0.22, 0.7, 3.0}, map.resolution);
    FAIL("accepted");
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.find("inflation_radius") != std::string::npos);
    CHECK(what.find("at most 4096") != std::string::npos);
  }
  CHECK(peak_rss_kb() - before < 8 * 1024);
  CHECK_THROWS_WITH(costmap_2d::Inflator({0.22, 1e6, 3.0}, 0.05), Catch::Contains("inflation_radius"));
  CHECK_THROWS_WITH(costmap_2d::Inflator({NAN, 0.7, 3.0}, 0.05), Catch::Contains("robot_radius"));
  CHECK_THROWS_WITH(costmap_2d::Inflator({0.22, 0.7, INFINITY}, 0.05), Catch::Contains("cost_scaling_factor"));
  CHECK_NOTHROW(costmap_2d::Inflator({0.22, 0.7, 3.0}, 0.05));
}
