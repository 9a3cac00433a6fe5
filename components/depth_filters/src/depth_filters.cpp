#include "alphanav/depth_filters/depth_filters.hpp"

#include <opencv2/core.hpp>

#include <algorithm>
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

// One recursive pass along a line of `n` values `stride` apart, forwards then
// backwards: a valid value takes alpha of itself and 1-alpha of the one before,
// unless they differ by more than delta (an edge) or the one before is missing.
void smooth_line(float* p, int n, std::ptrdiff_t stride, float alpha, float delta) {
  for (int i = 1; i < n; ++i) {
    float& cur = p[i * stride];
    const float prev = p[(i - 1) * stride];
    if (cur > 0 && prev > 0 && std::fabs(cur - prev) <= delta) cur = alpha * cur + (1 - alpha) * prev;
  }
  for (int i = n - 2; i >= 0; --i) {
    float& cur = p[i * stride];
    const float next = p[(i + 1) * stride];
    if (cur > 0 && next > 0 && std::fabs(cur - next) <= delta) cur = alpha * cur + (1 - alpha) * next;
  }
}

// The same pass down and up the columns, a row at a time (row-major: cache-friendly and vectorizable).
void smooth_columns(cv::Mat_<float>& m, float alpha, float delta) {
  for (int v = 1; v < m.rows; ++v) {
    float* cur = m.ptr<float>(v);
    const float* prev = m.ptr<float>(v - 1);
    for (int u = 0; u < m.cols; ++u)
      if (cur[u] > 0 && prev[u] > 0 && std::fabs(cur[u] - prev[u]) <= delta)
        cur[u] = alpha * cur[u] + (1 - alpha) * prev[u];
  }
  for (int v = m.rows - 2; v >= 0; --v) {
    float* cur = m.ptr<float>(v);
    const float* next = m.ptr<float>(v + 1);
    for (int u = 0; u < m.cols; ++u)
      if (cur[u] > 0 && next[u] > 0 && std::fabs(cur[u] - next[u]) <= delta)
        cur[u] = alpha * cur[u] + (1 - alpha) * next[u];
  }
}

void spatial(cv::Mat_<float>& m, const SpatialParams& p) {
  const auto alpha = static_cast<float>(p.filter_smooth_alpha), delta = static_cast<float>(p.filter_smooth_delta);
  for (int pass = 0; pass < p.filter_magnitude; ++pass) {
    for (int v = 0; v < m.rows; ++v) smooth_line(m.ptr<float>(v), m.cols, 1, alpha, delta);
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
// most max_diff; a region of fewer than max_size pixels is set to 0.
void remove_speckles(cv::Mat_<std::uint16_t>& m, int max_size, int max_diff) {
  const int w = m.cols, h = m.rows;
  std::vector<int> label(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), -1);
  std::vector<int> stack, region;
  stack.reserve(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  region.reserve(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  std::uint16_t* d = m.ptr<std::uint16_t>(0);
  int next = 0;
  for (int start = 0; start < w * h; ++start) {
    if (d[start] == 0 || label[static_cast<std::size_t>(start)] >= 0) continue;
    region.clear();
    stack.assign(1, start);
    label[static_cast<std::size_t>(start)] = next;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      region.push_back(i);
      const int u = i % w, v = i / w;
      const int nb[4] = {u > 0 ? i - 1 : -1, u + 1 < w ? i + 1 : -1, v > 0 ? i - w : -1, v + 1 < h ? i + w : -1};
      for (const int j : nb) {
        if (j < 0 || d[j] == 0 || label[static_cast<std::size_t>(j)] >= 0) continue;
        if (std::abs(int{d[j]} - int{d[i]}) > max_diff) continue;
        label[static_cast<std::size_t>(j)] = next;
        stack.push_back(j);
      }
    }
    if (static_cast<int>(region.size()) < max_size)
      for (const int i : region) d[i] = 0;
    ++next;
  }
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
      const int seen = __builtin_popcount(history_[i]);
      history_[i] = static_cast<std::uint8_t>((history_[i] << 1) | (valid ? 1 : 0));
      if (valid && previous_[i] > 0 && std::fabs(p[i] - previous_[i]) <= delta)
        p[i] = alpha * p[i] + (1 - alpha) * previous_[i];
      else if (!valid && params_.temporal.holes_fill > 0 && seen >= params_.temporal.holes_fill)
        p[i] = previous_[i];
      previous_[i] = p[i];
    }
  }
  cv::Mat_<std::uint16_t> result;
  f.convertTo(result, CV_16U);  // rounds, saturates
  if (params_.speckle.enable) remove_speckles(result, params_.speckle.max_size, params_.speckle.max_diff);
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
