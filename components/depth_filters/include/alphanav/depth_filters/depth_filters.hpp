// The depth post-processing RealSense users know from librealsense, on 16-bit
// depth frames (raw units, 0 = no data), named as realsense-ros names the
// filters and their options, all off by default as realsense-ros ships them:
//   decimation_filter  every n×n block becomes the median of its valid pixels
//                      (the frame and its intrinsics shrink n times)
//   disparity_filter   the spatial and temporal filters work on disparity
//                      (1/32 px, librealsense's units) instead of depth and the
//                      result is turned back into depth: stereo noise is the same
//                      in disparity at every range, so one delta fits near and far
//   spatial_filter     edge-preserving smoothing (librealsense's domain
//                      transform: a recursive filter along rows and columns that
//                      stops at steps over filter_smooth_delta), then hole filling
//   temporal_filter    smoothing over the frames before, and persistence (holes_fill):
//                      a pixel missing now keeps its last value if it was valid often enough
//   speckle_filter     blobs of at most max_size pixels, whose neighbours differ
//                      by at most max_diff, are removed (cv::filterSpeckles' rule)
// Applied in that order (librealsense's recommended chain). Uses OpenCV (core, imgproc); no DDS.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "alphanav/costmap_2d/camera_model.hpp"

namespace alphanav::depth_filters {

struct DecimationParams {
  bool enable = false;
  int filter_magnitude = 2;  ///< [px] block side, 2..8
};
struct DisparityParams {
  bool enable = false;
  double baseline = 0.05;      ///< [m] between the stereo imagers (D435: 50 mm)
  double depth_scale = 0.001;  ///< [m] per unit of the 16-bit depth
};
struct SpatialParams {
  bool enable = false;
  int filter_magnitude = 2;          ///< passes, 1..5
  double filter_smooth_alpha = 0.5;  ///< weight of the pixel itself, 0.25..1
  int filter_smooth_delta = 20;      ///< [depth units; 1/32 px with disparity] a larger step is an edge, 1..50
  int holes_fill = 0;                ///< [px] zeros filled from the left up to this wide (0: none; 1..16)
};
struct TemporalParams {
  bool enable = false;
  double filter_smooth_alpha = 0.4;  ///< weight of the new frame, 0..1
  int filter_smooth_delta = 20;      ///< [depth units; 1/32 px with disparity] a larger change is not smoothed, 1..100
  int holes_fill =
      3;  ///< persistence: a missing pixel keeps its last value if valid in this many of the last 8 frames (0: off)
};
struct SpeckleParams {
  bool enable = false;
  int max_size = 100;  ///< [px] blobs of at most this many pixels go
  int max_diff = 50;   ///< [raw units] neighbours within this are one blob
};

struct FilterParams {
  DecimationParams decimation;
  DisparityParams disparity;
  SpatialParams spatial;
  TemporalParams temporal;
  SpeckleParams speckle;
  bool any() const { return decimation.enable || spatial.enable || temporal.enable || speckle.enable; }
};

/// A filtered frame: row-major 16-bit depth and the intrinsics that go with it.
struct FilteredDepth {
  std::vector<std::uint16_t> data;
  int width = 0, height = 0;  ///< [px]
  costmap_2d::PinholeIntrinsics k;
};

/// The speckle filter's working memory, kept from frame to frame (a fresh
/// 640×480 flood fill's buffers cost more in page faults than the fill).
struct SpeckleScratch {
  struct Pixel {
    int u, v;  ///< [px]
  };
  std::vector<std::uint8_t> seen;
  std::vector<Pixel> stack, region;
};

/// One camera's filter chain: the temporal filter remembers the frames before,
/// so one chain per stream. Not synchronized.
class FilterChain {
 public:
  explicit FilterChain(FilterParams params);
  /// `data`: `height` rows of `width` pixels, `step` bytes apart, little endian.
  FilteredDepth apply(const std::uint8_t* data, int width, int height, std::size_t step,
                      const costmap_2d::PinholeIntrinsics& k);
  /// Forgets the frames before (a new stream, another size).
  void reset();
  const FilterParams& params() const { return params_; }

 private:
  FilterParams params_;
  std::vector<float> previous_;        // the temporal filter's last output
  std::vector<std::uint8_t> history_;  // per pixel: a bit per frame of the last 8, set when valid
  int history_width_ = 0, history_height_ = 0;
  SpeckleScratch speckle_scratch_;
};

/// What a 16-bit frame holds: for the recorded-frame check.
struct DepthStats {
  double valid_share = 0;       ///< of all pixels
  double z_min = 0, z_max = 0;  ///< [raw units] over the valid ones
};
DepthStats depth_stats(const std::vector<std::uint16_t>& data);

}  // namespace alphanav::depth_filters
