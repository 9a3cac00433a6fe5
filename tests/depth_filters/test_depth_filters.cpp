// librealsense's filters as this stack has them, on frames whose answer is
// known: the decimation's medians and intrinsics, the spatial filter smoothing
// a noisy plane and keeping an edge, hole filling, the temporal filter's
// persistence, the speckle filter; and compressedDepth coded and decoded.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "../planner_core/shared_data.hpp"
#include "alphanav/depth_filters/compressed_depth.hpp"
#include "alphanav/depth_filters/depth_filters.hpp"
#include "alphanav/map_io/map_io.hpp"

using namespace alphanav;
using namespace alphanav::depth_filters;

namespace {
const costmap_2d::PinholeIntrinsics kK{8, 8, 4.0, 4.0, 3.5, 3.5};

FilteredDepth run(FilterChain& chain, const std::vector<std::uint16_t>& img, int w, int h,
                  const costmap_2d::PinholeIntrinsics& k = kK) {
  return chain.apply(reinterpret_cast<const std::uint8_t*>(img.data()), w, h, static_cast<std::size_t>(w) * 2, k);
}

double stddev(const std::vector<std::uint16_t>& v, std::size_t from, std::size_t to) {
  double sum = 0, sq = 0;
  for (std::size_t i = from; i < to; ++i) {
    sum += v[i];
    sq += static_cast<double>(v[i]) * v[i];
  }
  const double n = static_cast<double>(to - from), mean = sum / n;
  return std::sqrt(std::max(0.0, sq / n - mean * mean));
}
}  // namespace

TEST_CASE("decimation: the median of each block's valid pixels, and intrinsics of the smaller image") {
  FilterParams p;
  p.decimation.enable = true;
  p.decimation.filter_magnitude = 2;
  FilterChain chain(p);
  std::vector<std::uint16_t> img(8 * 8, 1000);
  img[0] = 0;     // a hole in block (0,0): not counted
  img[1] = 5000;  // an outlier there: the median ignores it
  img[8] = 1002;  // block (0,0) holds 5000, 1002, 1000 → median 1002
  for (int i : {2, 3, 10, 11}) img[static_cast<std::size_t>(i)] = 0;  // block (0,1): no valid pixel
  const auto out = run(chain, img, 8, 8);
  REQUIRE(out.width == 4);
  REQUIRE(out.height == 4);
  CHECK(out.data[0] == 1002);
  CHECK(out.data[1] == 0);
  CHECK(out.data[5] == 1000);
  CHECK(out.k.width == 4);
  CHECK(out.k.fx == Approx(2.0));
  CHECK(out.k.cx == Approx((3.5 + 0.5) / 2 - 0.5));
}

TEST_CASE("spatial filter: a noisy plane gets smoother and an edge stays sharp") {
  const int w = 64, h = 32;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 6.0);
  std::vector<std::uint16_t> img(static_cast<std::size_t>(w * h));
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      img[static_cast<std::size_t>(v * w + u)] = static_cast<std::uint16_t>((u < 32 ? 1000 : 2000) + noise(rng));
  FilterParams p;
  p.spatial.enable = true;
  FilterChain chain(p);
  const auto out = run(chain, img, w, h, {w, h, 50, 50, 31.5, 15.5});
  // Row by row, the left half's spread shrinks.
  double before = 0, after = 0;
  for (int v = 0; v < h; ++v) {
    before += stddev(img, static_cast<std::size_t>(v * w), static_cast<std::size_t>(v * w + 30));
    after += stddev(out.data, static_cast<std::size_t>(v * w), static_cast<std::size_t>(v * w + 30));
  }
  CHECK(after < 0.6 * before);
  // The 1000 → 2000 step (over filter_smooth_delta) is not smeared.
  for (int v = 0; v < h; ++v) {
    CHECK(std::abs(int{out.data[static_cast<std::size_t>(v * w + 31)]} - 1000) < 30);
    CHECK(std::abs(int{out.data[static_cast<std::size_t>(v * w + 32)]} - 2000) < 30);
  }
}

