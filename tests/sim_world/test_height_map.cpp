// The height-map ray caster against the exact box renderer.
#include <catch2/catch.hpp>

#include "../sim_world/synthetic_depth.hpp"
#include "alphanav/sim_world/height_map.hpp"

using namespace alphanav;

TEST_CASE("the height-map camera sees what the exact renderer sees, to the grid's resolution") {
  planner_core::Costmap grid(200, 200, 0.05, -5, -5);
  sim_world::HeightMap world(grid, 0.5);
  world.add_box(1.0, -0.1, 1.2, 0.1, 0.2);  // exactly on cell boundaries
  const auto k = testing::d435();
  const auto cam = testing::camera_pose(0, 0, 0);
  std::vector<float> got;
  sim_world::render(world, k, cam, 8.0, got);
  const auto want = testing::render(k, cam, {{{1.0, -0.1, 0.0}, {1.2, 0.1, 0.2}}});
  std::size_t compared = 0, off = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    const double w = want[i] * 0.001, g = got[i];
    if ((w == 0) != (g == 0)) {
      ++off;
      continue;
    }
    if (w == 0) continue;
    ++compared;
    if (std::abs(w - g) > 0.002 + 0.002 * w) ++off;
  }
  CHECK(compared > 100000);
  CHECK(static_cast<double>(off) < 0.002 * static_cast<double>(got.size()));  // only edge pixels differ
  // A wall from the map: 0.5 m high at x = 2.5 m.
  for (int y = 0; y < 200; ++y) world.heights[static_cast<std::size_t>(y) * 200 + 150] = 0.5f;
  sim_world::render(world, k, cam, 8.0, got);
  const std::size_t centre = static_cast<std::size_t>(246) * 640 + 100;  // left of the box, at the horizon row
  CHECK(got[centre] == Approx(2.4).margin(0.01));  // the wall, 2.4 m ahead of a camera 0.1 m forward
}
