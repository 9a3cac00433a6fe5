// dds_probe: what a script test waits for on the DDS graph, with a deadline
// (never a fixed sleep before the next step).
//   dds_probe costmap TOPIC TIMEOUT_S   exit 0 once a nav_msgs/OccupancyGrid arrived on TOPIC; latched
//                                       QoS, so one published before the probe joined counts
//   dds_probe still SPAN_S TIMEOUT_S    exit 0 once /sim/ground_truth stayed within 1 mm and 0.01 rad
//                                       over SPAN_S s of its stamps (the simulator's node time, so a
//                                       loaded CPU makes it take longer, never pass sooner)
// Exit 1 when the deadline passed first (saying what was seen), 2 on bad usage.
#include <nav_msgs/msg/OccupancyGrid.h>
#include <nav_msgs/msg/Odometry.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <string>

#include "../support/wait_until.hpp"
#include "alphanav/runtime/node.hpp"

using namespace alphanav;
using namespace std::chrono_literals;

namespace {

int usage() {
  std::fprintf(stderr, "usage: dds_probe costmap TOPIC TIMEOUT_S | dds_probe still SPAN_S TIMEOUT_S\n");
  return 2;
}

double seconds(const builtin_interfaces::msg::Time& t) {
  return t.sec() + t.nanosec() * 1e-9;
}

std::chrono::steady_clock::duration timeout_from(const char* text) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(std::stod(text)));
}

int costmap(const std::string& topic, const char* timeout) {
  runtime::Node node({"dds_probe", "/", {}, {}, nullptr});
  std::atomic<bool> got{false};
  std::atomic<std::uint32_t> width{0}, height{0};
  auto sub = node.create_subscription<nav_msgs::msg::OccupancyGrid>(topic, runtime::QoS::latched(),
                                                                    [&](const nav_msgs::msg::OccupancyGrid& m) {
                                                                      width = m.info().width();
                                                                      height = m.info().height();
                                                                      got = true;
                                                                    });
  node.start();
  const bool ok = test::wait_until([&] { return got.load(); }, timeout_from(timeout), 10ms);
  node.stop();
  if (ok)
    std::printf("dds_probe: costmap %u x %u on %s\n", width.load(), height.load(), topic.c_str());
  else
    std::printf("dds_probe: no costmap on %s within %s s\n", topic.c_str(), timeout);
  return ok ? 0 : 1;
}

int still(double span, const char* timeout) {
  runtime::Node node({"dds_probe", "/", {}, {}, nullptr});
  std::mutex m;
  double x = NAN, y = NAN, yaw = NAN, since = NAN, last = NAN;  // the pose the still window started with
  std::size_t messages = 0;
  bool done = false;
  auto sub = node.create_subscription<nav_msgs::msg::Odometry>(
      "/sim/ground_truth", runtime::QoS::default_profile(), [&](const nav_msgs::msg::Odometry& o) {
        const auto& p = o.pose().pose();
        const double t = seconds(o.header().stamp());
        const double nyaw = 2 * std::atan2(p.orientation().z(), p.orientation().w());
        std::lock_guard<std::mutex> lock(m);
        ++messages;
        if (done) return;
        const bool moved = !(std::hypot(p.position().x() - x, p.position().y() - y) <= 1e-3 &&
                             std::abs(std::remainder(nyaw - yaw, 2 * M_PI)) <= 0.01);
        if (moved || t < last) {  // moved, or the clock stepped back: a new window from here
          x = p.position().x();
          y = p.position().y();
          yaw = nyaw;
          since = t;
        }
        last = t;
        done = last - since >= span;
      });
  node.start();
  const bool ok = test::wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(m);
        return done;
      },
      timeout_from(timeout), 10ms);
  node.stop();
  std::lock_guard<std::mutex> lock(m);
  if (ok)
    std::printf("dds_probe: still at (%.3f, %.3f) from t = %.3f to %.3f\n", x, y, since, last);
  else
    std::printf("dds_probe: not still for %.2f s within %s s (%zu ground-truth messages, still for the last %.2f s)\n",
                span, timeout, messages, std::isnan(since) ? 0.0 : last - since);
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) return usage();
  const std::string what = argv[1];
  try {
    if (what == "costmap") return costmap(argv[2], argv[3]);
    if (what == "still") return still(std::stod(argv[2]), argv[3]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_probe: %s\n", e.what());
    return 2;
  }
  return usage();
}
