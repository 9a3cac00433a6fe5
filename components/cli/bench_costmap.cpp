// alphanav bench costmap: per-frame costmap update time (back-projection,
// marking, ray-traced clearing, windowed re-inflation) for synthetic D435
// frames at 640x480 and 848x480 and the recorded frames of shared/depth, plus
// a full inflation of the Nav2 maps; or, with --bag, every depth frame of a bag.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <sensor_msgs/msg/CameraInfoPubSubTypes.h>
#include <sensor_msgs/msg/ImagePubSubTypes.h>

#include <cstring>

#include "alphanav/bag/bag.hpp"
#include "alphanav/costmap_2d/costmap_layers.hpp"
#include "alphanav/json/json_writer.hpp"
#include "alphanav/map_io/map_io.hpp"
#include "alphanav/sim_world/depth_render.hpp"
#include "bench_support.hpp"
#include "commands.hpp"

namespace alphanav::cli {

using json::JsonWriter;

using namespace planner_core;
using namespace costmap_2d;
using namespace sim_world;

namespace {

struct Case {
  std::string name;
  int width, height;
  std::vector<double> us;
};

// Alternates between frames so that every update has something to change.
Case time_frames(const std::string& name, const PinholeIntrinsics& k,
                 const std::vector<std::vector<std::uint16_t>>& frames, double scale, const LayersParams& params,
                 int iterations) {
  CostmapLayers layers(Costmap(200, 200, 0.05, -5.0, -5.0, cost::kUnknown), params);
  const Eigen::Isometry3d cam = camera_pose(0, 0, 0);
  Case c{name, k.width, k.height, {}};
  for (int i = 0; i < iterations; ++i) {
    DepthImage d = depth_view(frames[static_cast<std::size_t>(i) % frames.size()], k.width, k.height);
    d.depth_scale = scale;
    const auto t0 = BenchClock::now();
    layers.add_depth(d, k, cam, {0, 0});
    c.us.push_back(micros(t0, BenchClock::now()));
  }
  return c;
}

// A message of the bag into a typed one (fastddsgen's support reads the CDR).
template <class PubSub, class M>
bool decode(const mcap::Message& m, M& out) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(m.data.size()));
  std::memcpy(payload.data, m.data.data(), m.data.size());
  payload.length = static_cast<std::uint32_t>(m.data.size());
  try {
    return type.deserialize(&payload, &out);
  } catch (const std::exception&) {
    return false;
  }
}

// Every depth frame of a bag once, in order (16UC1 in mm, or 32FC1 in m),
// with the intrinsics of the bag's camera_info.
Case time_bag(const std::string& path, const std::string& depth_topic, const std::string& info_topic,
              const LayersParams& params) {
  bag::Reader reader(path);
  std::optional<PinholeIntrinsics> k;
  Case c{"bag " + depth_topic, 0, 0, {}};
  CostmapLayers layers(Costmap(200, 200, 0.05, -5.0, -5.0, cost::kUnknown), params);
  const Eigen::Isometry3d cam = camera_pose(0, 0, 0);
  std::size_t skipped = 0;
  reader.for_each_message([&](const mcap::Message& m, const mcap::Channel& ch) {
    if (ch.topic == info_topic && !k) {
      sensor_msgs::msg::CameraInfo info;
      if (decode<sensor_msgs::msg::CameraInfoPubSubType>(m, info))
        k = PinholeIntrinsics{static_cast<int>(info.width()),
                              static_cast<int>(info.height()),
                              info.k()[0],
                              info.k()[4],
                              info.k()[2],
                              info.k()[5]};
      return true;
    }
    if (ch.topic != depth_topic || !k) return true;
    sensor_msgs::msg::Image im;
    if (!decode<sensor_msgs::msg::ImagePubSubType>(m, im)) return ++skipped, true;
    DepthImage d;
    d.width = static_cast<int>(im.width());
    d.height = static_cast<int>(im.height());
    d.step = im.step();
    d.data = im.data().data();
    d.big_endian = im.is_bigendian() != 0;
    d.encoding = im.encoding() == "32FC1" ? DepthEncoding::k32FC1 : DepthEncoding::k16UC1;
    if (!validate_depth(d, im.data().size(), *k).empty()) return ++skipped, true;
    c.width = d.width;
    c.height = d.height;
    const auto t0 = BenchClock::now();
    layers.add_depth(d, *k, cam, {0, 0});
    c.us.push_back(micros(t0, BenchClock::now()));
    return true;
  });
  if (!k) throw UsageError(path + ": no " + info_topic + " (sensor_msgs/msg/CameraInfo) before the depth frames");
  if (c.us.empty())
    throw UsageError(path + ": no usable depth frame on " + depth_topic + " (" + std::to_string(skipped) + " skipped)");
  if (skipped > 0)
    std::fprintf(stderr, "bench costmap: %zu frames of %s skipped (not a depth image)\n", skipped, path.c_str());
  return c;
}

}  // namespace

