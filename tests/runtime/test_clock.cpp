// The node clock: wall time by default, scaled for simulation, following /clock.
#include <catch2/catch.hpp>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "alphanav/runtime/clock.hpp"

using namespace alphanav::runtime;

TEST_CASE("the node clock is the wall clock at time_scale 1") {
  node_clock::set_time_scale(1.0);
  const double wall = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  CHECK(std::abs(node_clock::now_s() - wall) < 0.05);
  CHECK(node_clock::to_wall(std::chrono::duration<double>(0.5)) == std::chrono::milliseconds(500));
}

TEST_CASE("time_scale: node time runs faster, continuously, and spans convert both ways") {
  node_clock::set_time_scale(1.0);
  const double before = node_clock::now_s();
  node_clock::set_time_scale(10.0);
  const double at_switch = node_clock::now_s();
  CHECK(at_switch >= before);
  CHECK(at_switch - before < 0.05);  // no jump when the scale changes
  // Each node-clock reading is bracketed by two wall readings, so a preemption
  // between the two clocks (a loaded CPU) widens the bounds instead of failing.
  using wall = std::chrono::steady_clock;
  const auto w0_before = wall::now();
  const double n0 = node_clock::now_s();
  const auto w0_after = wall::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // time passing is what is tested
  const auto w1_before = wall::now();
  const double n1 = node_clock::now_s();
  const auto w1_after = wall::now();
  const auto seconds = [](wall::duration d) { return std::chrono::duration<double>(d).count(); };
  CHECK(n1 - n0 >= 10.0 * seconds(w1_before - w0_after) * 0.999);
  CHECK(n1 - n0 <= 10.0 * seconds(w1_after - w0_before) * 1.001);
  CHECK(node_clock::to_wall(std::chrono::duration<double>(1.0)) == std::chrono::milliseconds(100));
  CHECK(node_clock::to_node_seconds(std::chrono::milliseconds(100)) == Approx(1.0));
  CHECK_THROWS_AS(node_clock::set_time_scale(0.0), std::invalid_argument);
  CHECK_THROWS_AS(node_clock::set_time_scale(1000.0), std::invalid_argument);
  node_clock::set_time_scale(1.0);
}

TEST_CASE("following /clock: forward jumps are taken, small backward ones ignored, a restart is taken") {
  node_clock::set_time_scale(1.0);
  const std::int64_t now = node_clock::now_ns();
  node_clock::follow(now + 5'000'000'000);  // the source is 5 s ahead
  CHECK(node_clock::now_ns() - now >= 5'000'000'000);
  const std::int64_t t = node_clock::now_ns();
  node_clock::follow(t - 100'000'000);  // 0.1 s behind: transport latency, ignored
  CHECK(node_clock::now_ns() >= t);
  node_clock::follow(now - 60'000'000'000);  // a minute back: the source restarted
  CHECK(node_clock::now_ns() < now);
  node_clock::follow(now);  // leave the clock as the other cases expect
}
