// alphanav bench filters: what the depth filters (librealsense's, as
// costmap_builder has them) cost and buy.
// - quality: boxes and thin legs at 1, 2 and 3 m rendered with the
//   simulator's D435 noise (σ = z²·0.08/(f·0.05), 2 % dropouts), 20 frames
//   each into the costmap layers without and with the filter chain: precision
//   and recall of lethal cells against the rasterized truth (map_accuracy),
//   and the flicker of a still camera's costmap from frame to frame
// - time: the chain per frame at 640×480 and 848×480
// - recorded: the frames of ../shared/depth before and after (valid share,
//   z range, time)
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <random>
#include <sstream>

#include "alphanav/costmap_2d/costmap_layers.hpp"
#include "alphanav/depth_filters/depth_filters.hpp"
#include "alphanav/json/json_writer.hpp"
#include "alphanav/map_io/map_io.hpp"
#include "alphanav/sim_world/depth_render.hpp"
#include "alphanav/sim_world/map_accuracy.hpp"
#include "bench_support.hpp"
#include "commands.hpp"
#include "options.hpp"

namespace alphanav::cli {
namespace {

using namespace costmap_2d;
using planner_core::Costmap;
namespace cost = planner_core::cost;

// The chain the figures use, librealsense's recommended one: decimation by 2,
// then spatial (with small holes filled) and temporal on disparity, then
// speckle (on the smaller image: 25 px).
depth_filters::FilterParams chain_params(const std::string& which) {
  const auto on = [&](const char* f) {
    return ("," + which + ",").find("," + std::string(f) + ",") != std::string::npos;
  };
  depth_filters::FilterParams p;
  p.decimation.enable = on("decimation");
  p.decimation.filter_magnitude = 2;
  p.speckle.max_size = p.decimation.enable ? 25 : 100;
  p.disparity.enable = on("disparity");
  p.spatial.enable = on("spatial");
  p.spatial.holes_fill = 2;
  p.temporal.enable = on("temporal");
  p.speckle.enable = on("speckle");
  return p;
}
// --filters: which of them (a comma list); the figures are per combination.
std::string g_filters = "decimation,disparity,spatial,temporal,speckle";

// A scene at distance d [m] ahead of a robot at the origin facing +x: a box
// face and two thin legs (2 cm square, as a chair's), all 30 cm high.
// Faces 13 mm inside a 5 cm cell, not on a cell boundary, where the
// evaluation would turn on rounding rather than on the depth.
std::vector<sim_world::Box> scene(double d) {
  const double e = 0.013;
  return {{{d + e, -0.35 + e, 0}, {d + 0.2 + e, -0.05 + e, 0.3}},
          {{d + e, 0.15 + e, 0}, {d + 0.02 + e, 0.17 + e, 0.3}},
          {{d + e, 0.35 + e, 0}, {d + 0.02 + e, 0.37 + e, 0.3}}};
}

Costmap truth_of(const std::vector<sim_world::Box>& boxes, const Costmap& like) {
  Costmap t = like;
  std::fill(t.cells.begin(), t.cells.end(), cost::kFree);
  for (int y = 0; y < t.height; ++y)
    for (int x = 0; x < t.width; ++x) {
      const double wx = t.origin_x + (x + 0.5) * t.resolution, wy = t.origin_y + (y + 0.5) * t.resolution;
      for (const auto& b : boxes)
        if (wx >= b.min.x() - t.resolution / 2 && wx <= b.max.x() + t.resolution / 2 &&
            wy >= b.min.y() - t.resolution / 2 && wy <= b.max.y() + t.resolution / 2)
          t.cells[static_cast<std::size_t>(y * t.width + x)] = cost::kLethal;
    }
  return t;
}

struct Quality {
  double precision, recall;
  std::size_t lethal;
  // Flicker, from a still camera after the first 5 frames: how many frames
  // changed the inflated costmap (each would turn a reuse into a replan) and
  // how many lethal cells flipped per frame on average.
  int changed_frames = 0, compared_frames = 0;
  double flipped_per_frame = 0;
};

Quality run_scene(double d, bool filtered, int frames, std::uint32_t seed) {
  const PinholeIntrinsics k = sim_world::d435();
  const Eigen::Isometry3d cam = camera_pose(0, 0, 0);
  const auto boxes = scene(d);
  const auto exact = sim_world::render(k, cam, boxes);
  LayersParams params;
  params.obstacles.max_range = 4.0;
  // The same rays either way: a decimated image already is every 2nd pixel, as pixel_stride 2 takes.
  if (filtered && chain_params(g_filters).decimation.enable) params.obstacles.pixel_stride = 1;
  CostmapLayers layers(Costmap(120, 100, 0.05, -1.0, -2.5, cost::kUnknown), params);
  depth_filters::FilterChain chain(chain_params(g_filters));
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<std::uint16_t> noisy(exact.size());
  Costmap before_costmap, before_obstacles;
  std::size_t flipped = 0;
  int changed = 0, compared = 0;
  for (int f = 0; f < frames; ++f) {
    for (std::size_t i = 0; i < exact.size(); ++i) {
      double z = exact[i] * 0.001;
      if (z > 0) z += gauss(rng) * z * z * 0.08 / (k.fx * 0.05);
      noisy[i] = z <= 0 || uni(rng) < 0.02 ? 0 : static_cast<std::uint16_t>(std::lround(z * 1000));
    }
    if (filtered) {
      const auto out = chain.apply(reinterpret_cast<const std::uint8_t*>(noisy.data()), k.width, k.height,
                                   static_cast<std::size_t>(k.width) * 2, k);
      layers.add_depth(depth_view(out.data, out.width, out.height), out.k, cam, {0, 0});
    } else {
      layers.add_depth(depth_view(noisy, k.width, k.height), k, cam, {0, 0});
    }
    const Costmap& obstacles = layers.obstacles().grid();
    if (f >= 5) {
      ++compared;
      if (layers.costmap().cells != before_costmap.cells) ++changed;
      for (std::size_t i = 0; i < obstacles.cells.size(); ++i)
        flipped += (obstacles.cells[i] == cost::kLethal) != (before_obstacles.cells[i] == cost::kLethal);
    }
    before_costmap = layers.costmap();
    before_obstacles = obstacles;
  }
  const Costmap& seen = layers.obstacles().grid();  // the marked obstacles, before inflation
  const Costmap truth = truth_of(boxes, seen);
  const auto observed = sim_world::observed_cells(truth, {{0.1, 0, 0}}, 2 * std::atan(k.width / (2 * k.fx)), 4.0);
  const auto acc = sim_world::map_accuracy(truth, seen, observed);
  return {acc.precision, acc.recall, acc.lethal,
          changed,       compared,   compared > 0 ? static_cast<double>(flipped) / compared : 0.0};
}

double chain_ms(const PinholeIntrinsics& k, const std::vector<std::uint16_t>& frame, int runs) {
  depth_filters::FilterChain chain(chain_params(g_filters));
  std::vector<double> us;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = BenchClock::now();
    chain.apply(reinterpret_cast<const std::uint8_t*>(frame.data()), k.width, k.height,
                static_cast<std::size_t>(k.width) * 2, k);
    us.push_back(micros(t0, BenchClock::now()));
  }
  return quantile(us, 0.5) / 1000.0;
}

}  // namespace

