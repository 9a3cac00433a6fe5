// The server side of a service under clients that misbehave: requests from a
// client whose reply reader never matches (it left, or never had one) must not
// hold up anyone else, and a stream of requests must not starve the node's
// other callbacks.
#include <catch2/catch.hpp>

#include <nav_msgs/msg/OccupancyGrid.h>
#include <nav_msgs/srv/GetPlan.h>

#include <atomic>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/rtps/common/WriteParams.h>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>

#include "../support/captured_warnings.hpp"
#include "../support/wait_until.hpp"
#include "alphanav/msgs/type_support.hpp"
#include "alphanav/runtime/logging.hpp"
#include "alphanav/runtime/names.hpp"
#include "alphanav/runtime/node.hpp"
#include "alphanav/runtime/qos.hpp"

using namespace alphanav::runtime;
using namespace std::chrono_literals;
using alphanav::test::wait_until;
using GetPlan = nav_msgs::srv::GetPlan;
namespace fdds = eprosima::fastdds::dds;
namespace frtps = eprosima::fastrtps::rtps;

namespace {

// Writes GetPlan requests as rmw_fastrtps does, naming a reply reader that does
// not exist: what a client that sent and exited at once leaves behind.
class VanishedClient {
 public:
  explicit VanishedClient(const std::string& service) : context_(std::make_shared<Context>()) {
    fdds::TypeSupport type(new alphanav::msgs::TypeSupport<GetPlan::Request>::type());
    topic_ = context_->acquire_topic(dds_request_topic(service), type);
    fdds::DataWriterQos qos = context_->publisher()->get_default_datawriter_qos();
    apply_qos(QoS::services(), qos);
    writer_ = context_->publisher()->create_datawriter(topic_, qos);
    // A GUID no participant has, of kind "reader with key" (0x04 set): the server's
    // reply writer can never match it.
    frtps::GUID_t reader = writer_->guid();
    reader.guidPrefix.value[0] ^= 0x5a;
    reader.entityId.value[3] = 0x04;
    reply_reader_ = reader;
  }
  ~VanishedClient() {
    context_->publisher()->delete_datawriter(writer_);
    context_->release_topic(topic_);
  }
  std::size_t matched() const {
    fdds::PublicationMatchedStatus s;
    writer_->get_publication_matched_status(s);
    return static_cast<std::size_t>(s.current_count);
  }
  void send(int i) {
    GetPlan::Request r;
    r.goal().header().frame_id("vanished" + std::to_string(i));
    frtps::WriteParams params;
    params.related_sample_identity().writer_guid(reply_reader_);
    REQUIRE(writer_->write(&r, params));
  }

 private:
  std::shared_ptr<Context> context_;
  fdds::Topic* topic_ = nullptr;
  fdds::DataWriter* writer_ = nullptr;
  frtps::GUID_t reply_reader_;
};

}  // namespace

TEST_CASE("replies to a client whose reply reader never matches wait aside and do not hold up the others") {
  alphanav::test::CapturedWarnings warnings;
  Node server_node({"server", "/", {}, {}, Context::default_context()});
  std::atomic<int> served{0};
  auto service =
      server_node.create_service<GetPlan>("vanish_test", [&](const GetPlan::Request& req, GetPlan::Response& res) {
        ++served;
        res.plan().header().frame_id(req.goal().header().frame_id());
      });
  // Long enough that the ten are surely still waiting when the good reply
  // comes, however slow the machine: each used to hold the strand for a
  // second, so the good request was served only after all ten.
  service->set_reply_match_timeout(120s);
  server_node.start();

  Node client_node({"client", "/", {}, {}, std::make_shared<Context>()});
  auto client = client_node.create_client<GetPlan>("vanish_test");
  REQUIRE(client->wait_for_service(30s));
  client_node.start();
  VanishedClient vanished("/vanish_test");
  REQUIRE(wait_until([&] { return vanished.matched() == 1; }, 30s));
  for (int i = 0; i < 10; ++i) vanished.send(i);
  REQUIRE(wait_until([&] { return served == 10; }, 30s));

  GetPlan::Request good;
  good.goal().header().frame_id("good");
  std::atomic<long> held_at_reply{-1};
  std::atomic<bool> replied{false};
  client->async_send_request(good, 30s, [&](Client<GetPlan>::Result&& r) {
    held_at_reply = static_cast<long>(service->held_replies());
    replied = r.ok() && r.response.plan().header().frame_id() == "good";
  });
  REQUIRE(wait_until([&] { return replied.load(); }, 30s));
  CHECK(held_at_reply == 10);
  CHECK(served == 11);

  // Held replies end: dropped after the timeout, with a warning that says why.
  service->set_reply_match_timeout(100ms);
  for (int i = 10; i < 13; ++i) vanished.send(i);
  // Served, then set aside, then dropped: wait for the drop's warning, not
  // for the count alone (it is 10 too before the three are set aside).
  const char* dropped = "reply reader did not match within 100 ms (the client left?)";
  CHECK(wait_until([&] { return served == 14 && warnings.contains(dropped) && service->held_replies() == 10; }, 30s));
  CHECK(service->held_replies() == 10);
  client_node.stop();
  server_node.stop();
}

