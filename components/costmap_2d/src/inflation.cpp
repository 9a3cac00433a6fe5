#include "alphanav/costmap_2d/inflation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace alphanav::costmap_2d {
namespace {

// "Far": no lethal cell in the region. Finite, so the parabola arithmetic of
// the 1-D transform stays exact in double.
constexpr std::int64_t kFar = std::int64_t{1} << 40;

// Felzenszwalb & Huttenlocher's exact 1-D squared distance transform of f.
void distance_1d(const std::int64_t* f, int n, std::int64_t* d, int* v, double* z) {
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
    double s;
    while (true) {  // z[0] = -inf ends the loop at k = 0 at the latest
      const int p = v[k];
      s = (static_cast<double>(f[q] + std::int64_t{q} * q) - static_cast<double>(f[p] + std::int64_t{p} * p)) /
          (2.0 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const std::int64_t dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

Inflator::Inflator(InflationParams params, double resolution) : params_(params), resolution_(resolution) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("inflation: " + what); };
  auto text = [](double v) {
    std::ostringstream out;
    out << v;
    return out.str();
  };
  if (!(std::isfinite(resolution_) && resolution_ > 0))
    bad("resolution must be > 0 [m/cell], got " + text(resolution_));
  if (!(std::isfinite(params_.inflation_radius) && params_.inflation_radius >= 0))
    bad("inflation_radius must be a finite number >= 0 [m], got " + text(params_.inflation_radius));
  if (!(std::isfinite(params_.inscribed_radius) && params_.inscribed_radius >= 0))
    bad("robot_radius (inscribed radius) must be a finite number >= 0 [m], got " + text(params_.inscribed_radius));
  if (!(std::isfinite(params_.cost_scaling_factor) && params_.cost_scaling_factor >= 0))
    bad("cost_scaling_factor must be a finite number >= 0 [1/m], got " + text(params_.cost_scaling_factor));
  const double cells = std::ceil(params_.inflation_radius / resolution_);
  if (cells > kMaxRadiusCells)
    bad("inflation_radius " + text(params_.inflation_radius) + " m at resolution " + text(resolution_) +
        " m/cell reaches " + text(cells) + " cells; at most " + std::to_string(kMaxRadiusCells) +
        " (lower inflation_radius or coarsen the map)");
  radius_cells_ = static_cast<int>(cells);
  const std::int64_t r2 = std::int64_t{radius_cells_} * radius_cells_;
  table_.resize(static_cast<std::size_t>(r2 + 1));
  for (std::int64_t d2 = 0; d2 <= r2; ++d2) {
    const double d = std::sqrt(static_cast<double>(d2));
    std::uint8_t c;
    if (d2 == 0) {
      c = cost::kLethal;
    } else if (d * resolution_ <= params_.inscribed_radius) {
      c = cost::kInscribed;
    } else {
      const double factor = std::exp(-1.0 * params_.cost_scaling_factor * (d * resolution_ - params_.inscribed_radius));
      c = static_cast<std::uint8_t>((cost::kInscribed - 1) * factor);
    }
    table_[static_cast<std::size_t>(d2)] = c;
  }
}

std::uint8_t Inflator::cost_at_sq_distance(std::int64_t d2) const {
  return d2 < static_cast<std::int64_t>(table_.size()) ? table_[static_cast<std::size_t>(d2)] : 0;
}

void Inflator::inflate(const Costmap& source, Costmap& out) {
  if (!out.same_geometry(source) || out.size() != source.size()) out = source;
  inflate_region(source, {0, 0, source.width - 1, source.height - 1}, out);
}

CellBox Inflator::reinflate(const Costmap& source, const CellBox& changed, Costmap& out) {
  if (changed.empty()) return changed;
  const CellBox write{std::max(0, changed.x0 - radius_cells_), std::max(0, changed.y0 - radius_cells_),
                      std::min(source.width - 1, changed.x1 + radius_cells_),
                      std::min(source.height - 1, changed.y1 + radius_cells_)};
  inflate_region(source, write, out);
  return write;
}

void Inflator::inflate_region(const Costmap& source, const CellBox& w, Costmap& out) {
  // Lethal cells up to radius_cells_ beyond the written box can reach into it.
  const CellBox s{std::max(0, w.x0 - radius_cells_), std::max(0, w.y0 - radius_cells_),
                  std::min(source.width - 1, w.x1 + radius_cells_), std::min(source.height - 1, w.y1 + radius_cells_)};
  const int sw = s.x1 - s.x0 + 1, sh = s.y1 - s.y0 + 1;
  const std::size_t n = static_cast<std::size_t>(std::max(sw, sh));
  col_.resize(n);
  out1d_.resize(n);
  v_.resize(n);
  z_.resize(n + 1);
  d2_.resize(static_cast<std::size_t>(sw) * static_cast<std::size_t>(sh));
  const std::size_t W = static_cast<std::size_t>(source.width);

  // Columns: squared vertical distance to the nearest lethal cell.
  for (int x = s.x0; x <= s.x1; ++x) {
    for (int y = s.y0; y <= s.y1; ++y)
      col_[static_cast<std::size_t>(y - s.y0)] =
          source.cells[static_cast<std::size_t>(y) * W + static_cast<std::size_t>(x)] == cost::kLethal ? 0 : kFar;
    distance_1d(col_.data(), sh, out1d_.data(), v_.data(), z_.data());
    for (int y = 0; y < sh; ++y)
      d2_[static_cast<std::size_t>(y) * static_cast<std::size_t>(sw) + static_cast<std::size_t>(x - s.x0)] =
          out1d_[static_cast<std::size_t>(y)];
  }
  // Rows of the written box: exact squared Euclidean distance, then the cost.
  for (int y = w.y0; y <= w.y1; ++y) {
    const std::int64_t* row = &d2_[static_cast<std::size_t>(y - s.y0) * static_cast<std::size_t>(sw)];
    distance_1d(row, sw, out1d_.data(), v_.data(), z_.data());
    for (int x = w.x0; x <= w.x1; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * W + static_cast<std::size_t>(x);
      const std::uint8_t old = source.cells[i];
      const std::int64_t d2 = out1d_[static_cast<std::size_t>(x - s.x0)];
      std::uint8_t result = old;
      if (d2 < static_cast<std::int64_t>(table_.size())) {
        const std::uint8_t inflated = table_[static_cast<std::size_t>(d2)];
        if (old == cost::kUnknown)
          result = inflated >= cost::kInscribed ? inflated : old;
        else
          result = std::max(old, inflated);
      }
      out.cells[i] = result;
    }
  }
}

}  // namespace alphanav::costmap_2d
