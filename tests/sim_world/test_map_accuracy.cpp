// Map accuracy inside the observed area (the run report's map_accuracy).
#include <catch2/catch.hpp>

#include "alphanav/sim_world/map_accuracy.hpp"

using namespace alphanav::planner_core;
using namespace alphanav::sim_world;

namespace {
Costmap room() {
  Costmap m(40, 40, 0.05, 0.0, 0.0);
  for (int i = 0; i < 40; ++i) m.at({i, 0}) = m.at({i, 39}) = m.at({0, i}) = m.at({39, i}) = cost::kLethal;
  for (int y = 18; y < 22; ++y) m.at({30, y}) = cost::kLethal;  // a post 1.5 m ahead of the robot
  return m;
}
}  // namespace

TEST_CASE("the observed area is what a camera sees up to the first obstacle") {
  const Costmap truth = room();
  const auto seen = observed_cells(truth, {{0.5, 1.0, 0.0}}, 1.0, 3.0);
  CHECK(seen[truth.index({20, 20})]);        // in front
  CHECK(seen[truth.index({30, 20})]);        // the post's face itself
  CHECK_FALSE(seen[truth.index({33, 20})]);  // behind the post
  CHECK_FALSE(seen[truth.index({5, 35})]);   // outside the field of view
  CHECK_FALSE(seen[truth.index({2, 20})]);   // behind the camera
}

TEST_CASE("precision and recall count only observed cells") {
  const Costmap truth = room();
  std::vector<std::uint8_t> observed(truth.size(), 0);
  for (int y = 15; y < 25; ++y)
    for (int x = 25; x < 35; ++x) observed[truth.index({x, y})] = 1;
  Costmap seen = truth;  // a perfect map
  auto a = map_accuracy(truth, seen, observed);
  CHECK(a.observed == 100);
  CHECK(a.true_obstacles == 4);
  CHECK(a.precision == 1.0);
  CHECK(a.recall == 1.0);
  seen.at({30, 18}) = cost::kFree;    // one post cell missed
  seen.at({26, 20}) = cost::kLethal;  // one phantom obstacle
  seen.at({10, 10}) = cost::kLethal;  // a phantom outside the observed area: ignored
  a = map_accuracy(truth, seen, observed);
  CHECK(a.recall == Approx(3.0 / 4.0));
  CHECK(a.precision == Approx(3.0 / 4.0));
  CHECK_THROWS_AS(map_accuracy(truth, seen, std::vector<std::uint8_t>(3, 1)), std::invalid_argument);
}
