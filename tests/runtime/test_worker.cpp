// Workers the runtime owns: started by Node::start(), stopped and joined by
// Node::stop(), node-clock sleeps, and an escaping exception is fatal.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <future>
#include <stdexcept>

#include "alphanav/runtime/clock.hpp"
#include "alphanav/runtime/node.hpp"

using namespace alphanav::runtime;
using namespace std::chrono_literals;

TEST_CASE("a worker starts with its node, not before, and stop() ends its node-clock sleep and joins it") {
  Node node({"worker_node", "/", {}, {}, Context::default_context()});
  std::promise<void> started;
  std::atomic<bool> stopped_asleep{false}, exited{false};
  node.create_worker("sleeper", [&](StopToken& stop) {
    started.set_value();
    stopped_asleep = !stop.sleep_for(std::chrono::hours(1));
    exited = true;
  });
  auto running = started.get_future();
  CHECK(running.wait_for(300ms) == std::future_status::timeout);  // constructed, not started: nothing runs
  node.start();
  REQUIRE(running.wait_for(10s) == std::future_status::ready);
  node.stop();  // returns although the worker asked for an hour
  CHECK(exited);
  CHECK(stopped_asleep);
}

TEST_CASE("a worker's sleep_until follows the node clock (a /clock jump wakes it)") {
  Node node({"worker_node", "/", {}, {}, Context::default_context()});
  std::promise<bool> woke;
  const Time until = node.now() + std::chrono::hours(1);
  node.create_worker("waiter", [&](StopToken& stop) { woke.set_value(stop.sleep_until(until)); });
  node.start();
  auto result = woke.get_future();
  const std::int64_t before = node_clock::now_ns();
  node_clock::follow(before + std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::hours(2)).count());
  const bool ready = result.wait_for(10s) == std::future_status::ready;
  node_clock::follow(before);
  REQUIRE(ready);
  CHECK(result.get());  // woke at the time, not by a stop
  node.stop();
}

TEST_CASE("an exception escaping a worker requests shutdown with exit code 1, naming node and worker") {
  reset_shutdown();
  Node node({"worker_thrower", "/", {}, {}, Context::default_context()});
  node.create_worker("camera", [](StopToken&) { throw std::runtime_error("render failed"); });
  node.start();
  const auto [reason, code] = wait_for_shutdown();
  CHECK(code == 1);
  CHECK_THAT(reason,
             Catch::Contains("render failed") && Catch::Contains("worker_thrower") && Catch::Contains("camera"));
  node.stop();
  reset_shutdown();
}

TEST_CASE("a node timer runs on node time: a /clock jump past its period fires it") {
  Node node({"timed", "/", {}, {}, Context::default_context()});
  std::promise<void> ticked;
  std::atomic<int> ticks{0};
  auto timer = node.create_timer(std::chrono::hours(1), [&] {
    if (ticks++ == 0) ticked.set_value();
  });
  node.start();
  const std::int64_t before = node_clock::now_ns();
  node_clock::follow(before + std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::hours(2)).count());
  const bool fired = ticked.get_future().wait_for(10s) == std::future_status::ready;
  node_clock::follow(before);
  CHECK(fired);
  node.stop();
}

TEST_CASE("node.now() is the node clock's time") {
  Node node({"clocked", "/", {}, {}, Context::default_context()});
  const std::int64_t a = node_clock::now_ns();
  const Time t = node.now();
  const std::int64_t b = node_clock::now_ns();
  CHECK(t.nanoseconds() >= a);
  CHECK(t.nanoseconds() <= b);
  CHECK(Time::from_msg(t.to_msg()) == t);
}