TEST_CASE("a stream of requests does not starve the node's subscriptions") {
  Node server_node({"server", "/", {}, {}, Context::default_context()});
  std::atomic<int> costmaps{0}, served{0};
  auto service = server_node.create_service<GetPlan>("stream_test", [&](const GetPlan::Request&, GetPlan::Response&) {
    ++served;
    // A heavy request: long enough that four clients always have one queued.
    const auto until = std::chrono::steady_clock::now() + 20ms;
    while (std::chrono::steady_clock::now() < until) {
    }
  });
  auto sub = server_node.create_subscription<nav_msgs::msg::OccupancyGrid>(
      "stream_costmap", QoS::default_profile(), [&](const nav_msgs::msg::OccupancyGrid&) { ++costmaps; });
  server_node.start();

  // Four clients, each sending its next request as soon as the last reply came.
  Node clients_node({"clients", "/", {}, {}, std::make_shared<Context>()});
  std::vector<std::shared_ptr<Client<GetPlan>>> clients;
  for (int i = 0; i < 4; ++i) clients.push_back(clients_node.create_client<GetPlan>("stream_test"));
  for (auto& c : clients) REQUIRE(c->wait_for_service(30s));
  std::atomic<bool> streaming{true};
  std::function<void(std::size_t)> send = [&](std::size_t i) {
    if (!streaming) return;
    clients[i]->async_send_request(GetPlan::Request(), 60s, [&, i](Client<GetPlan>::Result&&) { send(i); });
  };
  clients_node.start();
  clients_node.post([&] {
    for (std::size_t i = 0; i < clients.size(); ++i) send(i);
  });
  REQUIRE(wait_until([&] { return served >= 8; }, 60s));

  // Costmaps published while the stream runs reach the callback: before, the
  // server took requests in one loop as long as any was queued.
  Node pub_node({"publisher", "/", {}, {}, std::make_shared<Context>()});
  auto pub = pub_node.create_publisher<nav_msgs::msg::OccupancyGrid>("stream_costmap", QoS::default_profile());
  REQUIRE(pub->wait_for_matched(1, 30000ms));
  const int served_before = served;
  const bool delivered = wait_until(
      [&] {
        pub->publish(nav_msgs::msg::OccupancyGrid());
        return costmaps >= 5;
      },
      60s, 10ms);
  const int served_during = served - served_before;
  streaming = false;
  CHECK(delivered);
  CHECK(served_during >= 1);  // the stream really ran meanwhile
  clients_node.stop();
  server_node.stop();
}

// The planner_server passes stop_requested() to its searches as their cancel
// flag: stopping the node must not wait for a search (SIGTERM used to hang
// behind a 5000 m goal-tolerance scan).
TEST_CASE("stop_requested() is set as stop() begins, so a long callback that watches it ends") {
  Node node({"long_callback", "/", {}, {}, std::make_shared<Context>()});
  std::atomic<bool> running{false}, ended{false};
  node.post([&] {
    running = true;
    while (!node.stop_requested().load()) std::this_thread::yield();  // a search checking its cancel flag
    ended = true;
  });
  CHECK_FALSE(node.stop_requested().load());
  node.start();
  REQUIRE(wait_until([&] { return running.load(); }, 30s));
  node.stop();  // joins the strand: returns only because the callback saw the flag
  CHECK(ended);
  CHECK(node.stop_requested().load());
}
