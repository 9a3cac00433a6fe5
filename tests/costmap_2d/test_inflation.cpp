#include <catch2/catch.hpp>

#include <random>

#include "../planner_core/shared_data.hpp"
#include "alphanav/costmap_2d/inflation.hpp"
#include "alphanav/map_io/map_io.hpp"

using namespace alphanav::planner_core;
using namespace alphanav::costmap_2d;
namespace io = alphanav::map_io;

namespace {
// The reference PGMs hold raw cost bytes with row 0 at the top.
std::vector<std::uint8_t> as_image_rows(const Costmap& m) {
  std::vector<std::uint8_t> out(m.size());
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x)
      out[static_cast<std::size_t>(m.height - 1 - y) * static_cast<std::size_t>(m.width) +
          static_cast<std::size_t>(x)] = m.at({x, y});
  return out;
}
}  // namespace

TEST_CASE("inflation reproduces the reference Nav2 costmaps byte for byte") {
  for (const char* name : {"tb3_sandbox", "depot", "warehouse", "100by100_20"}) {
    DYNAMIC_SECTION(name) {
      REQUIRE_SHARED(std::string("benchmarks/nav2_maps/costmaps/") + name + ".costmap.pgm");
      const Costmap source =
          io::to_costmap(io::load_occupancy_map(shared_path(std::string("benchmarks/nav2_maps/") + name + ".yaml")));
      Inflator inflator({0.22, 0.7, 3.0}, source.resolution);
      Costmap out;
      inflator.inflate(source, out);
      const auto ref = io::read_pgm(shared_path(std::string("benchmarks/nav2_maps/costmaps/") + name + ".costmap.pgm"));
      REQUIRE(ref.width == out.width);
      REQUIRE(ref.height == out.height);
      const auto got = as_image_rows(out);
      std::size_t diffs = 0;
      for (std::size_t i = 0; i < got.size(); ++i) diffs += got[i] != ref.pixels[i];
      CHECK(diffs == 0);
    }
  }
}

TEST_CASE("the inflation cost profile follows Nav2's formula") {
  Costmap source(41, 41, 0.05);
  source.at({20, 20}) = cost::kLethal;
  Inflator inflator({0.22, 0.7, 3.0}, 0.05);
  Costmap out;
  inflator.inflate(source, out);
  CHECK(out.at({20, 20}) == 254);
  CHECK(out.at({24, 20}) == 253);  // 0.20 m ≤ inscribed 0.22 m
  CHECK(out.at({25, 20}) == static_cast<std::uint8_t>(252 * std::exp(-3.0 * (0.25 - 0.22))));
  CHECK(out.at({34, 20}) == static_cast<std::uint8_t>(252 * std::exp(-3.0 * (0.70 - 0.22))));
  CHECK(out.at({35, 20}) == 0);  // beyond ceil(0.7 / 0.05) = 14 cells
  CHECK(out.at({30, 30}) == 0);  // sqrt(200) = 14.1 cells: beyond too
  CHECK(out.at({29, 29}) == static_cast<std::uint8_t>(252 * std::exp(-3.0 * (std::sqrt(162.0) * 0.05 - 0.22))));
}

TEST_CASE("unknown cells are overwritten only by inscribed or lethal inflation") {
  Costmap source(30, 1, 0.05, 0, 0, cost::kUnknown);
  source.at({0, 0}) = cost::kLethal;
  Inflator inflator({0.22, 0.7, 3.0}, 0.05);
  Costmap out;
  inflator.inflate(source, out);
  CHECK(out.at({1, 0}) == 253);
  CHECK(out.at({4, 0}) == 253);
  CHECK(out.at({5, 0}) == 255);
}

TEST_CASE("re-inflating a changed window equals inflating everything") {
  std::mt19937 rng(7);
  Costmap source(120, 90, 0.05);
  std::uniform_int_distribution<int> xd(0, 119), yd(0, 89), cd(0, 9);
  for (int i = 0; i < 200; ++i) source.at({xd(rng), yd(rng)}) = cd(rng) == 0 ? cost::kUnknown : cost::kLethal;
  Inflator inflator({0.22, 0.7, 3.0}, 0.05);
  Costmap incremental;
  inflator.inflate(source, incremental);
  for (int round = 0; round < 30; ++round) {
    const int x0 = xd(rng), y0 = yd(rng);
    const CellBox box{x0, y0, std::min(119, x0 + 7), std::min(89, y0 + 7)};
    for (int y = box.y0; y <= box.y1; ++y)
      for (int x = box.x0; x <= box.x1; ++x) source.at({x, y}) = (round % 2) ? cost::kLethal : cost::kFree;
    inflator.reinflate(source, box, incremental);
    Costmap full;
    inflator.inflate(source, full);
    REQUIRE(incremental.cells == full.cells);
  }
}