TEST_CASE("spatial hole filling takes holes up to holes_fill wide from the left") {
  std::vector<std::uint16_t> img(8 * 8, 1500);
  img[2] = img[3] = 0;                                                   // row 0: a 2-pixel hole
  for (int u = 2; u < 7; ++u) img[static_cast<std::size_t>(8 + u)] = 0;  // row 1: a 5-pixel hole
  FilterParams p;
  p.spatial.enable = true;
  p.spatial.holes_fill = 2;
  FilterChain chain(p);
  const auto out = run(chain, img, 8, 8);
  CHECK(out.data[2] == 1500);
  CHECK(out.data[3] == 1500);
  CHECK(out.data[8 + 4] == 0);
}

TEST_CASE("temporal filter: persistence fills a pixel that was valid often enough, smoothing follows slowly") {
  FilterParams p;
  p.temporal.enable = true;
  p.temporal.holes_fill = 2;
  p.temporal.filter_smooth_alpha = 0.5;
  FilterChain chain(p);
  std::vector<std::uint16_t> img(8 * 8, 1000);
  run(chain, img, 8, 8);
  run(chain, img, 8, 8);
  img[9] = 0;      // missing now, valid in the last 2 frames
  img[10] = 1010;  // a small change: smoothed
  const auto out = run(chain, img, 8, 8);
  CHECK(out.data[9] == 1000);
  CHECK(out.data[10] == 1005);
  // A pixel never seen stays missing; a new frame size starts over.
  std::vector<std::uint16_t> hole(8 * 8, 1000);
  hole[0] = 0;
  FilterChain fresh(p);
  CHECK(run(fresh, hole, 8, 8).data[0] == 0);
}

TEST_CASE("disparity domain: one delta smooths stereo noise far away, where depth's delta sees only edges") {
  // A D435-like plane at 3 m: stereo noise is 0.08 px of disparity, so about
  // 37 mm of depth at 3 m, more than the temporal filter's 20-unit delta in depth.
  const int w = 64, h = 48;
  const costmap_2d::PinholeIntrinsics k{w, h, 385.0, 385.0, 31.5, 23.5};
  const double fb = 385.0 * 0.05;  // [px·m]
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.08);
  std::vector<std::vector<std::uint16_t>> frames(12, std::vector<std::uint16_t>(static_cast<std::size_t>(w * h)));
  for (auto& f : frames)
    for (auto& z : f) z = static_cast<std::uint16_t>(std::lround(1000.0 * fb / (fb / 3.0 + noise(rng))));
  const auto last_frame_spread = [&](bool disparity) {
    FilterParams p;
    p.temporal.enable = true;
    p.disparity.enable = disparity;
    FilterChain chain(p);
    FilteredDepth out;
    for (const auto& f : frames) out = run(chain, f, w, h, k);
    return stddev(out.data, 0, out.data.size());
  };
  const double raw = stddev(frames.back(), 0, frames.back().size());
  CHECK(raw > 30);
  CHECK(last_frame_spread(false) > 0.8 * raw);  // depth: most differences exceed the delta
  CHECK(last_frame_spread(true) < 0.6 * raw);   // disparity: smoothed over the frames
  // Nothing to smooth: depth → disparity → depth returns each value to within a unit.
  FilterParams p;
  p.disparity.enable = p.temporal.enable = true;
  FilterChain once(p);
  const auto out = run(once, frames[0], w, h, k);
  for (std::size_t i = 0; i < out.data.size(); ++i) REQUIRE(std::abs(int{out.data[i]} - int{frames[0][i]}) <= 1);
}

TEST_CASE("speckle filter: small blobs go, large regions stay") {
  const int w = 32, h = 32;
  std::vector<std::uint16_t> img(static_cast<std::size_t>(w * h), 2000);
  for (int v = 10; v < 13; ++v)
    for (int u = 10; u < 13; ++u) img[static_cast<std::size_t>(v * w + u)] = 600;  // a 9-pixel speckle
  FilterParams p;
  p.speckle.enable = true;
  p.speckle.max_size = 20;
  p.speckle.max_diff = 50;
  FilterChain chain(p);
  const auto out = run(chain, img, w, h, {w, h, 20, 20, 15.5, 15.5});
  CHECK(out.data[static_cast<std::size_t>(11 * w + 11)] == 0);
  CHECK(out.data[0] == 2000);
  CHECK(depth_stats(out.data).valid_share == Approx(1.0 - 9.0 / (w * h)));
}

