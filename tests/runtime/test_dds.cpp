// Publish/subscribe and services over real Fast DDS, between two participants
// (two Contexts: what two processes are) and inside one.
#include <catch2/catch.hpp>

#include <geometry_msgs/msg/PoseStamped.h>
#include <nav_msgs/msg/OccupancyGrid.h>
#include <nav_msgs/srv/GetPlan.h>
#include <std_msgs/msg/String.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "../support/wait_until.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/node.hpp"

using namespace alphanav::runtime;
using namespace std::chrono_literals;
using alphanav::test::repeat_until;
using alphanav::test::wait_until;

namespace {

std::shared_ptr<Context> second_context() {
  return std::make_shared<Context>();
}

template <class M>
class Inbox {
 public:
  void push(const M& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    items_.push_back(m);
    cv_.notify_all();
  }
  bool wait_for(std::size_t n, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, timeout, [&] { return items_.size() >= n; });
  }
  std::vector<M> items() {
    std::lock_guard<std::mutex> lock(mutex_);
    return items_;
  }
  std::size_t size() {
    std::lock_guard<std::mutex> lock(mutex_);
    return items_.size();
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<M> items_;
};

std_msgs::msg::String text(const std::string& s) {
  std_msgs::msg::String m;
  m.data(s);
  return m;
}

struct Preset {
  const char* name;
  QoS qos;
};

}  // namespace

TEST_CASE("messages arrive in order across participants for every QoS preset") {
  const std::vector<Preset> presets = {
      {"default", QoS::default_profile()}, {"sensor_data", QoS::sensor_data()}, {"latched", QoS::latched()}};
  for (const auto& preset : presets) {
    SECTION(preset.name) {
      const std::string topic = std::string("test_qos_") + preset.name;
      Node talker({"talker", "/", {}, {}, Context::default_context()});
      Node listener({"listener", "/", {}, {}, second_context()});
      Inbox<std::string> inbox;
      std::atomic<bool> probed{false};
      auto sub =
          listener.create_subscription<std_msgs::msg::String>(topic, preset.qos, [&](const std_msgs::msg::String& m) {
            if (m.data() == "probe")
              probed = true;
            else
              inbox.push(m.data());
          });
      listener.start();
      auto pub = talker.create_publisher<std_msgs::msg::String>(topic, preset.qos);
      REQUIRE(pub->wait_for_matched(1, 5s));
      REQUIRE(sub->wait_for_matched(1, 5s));
      // Matched is not yet "delivers": a best-effort sample sent before the reader
      // learnt the writer's locators is lost. Probe until one arrives.
      REQUIRE(repeat_until([&] { pub->publish(text("probe")); }, [&] { return probed.load(); }, 20ms, 10s));
      for (int i = 0; i < 5; ++i) {
        pub->publish(text("msg " + std::to_string(i)));
        // keep_last 1 (latched) would drop a burst: the next one once this one arrived.
        REQUIRE(inbox.wait_for(static_cast<std::size_t>(i + 1), 5s));
      }
      const auto got = inbox.items();
      for (int i = 0; i < 5; ++i) CHECK(got[static_cast<size_t>(i)] == "msg " + std::to_string(i));
      listener.stop();
    }
  }
}

TEST_CASE("a late-joining subscriber gets the last latched message only") {
  Node talker({"map_server", "/", {}, {}, Context::default_context()});
  auto pub = talker.create_publisher<nav_msgs::msg::OccupancyGrid>("test_latched_map", QoS::latched());
  nav_msgs::msg::OccupancyGrid grid;
  grid.header().frame_id("map");
  grid.info().width(3);
  grid.info().height(2);
  grid.info().resolution(0.05f);
  grid.data({0, 100, -1, 50, 0, 0});
  pub->publish(grid);
  grid.data()[0] = 42;  // the second (last) one is what a late joiner must get
  pub->publish(grid);

  Node late({"late", "/", {}, {}, second_context()});
  Inbox<nav_msgs::msg::OccupancyGrid> inbox;
  auto sub = late.create_subscription<nav_msgs::msg::OccupancyGrid>(
      "test_latched_map", QoS::latched(), [&](const nav_msgs::msg::OccupancyGrid& m) { inbox.push(m); });
  late.start();
  REQUIRE(inbox.wait_for(1, 5s));
  // A third one published now marks the end: the reader gets a writer's samples in
  // order, so once it is in, anything older it was (wrongly) sent came before it.
  REQUIRE(pub->wait_for_matched(1, 5s));
  grid.data()[0] = 43;
  pub->publish(grid);
  REQUIRE(inbox.wait_for(2, 5s));
  const auto got = inbox.items();
  REQUIRE(got.size() == 2);
  CHECK(got[0].header().frame_id() == "map");
  CHECK(got[0].info().width() == 3);
  CHECK(got[0].data() == std::vector<int8_t>{42, 100, -1, 50, 0, 0});
  CHECK(got[1].data()[0] == 43);
  late.stop();
}