int bench_filters(const Args& args) {
  const Options o(args, {"--shared", "--frames", "--runs", "--filters"}, {"--json"});
  g_filters = o.get("--filters", g_filters);
  {
    std::stringstream list(g_filters);
    for (std::string f; std::getline(list, f, ',');)
      if (f != "decimation" && f != "disparity" && f != "spatial" && f != "temporal" && f != "speckle")
        throw UsageError("--filters: '" + f + "' is not one of decimation, disparity, spatial, temporal, speckle");
  }
  const std::string shared = o.get("--shared", std::string(ALPHANAV_DEFAULT_SHARED_DIR));
  const int frames = static_cast<int>(o.integer("--frames", 20));
  const int runs = static_cast<int>(o.integer("--runs", 50));
  if (frames < 1 || runs < 1) throw UsageError("--frames and --runs must be >= 1");
  json::JsonWriter j(std::cout);
  j.begin_object().key("quality").begin_array();
  for (const double d : {1.0, 2.0, 3.0}) {
    const Quality raw = run_scene(d, false, frames, 11), fil = run_scene(d, true, frames, 11);
    j.begin_object()
        .field("distance_m", d)
        .field("precision_raw", raw.precision)
        .field("recall_raw", raw.recall)
        .field("lethal_raw", raw.lethal)
        .field("precision_filtered", fil.precision)
        .field("recall_filtered", fil.recall)
        .field("lethal_filtered", fil.lethal)
        .field("compared_frames", raw.compared_frames)
        .field("changed_frames_raw", raw.changed_frames)
        .field("changed_frames_filtered", fil.changed_frames)
        .field("flipped_cells_per_frame_raw", raw.flipped_per_frame)
        .field("flipped_cells_per_frame_filtered", fil.flipped_per_frame)
        .end_object();
  }
  j.end_array().key("time").begin_array();
  const PinholeIntrinsics k848{848, 480, 426.0, 426.0, 424.0, 240.0};
  for (const auto& k : {sim_world::d435(), k848}) {
    const auto frame = sim_world::render(k, camera_pose(0, 0, 0), scene(1.5));
    j.begin_object()
        .field("width", k.width)
        .field("height", k.height)
        .field("chain_ms_p50", chain_ms(k, frame, runs))
        .end_object();
  }
  j.end_array().key("recorded").begin_array();
  for (const char* file : {"open3d_redwood_livingroom1_depth_00000.png", "open3d_redwood_livingroom1_depth_00004.png",
                           "open3d_tum_depth.png", "cwipc_rs_d4xx_depth_1703695509622.png"}) {
    const std::string path = shared + "/depth/" + file;
    if (!std::filesystem::exists(path)) continue;
    const auto img = map_io::read_png16(path);
    const PinholeIntrinsics k{img.width, img.height, 525, 525, 319.5, 239.5};
    depth_filters::FilterChain chain(chain_params(g_filters));
    const auto out = chain.apply(reinterpret_cast<const std::uint8_t*>(img.pixels.data()), img.width, img.height,
                                 static_cast<std::size_t>(img.width) * 2, k);
    const auto before = depth_filters::depth_stats(img.pixels), after = depth_filters::depth_stats(out.data);
    j.begin_object()
        .field("file", file)
        .field("valid_before", before.valid_share)
        .field("valid_after", after.valid_share)
        .field("z_min_before", before.z_min)
        .field("z_max_before", before.z_max)
        .field("z_min_after", after.z_min)
        .field("z_max_after", after.z_max)
        .field("chain_ms_p50", chain_ms(k, img.pixels, runs))
        .end_object();
  }
  j.end_array().end_object();
  std::cout << "\n";
  return 0;
}

}  // namespace alphanav::cli
