// Depth → costmap on rendered scenes with exact ground truth.
#include <catch2/catch.hpp>

#include "../sim_world/synthetic_depth.hpp"
#include "alphanav/costmap_2d/costmap_layers.hpp"

using namespace alphanav::planner_core;
using namespace alphanav::costmap_2d;
using namespace alphanav::sim_world;
using namespace alphanav::testing;

namespace {
Costmap empty_map() {
  return Costmap(200, 200, 0.05, -5.0, -5.0, cost::kUnknown);
}
Cell cell(const Costmap& m, double x, double y) {
  return *m.world_to_cell(x, y);
}
}  // namespace

TEST_CASE("a box in front of the robot marks its visible face, the floor stays free") {
  const auto k = d435();
  const auto cam = camera_pose(0, 0, 0);
  const Box box{{1.0, -0.1, 0.0}, {1.2, 0.1, 0.2}};
  const auto mm = render(k, cam, {box});
  ObstacleLayer layer(empty_map(), {}, true);
  const CellBox changed = layer.update(view(mm, k.width, k.height), k, cam, {0, 0});
  CHECK_FALSE(changed.empty());
  const Costmap& g = layer.grid();
  // The face at x = 1.0 m, y in [-0.1, 0.1]: cells (x = 1.0..1.05) marked, ±1 cell.
  int marked_on_face = 0, marked_elsewhere = 0;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      if (g.at({x, y}) != cost::kLethal) continue;
      double wx, wy;
      g.cell_to_world({x, y}, wx, wy);
      const bool near_face = wx >= 1.0 - 0.05 && wx <= 1.05 + 0.05 && wy >= -0.15 && wy <= 0.15;
      (near_face ? marked_on_face : marked_elsewhere) += 1;
    }
  CHECK(marked_on_face >= 4);  // 0.2 m of face = 4 cells
  CHECK(marked_elsewhere == 0);
  // Floor between the robot and the box is seen free; behind the box it stays unknown.
  CHECK(g.at(cell(g, 0.6, 0.0)) == cost::kFree);
  CHECK(g.at(cell(g, 0.8, 0.3)) == cost::kFree);
  CHECK(g.at(cell(g, 1.5, 0.0)) == cost::kUnknown);
  // Beside the camera's field of view: not seen.
  CHECK(g.at(cell(g, 0.0, 2.0)) == cost::kUnknown);
}

TEST_CASE("a box that moves away is cleared by the rays that now pass through it") {
  const auto k = d435();
  const auto cam = camera_pose(0, 0, 0);
  ObstacleLayer layer(empty_map(), {}, true);
  const auto with_box = render(k, cam, {{{1.0, -0.1, 0.0}, {1.2, 0.1, 0.2}}});
  layer.update(view(with_box, k.width, k.height), k, cam, {0, 0});
  REQUIRE(layer.grid().at(cell(layer.grid(), 1.02, 0.0)) == cost::kLethal);
  const auto moved = render(k, cam, {{{2.5, 1.0, 0.0}, {2.7, 1.2, 0.2}}});
  layer.update(view(moved, k.width, k.height), k, cam, {0, 0});
  CHECK(layer.grid().at(cell(layer.grid(), 1.02, 0.0)) == cost::kFree);
  CHECK(layer.grid().at(cell(layer.grid(), 2.52, 1.1)) == cost::kLethal);
  CHECK(layer.last_stats().cleared > 0);
}