int bench_costmap(const Args& args) {
  const Options o(args, {"--shared", "--iterations", "--stride", "--bag", "--depth-topic", "--info-topic"}, {"--json"});
  const std::string shared = o.get("--shared", std::string(ALPHANAV_DEFAULT_SHARED_DIR));
  const int iterations = static_cast<int>(o.integer("--iterations", 200));
  LayersParams params;
  params.obstacles.pixel_stride = static_cast<int>(o.integer("--stride", 2));
  if (iterations < 1 || params.obstacles.pixel_stride < 1) throw UsageError("--iterations and --stride must be >= 1");
  std::vector<Case> cases;
  if (o.has("--bag")) {
    cases.push_back(time_bag(o.get("--bag", std::string()),
                             o.get("--depth-topic", std::string("/camera/camera/depth/image_rect_raw")),
                             o.get("--info-topic", std::string("/camera/camera/depth/camera_info")), params));
  } else {
    // Synthetic: a box in front of the robot, then moved (so cells mark and clear).
    const std::vector<Box> a = {{{1.0, -0.1, 0}, {1.2, 0.1, 0.2}}, {{2.0, 1.0, 0}, {2.3, 1.4, 0.3}}};
    const std::vector<Box> b = {{{1.4, 0.3, 0}, {1.6, 0.5, 0.2}}, {{2.0, -1.0, 0}, {2.3, -0.6, 0.3}}};
    const PinholeIntrinsics k640 = d435();
    const PinholeIntrinsics k848{848, 480, 426.0, 426.0, 424.0, 240.0};  // D435 848x480, typical
    for (const auto& k : {k640, k848}) {
      const auto cam = camera_pose(0, 0, 0);
      cases.push_back(time_frames("synthetic_" + std::to_string(k.width) + "x" + std::to_string(k.height), k,
                                  {render(k, cam, a), render(k, cam, b)}, 0.001, params, iterations));
    }
    // Recorded frames (shared/depth), when present.
    const PinholeIntrinsics primesense{640, 480, 525, 525, 319.5, 239.5};
    for (const auto& [file, scale] :
         std::vector<std::pair<std::string, double>>{{"open3d_redwood_livingroom1_depth_00000.png", 0.001},
                                                     {"open3d_tum_depth.png", 0.0002},
                                                     {"cwipc_rs_d4xx_depth_1703695509622.png", 0.001}}) {
      const std::string path = shared + "/depth/" + file;
      if (!std::filesystem::exists(path)) continue;
      const auto img = map_io::read_png16(path);
      std::vector<std::uint16_t> none(img.pixels.size(), 0);
      cases.push_back(time_frames("recorded_" + file.substr(0, file.find('.')), primesense, {img.pixels, none}, scale,
                                  params, iterations));
    }
    // Full inflation of the Nav2 maps (what a new static map costs).
    for (const char* name : {"tb3_sandbox", "warehouse", "100by100_20"}) {
      const std::string yaml = shared + "/benchmarks/nav2_maps/" + name + ".yaml";
      if (!std::filesystem::exists(yaml)) continue;
      const Costmap source = map_io::to_costmap(map_io::load_occupancy_map(yaml));
      Inflator inflator(params.inflation, source.resolution);
      Costmap out;
      Case c{std::string("inflate_") + name, source.width, source.height, {}};
      for (int i = 0; i < std::max(3, iterations / 20); ++i) {
        const auto t0 = BenchClock::now();
        inflator.inflate(source, out);
        c.us.push_back(micros(t0, BenchClock::now()));
      }
      cases.push_back(c);
    }
  }  // the built-in cases

  if (o.has("--json")) {
    JsonWriter j(std::cout);
    j.begin_object().field("pixel_stride", params.obstacles.pixel_stride).key("cases").begin_array();
    for (const auto& c : cases)
      j.begin_object()
          .field("name", c.name)
          .field("width", c.width)
          .field("height", c.height)
          .field("p50_us", quantile(c.us, 0.5))
          .field("p95_us", quantile(c.us, 0.95))
          .field("max_us", quantile(c.us, 1.0))
          .field("runs", c.us.size())
          .end_object();
    j.end_array().end_object();
    std::cout << "\n";
  } else {
    std::printf("%-48s %6s %6s %10s %10s\n", "case", "width", "height", "p50 [us]", "p95 [us]");
    for (const auto& c : cases)
      std::printf("%-48s %6d %6d %10.1f %10.1f\n", c.name.c_str(), c.width, c.height, quantile(c.us, 0.5),
                  quantile(c.us, 0.95));
  }
  return 0;
}

}  // namespace alphanav::cli
