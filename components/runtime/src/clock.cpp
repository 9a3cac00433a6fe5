#include "alphanav/runtime/clock.hpp"

#include <atomic>
#include <mutex>
#include <stdexcept>
#include <string>

namespace alphanav::runtime::node_clock {
namespace {

struct Anchor {
  std::int64_t ros_ns;  // node time at `steady`
  std::chrono::steady_clock::time_point steady;
  double scale = 1.0;
};

std::int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::mutex& anchor_mutex() {
  static std::mutex m;
  return m;
}

Anchor& anchor() {
  static Anchor a{wall_ns(), std::chrono::steady_clock::now(), 1.0};
  return a;
}

// Node time at `t` on the anchor's line; the caller holds the mutex.
std::int64_t at(const Anchor& a, std::chrono::steady_clock::time_point t) {
  const auto elapsed = std::chrono::duration_cast<std::chrono::nanoseconds>(t - a.steady).count();
  if (a.scale == 1.0) return a.ros_ns + elapsed;
  return a.ros_ns + static_cast<std::int64_t>(static_cast<double>(elapsed) * a.scale);
}

}  // namespace

void set_time_scale(double scale) {
  if (!(scale >= 0.1 && scale <= 100.0))
    throw std::invalid_argument("time_scale " + std::to_string(scale) + " is outside 0.1 … 100");
  std::lock_guard<std::mutex> lock(anchor_mutex());
  Anchor& a = anchor();
  const auto t = std::chrono::steady_clock::now();
  a.ros_ns = at(a, t);
  a.steady = t;
  a.scale = scale;
}

double time_scale() {
  std::lock_guard<std::mutex> lock(anchor_mutex());
  return anchor().scale;
}

std::int64_t now_ns() {
  std::lock_guard<std::mutex> lock(anchor_mutex());
  return at(anchor(), std::chrono::steady_clock::now());
}

double now_s() {
  return static_cast<double>(now_ns()) * 1e-9;
}

namespace {
std::atomic<bool> followed{false};
}  // namespace

bool following() {
  return followed.load();
}

void follow(std::int64_t ros_ns) {
  followed = true;
  std::lock_guard<std::mutex> lock(anchor_mutex());
  Anchor& a = anchor();
  const auto t = std::chrono::steady_clock::now();
  const std::int64_t current = at(a, t);
  if (ros_ns < current && current - ros_ns < 500'000'000) return;
  a.ros_ns = ros_ns;
  a.steady = t;
}

std::chrono::steady_clock::duration to_wall(std::chrono::duration<double> node_span) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(node_span / time_scale());
}

double to_node_seconds(std::chrono::steady_clock::duration wall_span) {
  return std::chrono::duration<double>(wall_span).count() * time_scale();
}

}  // namespace alphanav::runtime::node_clock
