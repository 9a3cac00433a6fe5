#include "alphanav/planner_core/dstar_lite/exact_costs.hpp"

#include <algorithm>
#include <stdexcept>

namespace alphanav::planner_core::dstar {

namespace {
// Largest step weight [1/scale units]: leaves room for ≥ 2048 steps of it.
constexpr std::uint32_t kMaxUnits = 1u << 20;

bool is_integer(double v) {
  return std::abs(v - std::round(v)) <= 1e-9 * std::max(1.0, std::abs(v));
}
}  // namespace

ExactCosts::ExactCosts(const CostModel& model) : weights_(model.weights()) {
  int scale = 0;
  for (int s = 1; s <= 1000 && scale == 0; ++s)
    if (is_integer(s * model.neutral_cost) && is_integer(s * model.cost_factor)) scale = s;
  if (scale == 0)
    throw std::invalid_argument("D* Lite needs neutral_cost and cost_factor that are multiples of 1/1000 (got " +
                                std::to_string(model.neutral_cost) + " and " + std::to_string(model.cost_factor) + ")");
  scale_ = scale;
  const double neutral = std::round(scale * model.neutral_cost);
  const double factor = std::round(scale * model.cost_factor);
  if (neutral < 1.0) throw std::invalid_argument("D* Lite needs neutral_cost > 0");
  for (int c = 0; c < 256; ++c) {
    const double w = weights_[static_cast<std::size_t>(c)];
    double units = 0.0;
    if (w != INFINITY) {
      const int eff = c == cost::kUnknown ? cost::kInscribed : c;
      units = neutral + factor * eff;
      if (units > kMaxUnits)
        throw std::invalid_argument("D* Lite: step weight " + std::to_string(w) +
                                    " is too large for exact costs (neutral_cost + cost_factor·253 must be ≤ " +
                                    std::to_string(kMaxUnits / static_cast<std::uint32_t>(scale)) + ")");
    }
    units_[static_cast<std::size_t>(c)] = static_cast<std::uint32_t>(units);
  }
  neutral_units_ = static_cast<std::uint32_t>(neutral);
}

void ExactCosts::throw_overflow() const {
  throw InvalidMap("path costs on this map exceed D* Lite's exact range (2^31 units of 1/" +
                   std::to_string(static_cast<int>(scale_)) + ")");
}

}  // namespace alphanav::planner_core::dstar
