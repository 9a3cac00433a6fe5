// The asynchronous service client: replies on the node's strand, failures
// (no server, no reply within a node-clock timeout, the server gone) as
// values, and nothing after cancel() or the node's stop().
#include <catch2/catch.hpp>

#include <nav_msgs/srv/GetPlan.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <future>
#include <mutex>
#include <thread>
#include <vector>

#include "alphanav/runtime/clock.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/node.hpp"

using namespace alphanav::runtime;
using namespace std::chrono_literals;
using GetPlan = nav_msgs::srv::GetPlan;

namespace {

struct Outcome {
  CallStatus status;
  std::string message;
  std::string frame;  // of the reply's plan
  std::thread::id thread;
};

// Collects callback results; the test thread waits on them with a deadline.
class Outcomes {
 public:
  Client<GetPlan>::Callback callback() {
    return [this](Client<GetPlan>::Result&& r) {
      std::lock_guard<std::mutex> lock(mutex_);
      items_.push_back({r.status, r.message, r.response.plan().header().frame_id(), std::this_thread::get_id()});
      cv_.notify_all();
    };
  }
  bool wait_for(std::size_t n, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, timeout, [&] { return items_.size() >= n; });
  }
  std::vector<Outcome> items() {
    std::lock_guard<std::mutex> lock(mutex_);
    return items_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<Outcome> items_;
};

GetPlan::Request request(const std::string& frame) {
  GetPlan::Request r;
  r.goal().header().frame_id(frame);
  return r;
}

void echo(const GetPlan::Request& req, GetPlan::Response& res) {
  res.plan().header().frame_id(req.goal().header().frame_id());
}

// Jumps the node clock forward for the scope (as a /clock source would) and back after.
struct ClockJump {
  std::int64_t before = node_clock::now_ns();
  explicit ClockJump(std::chrono::hours by) {
    node_clock::follow(before + std::chrono::duration_cast<std::chrono::nanoseconds>(by).count());
  }
  ~ClockJump() { node_clock::follow(before); }
};

}  // namespace

TEST_CASE("async_send_request: replies come back on the node's strand, each to its own call") {
  Node server_node({"async_server", "/", {}, {}, Context::default_context()});
  auto service = server_node.create_service<GetPlan>("test_async_plan", echo);
  server_node.start();
  Node client_node({"async_client", "/", {}, {}, std::make_shared<Context>()});
  auto client = client_node.create_client<GetPlan>("test_async_plan");
  std::promise<std::thread::id> strand_thread;
  client_node.post([&] { strand_thread.set_value(std::this_thread::get_id()); });
  client_node.start();
  const auto strand_id = strand_thread.get_future().get();

  // No wait_for_service: calls made before a server matched are sent once one does.
  Outcomes outcomes;
  for (int i = 0; i < 5; ++i)
    client->async_send_request(request("frame" + std::to_string(i)), 60s, outcomes.callback());
  REQUIRE(outcomes.wait_for(5, 20000ms));
  std::vector<std::string> frames;
  for (const auto& o : outcomes.items()) {
    CHECK(o.status == CallStatus::kOk);
    CHECK(o.message.empty());
    CHECK(o.thread == strand_id);
    frames.push_back(o.frame);
  }
  std::sort(frames.begin(), frames.end());
  CHECK(frames == std::vector<std::string>{"frame0", "frame1", "frame2", "frame3", "frame4"});
  CHECK(client->pending_requests() == 0);
  client_node.stop();
  server_node.stop();
}

TEST_CASE("async_send_request: no server within the timeout is kUnavailable, naming the service") {
  Node client_node({"async_client", "/", {}, {}, Context::default_context()});
  auto client = client_node.create_client<GetPlan>("test_async_missing");
  client_node.start();
  Outcomes outcomes;
  client->async_send_request(request("x"), 200ms, outcomes.callback());
  REQUIRE(outcomes.wait_for(1, 10000ms));
  const auto o = outcomes.items().front();
  CHECK(o.status == CallStatus::kUnavailable);
  CHECK_THAT(o.message, Catch::Contains("/test_async_missing") && Catch::Contains("no server"));
  client_node.stop();
}

TEST_CASE("async_send_request: the timeout is node time (a /clock jump ends it), the reply never came") {
  // A server whose node never starts: it matches, takes no request, never replies.
  Node server_node({"mute_server", "/", {}, {}, std::make_shared<Context>()});
  auto service = server_node.create_service<GetPlan>("test_async_mute", echo);
  Node client_node({"async_client", "/", {}, {}, Context::default_context()});
  auto client = client_node.create_client<GetPlan>("test_async_mute");
  client_node.start();
  REQUIRE(client->wait_for_service(10000ms));
  Outcomes outcomes;
  client->async_send_request(request("x"), std::chrono::hours(1), outcomes.callback());
  CHECK(client->pending_requests() == 1);
  {
    ClockJump jump(std::chrono::hours(2));  // wall time would take an hour
    REQUIRE(outcomes.wait_for(1, 10000ms));
  }
  const auto o = outcomes.items().front();
  CHECK(o.status == CallStatus::kTimeout);
  CHECK_THAT(o.message, Catch::Contains("/test_async_mute") && Catch::Contains("no reply"));
  CHECK(client->pending_requests() == 0);
  client_node.stop();
}

