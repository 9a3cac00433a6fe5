// The recorded frames of shared/depth go through the costmap core without
// error, with the valid-pixel share and depth range its README states.
#include <catch2/catch.hpp>

#include "../planner_core/shared_data.hpp"
#include "../sim_world/synthetic_depth.hpp"
#include "alphanav/costmap_2d/costmap_layers.hpp"
#include "alphanav/map_io/map_io.hpp"

using namespace alphanav;

TEST_CASE("recorded depth frames give plausible points and obstacles") {
  struct Frame {
    const char* file;
    double scale, valid, zmin, zmax;  // README: valid share, z range [m]
    costmap_2d::PinholeIntrinsics k;
  };
  const costmap_2d::PinholeIntrinsics primesense{640, 480, 525, 525, 319.5, 239.5};
  const Frame frames[] = {
      {"open3d_redwood_livingroom1_depth_00000.png", 0.001, 0.870, 0.955, 2.702, primesense},
      {"open3d_redwood_livingroom1_depth_00004.png", 0.001, 0.876, 1.052, 2.702, primesense},
      {"open3d_tum_depth.png", 0.0002, 0.808, 1.464, 9.331, primesense},
      // Intrinsics not recorded (README): only for robustness, never metric checks.
      {"cwipc_rs_d4xx_depth_1703695509622.png", 0.001, 0.931, 0.370, 8.795, {640, 480, 580, 580, 320, 240}},
  };
  for (const auto& f : frames) {
    DYNAMIC_SECTION(f.file) {
      REQUIRE_SHARED(std::string("depth/") + f.file);
      const auto img = map_io::read_png16(shared_path(std::string("depth/") + f.file));
      REQUIRE(img.width == 640);
      REQUIRE(img.height == 480);
      std::size_t valid = 0;
      double zmin = 1e9, zmax = 0;
      for (auto p : img.pixels)
        if (p) {
          ++valid;
          zmin = std::min(zmin, p * f.scale);
          zmax = std::max(zmax, p * f.scale);
        }
      CHECK(static_cast<double>(valid) / static_cast<double>(img.pixels.size()) == Approx(f.valid).margin(0.001));
      CHECK(zmin == Approx(f.zmin).margin(0.001));
      CHECK(zmax == Approx(f.zmax).margin(0.001));

      costmap_2d::LayersParams p;
      p.obstacles.pixel_stride = 1;
      p.obstacles.max_range = 10.0;
      p.obstacles.window = 10.0;
      costmap_2d::CostmapLayers layers(planner_core::Costmap(400, 400, 0.05, -10, -10, 255), p);
      auto view = testing::view(img.pixels, img.width, img.height);
      view.depth_scale = f.scale;
      REQUIRE(costmap_2d::validate_depth(view, img.pixels.size() * 2, f.k).empty());
      const auto changed = layers.add_depth(view, f.k, testing::camera_pose(0, 0, 0), {0, 0});
      const auto& s = layers.obstacles().last_stats();
      CHECK(s.points == valid);  // every valid pixel is within [min_range, ∞) here
      CHECK(s.cleared > 0);      // the rays cross free space
      CHECK(s.obstacle_points > 0);
      CHECK(s.marked > 0);
      CHECK_FALSE(changed.empty());
    }
  }
}