TEST_CASE("speckle filter: a blob of max_size pixels goes and one of max_size + 1 stays, as cv::filterSpeckles") {
  const int w = 40, h = 8;
  std::vector<std::uint16_t> img(static_cast<std::size_t>(w * h), 0);
  for (int u = 2; u < 2 + 20; ++u) img[static_cast<std::size_t>(2 * w + u)] = 1000;  // 20 pixels in a row
  for (int u = 2; u < 2 + 21; ++u) img[static_cast<std::size_t>(5 * w + u)] = 1500;  // 21
  FilterParams p;
  p.speckle.enable = true;
  p.speckle.max_size = 20;
  p.speckle.max_diff = 50;
  FilterChain chain(p);
  for (int frame = 0; frame < 2; ++frame) {  // the second frame reuses the filter's working memory
    const auto out = run(chain, img, w, h, {w, h, 20, 20, 19.5, 3.5});
    CHECK(out.data[static_cast<std::size_t>(2 * w + 10)] == 0);
    CHECK(out.data[static_cast<std::size_t>(5 * w + 10)] == 1500);
    CHECK(depth_stats(out.data).valid_share == Approx(21.0 / (w * h)));
  }
}

TEST_CASE("compressedDepth: a 16UC1 frame coded as image_transport does and decoded back") {
  std::vector<std::uint16_t> img(64 * 48);
  for (std::size_t i = 0; i < img.size(); ++i) img[i] = static_cast<std::uint16_t>(i * 37 % 9000);
  const auto data = encode_compressed_depth(img.data(), 64, 48);
  REQUIRE(data.size() > 12);
  CHECK(std::all_of(data.begin(), data.begin() + 4, [](std::uint8_t b) { return b == 0; }));  // coding 0: PNG
  const auto back = decode_compressed_depth(kCompressedDepthFormat, data.data(), data.size());
  CHECK(back.width == 64);
  CHECK(back.height == 48);
  CHECK(back.data == img);
  CHECK(decode_compressed_depth("16UC1; compressedDepth", data.data(), data.size()).data == img);  // older string
}

TEST_CASE("compressedDepth that is not one is an error saying what it is") {
  std::vector<std::uint16_t> img(16 * 16, 1000);
  auto data = encode_compressed_depth(img.data(), 16, 16);
  CHECK_THROWS_WITH(decode_compressed_depth("jpeg", data.data(), data.size()), Catch::Contains("'jpeg'"));
  CHECK_THROWS_WITH(decode_compressed_depth("32FC1; compressedDepth png", data.data(), data.size()),
                    Catch::Contains("only 16UC1"));
  CHECK_THROWS_WITH(decode_compressed_depth(kCompressedDepthFormat, data.data(), 10),
                    Catch::Contains("12-byte header"));
  auto broken = data;
  for (std::size_t i = 20; i < broken.size(); ++i) broken[i] = 0x5A;
  CHECK_THROWS_WITH(decode_compressed_depth(kCompressedDepthFormat, broken.data(), broken.size()),
                    Catch::Contains("does not decode"));
  auto rvl = data;
  rvl[0] = 1;
  CHECK_THROWS_WITH(decode_compressed_depth(kCompressedDepthFormat, rvl.data(), rvl.size()),
                    Catch::Contains("coding 1"));
}

TEST_CASE("the recorded frames through the filter chain keep their range and lose their speckles") {
  for (const char* file : {"open3d_redwood_livingroom1_depth_00000.png", "cwipc_rs_d4xx_depth_1703695509622.png"}) {
    DYNAMIC_SECTION(file) {
      REQUIRE_SHARED(std::string("depth/") + file);
      const auto img = map_io::read_png16(shared_path(std::string("depth/") + file));
      FilterParams p;
      p.spatial.enable = true;
      p.spatial.holes_fill = 2;
      p.speckle.enable = true;
      FilterChain chain(p);
      const auto before = depth_stats(img.pixels);
      const auto out = run(chain, img.pixels, img.width, img.height, {img.width, img.height, 525, 525, 319.5, 239.5});
      const auto after = depth_stats(out.data);
      INFO("valid " << before.valid_share << " -> " << after.valid_share << ", z " << before.z_min << ".."
                    << before.z_max << " -> " << after.z_min << ".." << after.z_max);
      CHECK(after.valid_share > before.valid_share - 0.05);  // speckles go, small holes fill
      CHECK(after.z_min >= before.z_min - 1);
      CHECK(after.z_max <= before.z_max + 1);
    }
  }
}
