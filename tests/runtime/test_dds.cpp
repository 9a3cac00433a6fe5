// Publish/subscribe and services over real Fast DDS, between two participants
// (two Contexts: what two processes are) and inside one.
#include <catch2/catch.hpp>

#include <geometry_msgs/msg/PoseStamped.h>
#include <nav_msgs/msg/OccupancyGrid.h>
#include <nav_msgs/srv/GetPlan.h>
#include <std_msgs/msg/String.h>

#include <atomic>
#include <condition_variable>
#include <future>
#include <mutex>
#include <thread>
#include <vector>

#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/node.hpp"

using namespace alphanav::runtime;
using namespace std::chrono_literals;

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
      auto sub = listener.create_subscription<std_msgs::msg::String>(
          topic, preset.qos, [&](const std_msgs::msg::String& m) { inbox.push(m.data()); });
      listener.start();
      auto pub = talker.create_publisher<std_msgs::msg::String>(topic, preset.qos);
      REQUIRE(pub->wait_for_matched(1, 5s));
      REQUIRE(sub->wait_for_matched(1, 5s));
      std::this_thread::sleep_for(100ms);  // let the reader learn the writer's locators
      for (int i = 0; i < 5; ++i) {
        pub->publish(text("msg " + std::to_string(i)));
        std::this_thread::sleep_for(20ms);  // keep_last 1 (latched) would drop a burst
      }
      REQUIRE(inbox.wait_for(5, 5s));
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
  std::this_thread::sleep_for(200ms);
  const auto got = inbox.items();
  REQUIRE(got.size() == 1);
  CHECK(got[0].header().frame_id() == "map");
  CHECK(got[0].info().width() == 3);
  CHECK(got[0].data() == std::vector<int8_t>{42, 100, -1, 50, 0, 0});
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
  std::this_thread::sleep_for(200ms);
  pub->publish(text("after"));
  REQUIRE(inbox.wait_for(1, 5s));
  std::this_thread::sleep_for(100ms);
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
  std::this_thread::sleep_for(100ms);
  pub->publish(text("x"));
  CHECK(inbox.wait_for(1, 5s));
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
      "test_slow_plan", [](const nav_msgs::srv::GetPlan::Request&, nav_msgs::srv::GetPlan::Response&) {
        std::this_thread::sleep_for(1s);
      });
  server_node.start();
  auto slow = client_node.create_client<nav_msgs::srv::GetPlan>("test_slow_plan");
  REQUIRE(slow->wait_for_service(5s));
  CHECK_THROWS_AS(slow->call({}, 200ms), ServiceTimeout);
  // The late reply of the timed-out call must not be taken for the next one's.
  std::this_thread::sleep_for(1200ms);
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

TEST_CASE("timers fire repeatedly on the node's strand, and not after cancel()") {
  Node node({"timed", "/", {}, {}, Context::default_context()});
  std::atomic<int> ticks{0};
  auto timer = node.create_timer(20ms, [&] { ++ticks; });
  node.start();
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (ticks < 5 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(5ms);
  REQUIRE(ticks >= 5);
  timer->cancel();
  // A tick that started before cancel() returned has ended once a task behind it ran.
  std::promise<void> marker;
  node.post([&] { marker.set_value(); });
  REQUIRE(marker.get_future().wait_for(10s) == std::future_status::ready);
  const int n = ticks;
  std::this_thread::sleep_for(100ms);  // five periods: a cancelled timer would have ticked
  CHECK(ticks == n);
  node.stop();
}