TEST_CASE("a volatile subscriber does not get messages published before it joined") {
  Node talker({"talker", "/", {}, {}, Context::default_context()});
  auto pub = talker.create_publisher<std_msgs::msg::String>("test_volatile", QoS::default_profile());
  pub->publish(text("before"));
  Node late({"late", "/", {}, {}, second_context()});
  Inbox<std::string> inbox;
  auto sub = late.create_subscription<std_msgs::msg::String>(
      "test_volatile", QoS::default_profile(), [&](const std_msgs::msg::String& m) { inbox.push(m.data()); });
  late.start();
  REQUIRE(pub->wait_for_matched(1, 5s));
  REQUIRE(sub->wait_for_matched(1, 5s));
  pub->publish(text("after"));  // reliable, both sides matched: it arrives
  // In order per writer: had "before" been delivered, it would be in before "after".
  REQUIRE(wait_until([&] { return !inbox.items().empty() && inbox.items().back() == "after"; }, 5s));
  CHECK(inbox.items() == std::vector<std::string>{"after"});
  late.stop();
}

TEST_CASE("remapping and namespaces reach the DDS topic") {
  Node talker({"talker", "/robot1", {}, {{"chatter", "/remapped_chatter"}}, Context::default_context()});
  CHECK(talker.resolve_name("chatter") == "/remapped_chatter");
  CHECK(talker.resolve_name("other") == "/robot1/other");
  CHECK(talker.resolve_name("~/stats") == "/robot1/talker/stats");
  Node listener({"listener", "/", {}, {}, second_context()});
  Inbox<std::string> inbox;
  auto sub = listener.create_subscription<std_msgs::msg::String>(
      "/remapped_chatter", QoS::default_profile(), [&](const std_msgs::msg::String& m) { inbox.push(m.data()); });
  listener.start();
  auto pub = talker.create_publisher<std_msgs::msg::String>("chatter", QoS::default_profile());
  CHECK(pub->topic() == "/remapped_chatter");
  REQUIRE(pub->wait_for_matched(1, 5s));
  REQUIRE(sub->wait_for_matched(1, 5s));
  pub->publish(text("x"));
  CHECK(inbox.wait_for(1, 10s));
  listener.stop();
}

TEST_CASE("a service answers each client with its own reply") {
  Node server_node({"planner_server", "/", {}, {}, Context::default_context()});
  std::atomic<int> served{0};
  auto service = server_node.create_service<nav_msgs::srv::GetPlan>(
      "test_plan", [&](const nav_msgs::srv::GetPlan::Request& req, nav_msgs::srv::GetPlan::Response& res) {
        ++served;
        res.plan().header().frame_id(req.goal().header().frame_id());
        res.plan().poses().push_back(req.start());
        res.plan().poses().push_back(req.goal());
      });
  server_node.start();

  Node client_a({"client_a", "/", {}, {}, second_context()});
  Node client_b({"client_b", "/", {}, {}, second_context()});
  auto a = client_a.create_client<nav_msgs::srv::GetPlan>("test_plan");
  auto b = client_b.create_client<nav_msgs::srv::GetPlan>("test_plan");
  REQUIRE(a->wait_for_service(5s));
  REQUIRE(b->wait_for_service(5s));

  auto request = [](double x, const std::string& frame) {
    nav_msgs::srv::GetPlan::Request r;
    r.start().pose().position().x(x);
    r.goal().pose().position().x(x + 1);
    r.goal().header().frame_id(frame);
    r.tolerance(0.1f);
    return r;
  };
  std::vector<std::thread> threads;
  std::atomic<int> ok{0};
  for (int i = 0; i < 10; ++i) {
    threads.emplace_back([&, i] {
      auto& client = (i % 2) ? a : b;
      const auto res = client->call(request(i, "frame" + std::to_string(i)), 5000ms);
      if (res.plan().header().frame_id() == "frame" + std::to_string(i) && res.plan().poses().size() == 2 &&
          res.plan().poses()[0].pose().position().x() == i)
        ++ok;
    });
  }
  for (auto& t : threads) t.join();
  CHECK(ok == 10);
  CHECK(served == 10);
  server_node.stop();
}