TEST_CASE("points above the height band, below it, beyond range or without data do not mark") {
  const auto k = d435();
  const auto cam = camera_pose(0, 0, 0);
  ObstacleLayer layer(empty_map(), {}, true);
  // A "table top" 0.4-0.45 m up: above max_obstacle_height 0.25.
  const auto table = render(k, cam, {{{0.8, -0.5, 0.4}, {1.6, 0.5, 0.45}}});
  layer.update(view(table, k.width, k.height), k, cam, {0, 0});
  for (auto c : layer.grid().cells) CHECK(c != cost::kLethal);
  // A box at 5 m: beyond max_range 4 m; and an all-zero image.
  const auto far = render(k, cam, {{{5.0, -0.2, 0.0}, {5.2, 0.2, 0.2}}});
  layer.update(view(far, k.width, k.height), k, cam, {0, 0});
  const std::vector<std::uint16_t> none(static_cast<std::size_t>(k.width * k.height), 0);
  const CellBox nothing = layer.update(view(none, k.width, k.height), k, cam, {0, 0});
  CHECK(nothing.empty());
  CHECK(layer.last_stats().points == 0);
  for (auto c : layer.grid().cells) CHECK(c != cost::kLethal);
}

TEST_CASE("marking and clearing stay inside the window around the robot") {
  const auto k = d435();
  const auto cam = camera_pose(0, 0, 0);
  ObstacleParams p;
  p.window = 1.0;
  ObstacleLayer layer(empty_map(), p, true);
  const auto mm = render(k, cam, {{{1.5, -0.1, 0.0}, {1.7, 0.1, 0.2}}});
  layer.update(view(mm, k.width, k.height), k, cam, {0, 0});
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) {
      double wx, wy;
      layer.grid().cell_to_world({x, y}, wx, wy);
      if (std::abs(wx) > 1.06 || std::abs(wy) > 1.06) CHECK(layer.grid().at({x, y}) == cost::kUnknown);
    }
}

TEST_CASE("layers: depth obstacles over the static map, inflated, re-inflated only where they change") {
  Costmap static_map(200, 200, 0.05, -5.0, -5.0, cost::kFree);
  for (int y = 0; y < 200; ++y) static_map.at({150, y}) = cost::kLethal;  // a wall at x = 2.5 m
  CostmapLayers layers(static_map, {});
  const Cell wall_side = cell(static_map, 2.45, 0.0);
  CHECK(layers.costmap().at(wall_side) == cost::kInscribed);
  const auto k = d435();
  const auto cam = camera_pose(0, 0, 0);
  const auto mm = render(k, cam, {{{1.0, -0.1, 0.0}, {1.2, 0.1, 0.2}}});
  const CellBox changed = layers.add_depth(view(mm, k.width, k.height), k, cam, {0, 0});
  CHECK_FALSE(changed.empty());
  CHECK(layers.costmap().at(cell(static_map, 1.02, 0.0)) == cost::kLethal);
  CHECK(layers.costmap().at(cell(static_map, 0.9, 0.0)) == cost::kInscribed);  // 0.1 m from the face
  CHECK(layers.costmap().at(wall_side) == cost::kInscribed);                   // static wall kept
  // Equal to inflating the combined layers from scratch.
  Costmap combined = static_map;
  for (std::size_t i = 0; i < combined.size(); ++i)
    if (layers.obstacles().grid().cells[i] != cost::kUnknown)
      combined.cells[i] = std::max(combined.cells[i], layers.obstacles().grid().cells[i]);
  Inflator inflator({}, 0.05);
  Costmap full;
  inflator.inflate(combined, full);
  CHECK(full.cells == layers.costmap().cells);
}

TEST_CASE("depth images are validated before use") {
  const auto k = d435();
  std::vector<std::uint16_t> mm(static_cast<std::size_t>(k.width * k.height), 1000);
  DepthImage d = view(mm, k.width, k.height);
  CHECK(validate_depth(d, mm.size() * 2, k).empty());
  CHECK_THAT(validate_depth(d, mm.size(), k), Catch::Contains("bytes"));
  d.step = 100;
  CHECK_THAT(validate_depth(d, mm.size() * 2, k), Catch::Contains("step 100"));
  d = view(mm, k.width, k.height);
  auto k2 = k;
  k2.width = 848;
  CHECK_THAT(validate_depth(d, mm.size() * 2, k2), Catch::Contains("camera_info is 848"));
  k2 = k;
  k2.fx = 0;
  CHECK_THAT(validate_depth(d, mm.size() * 2, k2), Catch::Contains("focal"));
  // 32FC1: NaN and inf carry no data.
  std::vector<float> f = {1.5f, NAN, INFINITY, -1.0f};
  DepthImage df{4, 1, 16, DepthEncoding::k32FC1, reinterpret_cast<const std::uint8_t*>(f.data()), 1.0, false};
  CHECK(df.depth(0, 0) == Approx(1.5));
  CHECK(df.depth(1, 0) == 0.0);
  CHECK(df.depth(2, 0) == 0.0);
  CHECK(df.depth(3, 0) == 0.0);
}