TEST_CASE("async_send_request: a server that goes away before replying is kServerGone") {
  auto server_node = std::make_unique<Node>(NodeOptions{"leaving_server", "/", {}, {}, std::make_shared<Context>()});
  auto service = server_node->create_service<GetPlan>("test_async_leaving", echo);  // never started: no reply
  Node client_node({"async_client", "/", {}, {}, Context::default_context()});
  auto client = client_node.create_client<GetPlan>("test_async_leaving");
  client_node.start();
  REQUIRE(client->wait_for_service(10000ms));
  Outcomes outcomes;
  client->async_send_request(request("x"), std::chrono::hours(1), outcomes.callback());
  service.reset();
  server_node.reset();
  REQUIRE(outcomes.wait_for(1, 20000ms));
  CHECK(outcomes.items().front().status == CallStatus::kServerGone);
  CHECK_THAT(outcomes.items().front().message, Catch::Contains("went away"));
  client_node.stop();
}

TEST_CASE("async_send_request: no callback after cancel(), the client's destruction or the node's stop()") {
  Node server_node({"mute_server", "/", {}, {}, std::make_shared<Context>()});
  auto service = server_node.create_service<GetPlan>("test_async_cancel", echo);  // never replies
  Node client_node({"async_client", "/", {}, {}, Context::default_context()});
  auto client = client_node.create_client<GetPlan>("test_async_cancel");
  auto doomed = client_node.create_client<GetPlan>("test_async_cancel");
  client_node.start();
  REQUIRE(client->wait_for_service(10000ms));
  REQUIRE(doomed->wait_for_service(10000ms));
  Outcomes outcomes;
  const auto cancelled = client->async_send_request(request("cancelled"), 100ms, outcomes.callback());
  std::atomic<bool> cancel_found{false};
  client_node.post([&] { cancel_found = client->cancel(cancelled); });  // on the strand, as a node would
  doomed->async_send_request(request("destroyed"), 100ms, outcomes.callback());
  doomed.reset();
  client->async_send_request(request("stopped"), std::chrono::hours(1), outcomes.callback());
  // A marker behind the cancel and past the 100 ms timeouts: the strand ran them, no callback came.
  std::promise<void> marker;
  auto timer = client_node.create_wall_timer(300ms, [&] {
    try {
      marker.set_value();
    } catch (const std::future_error&) {
    }
  });
  REQUIRE(marker.get_future().wait_for(10s) == std::future_status::ready);
  CHECK(cancel_found);
  CHECK(outcomes.items().empty());
  CHECK(client->pending_requests() == 1);
  client_node.stop();
  CHECK(client->pending_requests() == 0);
  {
    ClockJump jump(std::chrono::hours(2));  // past the last call's deadline
    CHECK_FALSE(outcomes.wait_for(1, 300ms));
  }
  // A call made while the node stops (a callback that was running) is dropped, not an error.
  CHECK(client->async_send_request(request("late"), 1ms, outcomes.callback()) == 0);
  CHECK(client->pending_requests() == 0);
}

TEST_CASE("the future form: the reply, or the failure as the typed exception") {
  Node server_node({"future_server", "/", {}, {}, Context::default_context()});
  auto service = server_node.create_service<GetPlan>("test_future_plan", echo);
  server_node.start();
  Node client_node({"future_client", "/", {}, {}, std::make_shared<Context>()});
  auto client = client_node.create_client<GetPlan>("test_future_plan");
  auto missing = client_node.create_client<GetPlan>("test_future_missing");
  client_node.start();
  auto ok = client->async_send_request(request("f"), 60s);
  REQUIRE(ok.wait_for(20s) == std::future_status::ready);
  CHECK(ok.get().plan().header().frame_id() == "f");
  auto unavailable = missing->async_send_request(request("f"), 100ms);
  REQUIRE(unavailable.wait_for(10s) == std::future_status::ready);
  CHECK_THROWS_AS(unavailable.get(), ServiceUnavailable);
  auto cancelled = missing->async_send_request(request("f"), std::chrono::hours(1));
  client_node.stop();
  REQUIRE(cancelled.wait_for(10s) == std::future_status::ready);
  CHECK_THROWS_AS(cancelled.get(), ServiceCancelled);
  auto after_stop = missing->async_send_request(request("f"), 1s);
  REQUIRE(after_stop.wait_for(10s) == std::future_status::ready);
  CHECK_THROWS_AS(after_stop.get(), ServiceCancelled);
  server_node.stop();
}

TEST_CASE("a blocking call() ends with ServiceCancelled when its node stops") {
  Node server_node({"mute_server", "/", {}, {}, std::make_shared<Context>()});
  auto service = server_node.create_service<GetPlan>("test_blocking_stop", echo);  // never replies
  Node client_node({"blocking_client", "/", {}, {}, Context::default_context()});
  auto client = client_node.create_client<GetPlan>("test_blocking_stop");
  client_node.start();
  REQUIRE(client->wait_for_service(10000ms));
  auto call = std::async(std::launch::async, [&] { client->call(request("x"), 600000ms); });
  client_node.stop();
  REQUIRE(call.wait_for(10s) == std::future_status::ready);
  CHECK_THROWS_AS(call.get(), ServiceCancelled);
}

TEST_CASE("a callback that is running as its node stops may still call: the call is dropped, not fatal") {
  reset_shutdown();
  Node client_node({"stopping_client", "/", {}, {}, Context::default_context()});
  auto client = client_node.create_client<GetPlan>("test_async_stopping");
  std::promise<void> running;
  std::atomic<bool> dropped{false};
  client_node.post([&] {
    running.set_value();
    // Calls until the node's stop() has shut the client down (as a timer tick might, once).
    while (true) {
      const auto id = client->async_send_request(request("x"), 1s, [](Client<GetPlan>::Result&&) {});
      if (id == 0) break;
      client->cancel(id);
      std::this_thread::sleep_for(1ms);
    }
    dropped = true;
  });
  client_node.start();
  running.get_future().wait();
  client_node.stop();  // waits for the callback, which ends once the client is shut down
  CHECK(dropped);
  CHECK_FALSE(shutdown_requested());  // no exception escaped the callback
  reset_shutdown();
}
