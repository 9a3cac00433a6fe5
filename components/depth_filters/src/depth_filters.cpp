#include "alphanav/depth_filters/depth_filters.hpp"

#include <opencv2/core.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace alphanav::depth_filters {
namespace {

cv::Mat_<std::uint16_t> to_mat(const std::uint8_t* data, int w, int h, std::size_t step) {
  cv::Mat_<std::uint16_t> m(h, w);
  for (int v = 0; v < h; ++v)
    std::memcpy(m.ptr(v), data + static_cast<std::size_t>(v) * step, static_cast<std::size_t>(w) * 2);
  return m;
}

// Median of the valid (non-zero) pixels of each n×n block; 0 when a block has none.
cv::Mat_<std::uint16_t> decimate(const cv::Mat_<std::uint16_t>& in, int n) {
  cv::Mat_<std::uint16_t> out(in.rows / n, in.cols / n);
  std::vector<std::uint16_t> block;
  block.reserve(static_cast<std::size_t>(n * n));
  for (int v = 0; v < out.rows; ++v)
    for (int u = 0; u < out.cols; ++u) {
      block.clear();
      for (int dv = 0; dv < n; ++dv) {
        const std::uint16_t* row = in.ptr<std::uint16_t>(v * n + dv) + u * n;
        for (int du = 0; du < n; ++du)
          if (row[du] != 0) block.push_back(row[du]);
      }
      if (block.empty()) {
        out(v, u) = 0;
        continue;
      }
      auto mid = block.begin() + static_cast<std::ptrdiff_t>(block.size() / 2);
      std::nth_element(block.begin(), mid, block.end());
      out(v, u) = *mid;
    }
  return out;
}

// One recursive pass down the columns and back up, a row at a time (row-major:
// cache-friendly, and the inner loop over a row vectorizes): a valid value takes
// alpha of itself and 1-alpha of the one before, unless they differ by more than
// delta (an edge) or the one before is missing. The rows get the same pass on
// the transposed image, which costs two transposes instead of a serial
// recursion along every row.
void smooth_columns(cv::Mat_<float>& m, float alpha, float delta) {
  const int w = m.cols;
  // __restrict and & (not &&): two distinct rows, every lane computed, so the loop vectorizes.
  const auto blend = [alpha, delta, w](float* __restrict cur, const float* __restrict prev) {
    for (int u = 0; u < w; ++u) {
      const float c = cur[u], p = prev[u];
      const bool smooth = (c > 0) & (p > 0) & (std::fabs(c - p) <= delta);
      cur[u] = smooth ? alpha * c + (1 - alpha) * p : c;
    }
  };
  for (int v = 1; v < m.rows; ++v) blend(m.ptr<float>(v), m.ptr<float>(v - 1));
  for (int v = m.rows - 2; v >= 0; --v) blend(m.ptr<float>(v), m.ptr<float>(v + 1));
}

void spatial(cv::Mat_<float>& m, const SpatialParams& p) {
  const auto alpha = static_cast<float>(p.filter_smooth_alpha), delta = static_cast<float>(p.filter_smooth_delta);
  cv::Mat_<float> transposed;
  for (int pass = 0; pass < p.filter_magnitude; ++pass) {
    cv::transpose(m, transposed);
    smooth_columns(transposed, alpha, delta);  // along the rows of m
    cv::transpose(transposed, m);
    smooth_columns(m, alpha, delta);
  }
  if (p.holes_fill <= 0) return;
  // Holes up to holes_fill wide take the value at their left (librealsense's fill from the left).
  for (int v = 0; v < m.rows; ++v) {
    float* row = m.ptr<float>(v);
    for (int u = 1; u < m.cols;) {
      if (row[u] > 0 || row[u - 1] <= 0) {
        ++u;
        continue;
      }
      int end = u;
      while (end < m.cols && row[end] <= 0) ++end;
      if (end - u <= p.holes_fill)
        for (int i = u; i < end; ++i) row[i] = row[u - 1];
      u = end;
    }
  }
}

// cv::filterSpeckles' rule (which is in calib3d, a module this library does not
// take on): 4-connected regions of valid pixels whose neighbours differ by at
// most max_diff; a region of at most max_size pixels is set to 0.
void remove_speckles(cv::Mat_<std::uint16_t>& m, int max_size, int max_diff, SpeckleScratch& scratch) {
  const int w = m.cols, h = m.rows;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  auto& seen = scratch.seen;
  auto& stack = scratch.stack;
  auto& region = scratch.region;  // the blob's first max_size pixels: all of it when it goes
  seen.assign(n, 0);
  std::uint16_t* d = m.ptr<std::uint16_t>(0);
  const auto at = [w](int u, int v) {
    return static_cast<std::size_t>(v) * static_cast<std::size_t>(w) + static_cast<std::size_t>(u);
  };
  for (int v0 = 0; v0 < h; ++v0)
    for (int u0 = 0; u0 < w; ++u0) {
      if (d[at(u0, v0)] == 0 || seen[at(u0, v0)]) continue;
      region.clear();
      int size = 0;
      stack.assign(1, SpeckleScratch::Pixel{u0, v0});
      seen[at(u0, v0)] = 1;
      while (!stack.empty()) {
        const auto p = stack.back();
        stack.pop_back();
        if (++size <= max_size) region.push_back(p);
        const int here = d[at(p.u, p.v)];
        const auto visit = [&](int u, int v) {
          const std::size_t j = at(u, v);
          if (d[j] == 0 || seen[j] || std::abs(int{d[j]} - here) > max_diff) return;
          seen[j] = 1;
          stack.push_back(SpeckleScratch::Pixel{u, v});
        };
        if (p.u > 0) visit(p.u - 1, p.v);
        if (p.u + 1 < w) visit(p.u + 1, p.v);
        if (p.v > 0) visit(p.u, p.v - 1);
        if (p.v + 1 < h) visit(p.u, p.v + 1);
      }
      if (size <= max_size)
        for (const auto& p : region) d[at(p.u, p.v)] = 0;
    }
}

// How many of the last 8 frames a pixel was valid in (a bit each); a table,
// as the popcount instruction is not in the baseline x86-64 the image targets.
int valid_frames(std::uint8_t bits) {
  static const auto table = [] {
    std::array<std::uint8_t, 256> t{};
    for (int i = 1; i < 256; ++i)
      t[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>((i & 1) + t[static_cast<std::size_t>(i >> 1)]);
    return t;
  }();
  return table[bits];
}

}  // namespace

FilterChain::FilterChain(FilterParams params) : params_(params) {}

void FilterChain::reset() {
  previous_.clear();
  history_.clear();
  history_width_ = history_height_ = 0;
}

FilteredDepth FilterChain::apply(const std::uint8_t* data, int width, int height, std::size_t step,
                                 const costmap_2d::PinholeIntrinsics& k) {
  cv::Mat_<std::uint16_t> raw = to_mat(data, width, height, step);
  FilteredDepth out;
  out.k = k;
  if (params_.decimation.enable && params_.decimation.filter_magnitude > 1) {
    const int n = params_.decimation.filter_magnitude;
    raw = decimate(raw, n);
    // The intrinsics of the smaller image: pixel centres move with the blocks.
    out.k.width = raw.cols;
    out.k.height = raw.rows;
    out.k.fx = k.fx / n;
    out.k.fy = k.fy / n;
    out.k.cx = (k.cx + 0.5) / n - 0.5;
    out.k.cy = (k.cy + 0.5) / n - 0.5;
  }
  cv::Mat_<float> f;
  raw.convertTo(f, CV_32F);
  // Disparity [1/32 px] = fx [px] · baseline [m] · 32 / z [m]; its own inverse with the same constant.
  const bool disparity = params_.disparity.enable && (params_.spatial.enable || params_.temporal.enable);
  const auto to_disparity =
      static_cast<float>(out.k.fx * params_.disparity.baseline * 32.0 / params_.disparity.depth_scale);
  const auto invert = [&f, to_disparity] {
    for (int v = 0; v < f.rows; ++v) {
      float* row = f.ptr<float>(v);
      for (int u = 0; u < f.cols; ++u) row[u] = row[u] > 0 ? to_disparity / row[u] : 0.f;
    }
  };
  if (disparity) invert();
  if (params_.spatial.enable) spatial(f, params_.spatial);
  if (params_.temporal.enable) {
    const std::size_t n = static_cast<std::size_t>(f.rows) * static_cast<std::size_t>(f.cols);
    if (history_width_ != f.cols || history_height_ != f.rows) {
      previous_.assign(n, 0.f);
      history_.assign(n, 0);
      history_width_ = f.cols;
      history_height_ = f.rows;
    }
    const auto alpha = static_cast<float>(params_.temporal.filter_smooth_alpha);
    const auto delta = static_cast<float>(params_.temporal.filter_smooth_delta);
    float* p = f.ptr<float>(0);
    for (std::size_t i = 0; i < n; ++i) {
      const bool valid = p[i] > 0;
      const int seen = valid_frames(history_[i]);
      history_[i] = static_cast<std::uint8_t>((history_[i] << 1) | (valid ? 1 : 0));
      if (valid && previous_[i] > 0 && std::fabs(p[i] - previous_[i]) <= delta)
        p[i] = alpha * p[i] + (1 - alpha) * previous_[i];
      else if (!valid && params_.temporal.holes_fill > 0 && seen >= params_.temporal.holes_fill)
        p[i] = previous_[i];
      previous_[i] = p[i];
    }
  }
  if (disparity) invert();
  cv::Mat_<std::uint16_t> result;
  f.convertTo(result, CV_16U);  // rounds, saturates
  if (params_.speckle.enable)
    remove_speckles(result, params_.speckle.max_size, params_.speckle.max_diff, speckle_scratch_);
  out.width = result.cols;
  out.height = result.rows;
  out.data.assign(result.begin(), result.end());
  return out;
}

DepthStats depth_stats(const std::vector<std::uint16_t>& data) {
  DepthStats s;
  std::size_t valid = 0;
  std::uint16_t lo = 0xFFFF, hi = 0;
  for (const auto d : data)
    if (d != 0) {
      ++valid;
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
  s.valid_share = data.empty() ? 0 : static_cast<double>(valid) / static_cast<double>(data.size());
  if (valid > 0) {
    s.z_min = lo;
    s.z_max = hi;
  }
  return s;
}

}  // namespace alphanav::depth_filters