TEST_CASE("hysteresis: a cell needs mark_frames marking frames in a row to turn lethal, clear_frames to clear") {
  const auto k = d435();
  const auto cam = camera_pose(0, 0, 0);
  ObstacleParams p;
  p.mark_frames = 2;
  p.clear_frames = 3;
  ObstacleLayer layer(empty_map(), p, true);
  const auto with_box = render(k, cam, {{{1.0, -0.1, 0.0}, {1.2, 0.1, 0.2}}});
  const auto without = render(k, cam, {});
  const Cell face = cell(layer.grid(), 1.02, 0.0);
  auto seen = [&](const std::vector<std::uint16_t>& mm) { layer.update(view(mm, k.width, k.height), k, cam, {0, 0}); };
  seen(with_box);
  CHECK(layer.grid().at(face) == cost::kUnknown);  // one frame is not enough
  seen(without);                                   // a miss breaks the run (and is only 1 of 3 clears)
  seen(with_box);
  CHECK(layer.grid().at(face) == cost::kUnknown);
  seen(with_box);
  REQUIRE(layer.grid().at(face) == cost::kLethal);  // two in a row
  seen(without);
  seen(without);
  CHECK(layer.grid().at(face) == cost::kLethal);  // two clears: still there
  seen(with_box);                                 // a mark resets the clearing run
  seen(without);
  seen(without);
  CHECK(layer.grid().at(face) == cost::kLethal);
  seen(without);
  CHECK(layer.grid().at(face) == cost::kFree);  // three in a row
}

TEST_CASE("static_match_distance: points at a known wall mark nothing new, a new box still marks") {
  // The wall's face at x = 2.5 m lies on a cell boundary, as the simulator's walls do; seen 2 mm
  // short (depth rounding, noise), its points fall into the free cells in front of it.
  Costmap static_map(200, 200, 0.05, -5.0, -5.0, cost::kFree);
  for (int y = 0; y < 200; ++y)
    for (int x = 150; x < 154; ++x) static_map.at({x, y}) = cost::kLethal;
  const auto k = d435();
  const auto cam = camera_pose(0, 0, 0);
  const Box wall{{2.498, -5.0, 0.0}, {2.7, 5.0, 0.5}}, box{{1.0, -0.1, 0.0}, {1.2, 0.1, 0.2}};
  auto in_front_of_wall_marked = [&](const CostmapLayers& l) {
    int n = 0;
    for (int y = 0; y < 200; ++y) n += l.obstacles().grid().at({149, y}) == cost::kLethal;
    return n;
  };
  const auto mm = render(k, cam, {wall, box});
  LayersParams plain;
  CostmapLayers without(static_map, plain);
  without.add_depth(view(mm, k.width, k.height), k, cam, {0, 0});
  LayersParams matched;
  matched.static_match_distance = 0.05;
  CostmapLayers with(static_map, matched);
  with.add_depth(view(mm, k.width, k.height), k, cam, {0, 0});
  // Without matching some wall points fall into the free cells in front of the face (rounding);
  // with it none of those cells is marked, and the box is found as before.
  CHECK(in_front_of_wall_marked(without) > 10);
  CHECK(in_front_of_wall_marked(with) == 0);
  CHECK(with.costmap().at(cell(static_map, 1.02, 0.0)) == cost::kLethal);
  CHECK(without.costmap().at(cell(static_map, 1.02, 0.0)) == cost::kLethal);
}