TEST_CASE("calling a missing service fails with ServiceUnavailable, a slow one with ServiceTimeout") {
  Node client_node({"client", "/", {}, {}, second_context()});
  auto missing = client_node.create_client<nav_msgs::srv::GetPlan>("test_no_such_service");
  CHECK_FALSE(missing->service_is_ready());
  CHECK_THROWS_AS(missing->call({}, 300ms), ServiceUnavailable);

  Node server_node({"slow_server", "/", {}, {}, Context::default_context()});
  auto service = server_node.create_service<nav_msgs::srv::GetPlan>(
      "test_slow_plan", [](const nav_msgs::srv::GetPlan::Request& req, nav_msgs::srv::GetPlan::Response& res) {
        std::this_thread::sleep_for(1s);  // the slow server (what is tested), not a wait
        res.plan().header().frame_id(req.goal().header().frame_id());
      });
  server_node.start();
  auto slow = client_node.create_client<nav_msgs::srv::GetPlan>("test_slow_plan");
  REQUIRE(slow->wait_for_service(5s));
  nav_msgs::srv::GetPlan::Request first, second;
  first.goal().header().frame_id("first");
  second.goal().header().frame_id("second");
  CHECK_THROWS_AS(slow->call(first, 200ms), ServiceTimeout);
  // The late reply of the timed-out call (it comes first) must not be taken for the next one's.
  CHECK(slow->call(second, 10s).plan().header().frame_id() == "second");
  server_node.stop();
}

TEST_CASE("an exception escaping a callback requests shutdown with exit code 1") {
  reset_shutdown();
  Node node({"thrower", "/", {}, {}, Context::default_context()});
  node.post([] { throw std::runtime_error("boom"); });
  node.start();
  const auto [reason, code] = wait_for_shutdown();
  CHECK(code == 1);
  CHECK_THAT(reason, Catch::Contains("boom") && Catch::Contains("thrower"));
  node.stop();
  reset_shutdown();
}

TEST_CASE("timers fire at their period on the node's strand") {
  // What load cannot change: a timer never fires early, and it runs on the
  // strand (one thread per node). How late it is on a loaded CPU is not asserted.
  Node node({"timed", "/", {}, {}, Context::default_context()});
  std::atomic<int> ticks{0}, control{0};
  std::atomic<bool> off_strand{false};
  std::mutex m;
  std::thread::id strand_thread;
  node.post([&] {
    std::lock_guard<std::mutex> lock(m);
    strand_thread = std::this_thread::get_id();
  });
  const auto on_strand = [&] {
    std::lock_guard<std::mutex> lock(m);
    if (std::this_thread::get_id() != strand_thread) off_strand = true;
  };
  const auto t0 = std::chrono::steady_clock::now();
  auto timer = node.create_timer(50ms, [&] {
    on_strand();
    ++ticks;
  });
  node.start();
  REQUIRE(wait_until([&] { return ticks >= 10; }, 30s));
  const auto elapsed = std::chrono::steady_clock::now() - t0;
  timer->cancel();
  std::atomic<bool> drained{false};  // a tick already running when cancel() returned is over after this
  node.post([&] { drained = true; });
  REQUIRE(wait_until([&] { return drained.load(); }, 30s));
  const int n = ticks;
  CHECK(elapsed >= 10 * 50ms);  // ten ticks take at least ten periods
  CHECK_FALSE(off_strand);
  // Cancelled: no more ticks while a timer still running on the same strand ticks three times.
  auto still = node.create_timer(50ms, [&] { ++control; });
  REQUIRE(wait_until([&] { return control >= 3; }, 30s));
  CHECK(ticks == n);
  node.stop();
}
