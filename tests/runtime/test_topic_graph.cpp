// The topic graph: what other participants announce, named as ROS names it
// (topics, and services by their request and reply topics), with the QoS a
// bridge must match; gone when the endpoint or its participant goes. And a
// serialized client calling a typed service with CDR bytes.
#include <catch2/catch.hpp>

#include <nav_msgs/srv/GetPlan.h>
#include <nav_msgs/srv/GetPlanPubSubTypes.h>
#include <std_msgs/msg/String.h>

#include <cstring>
#include <mutex>

#include "../support/wait_until.hpp"
#include "alphanav/runtime/node.hpp"

using namespace alphanav::runtime;
using namespace std::chrono_literals;

TEST_CASE("DDS topic names split into kind and ROS name as rmw_fastrtps writes them") {
  DiscoveredEndpoint::Kind kind{};
  std::string name;
  REQUIRE(parse_dds_topic("rt/costmap", kind, name));
  CHECK(kind == DiscoveredEndpoint::Kind::Topic);
  CHECK(name == "/costmap");
  REQUIRE(parse_dds_topic("rq/robot/planRequest", kind, name));
  CHECK(kind == DiscoveredEndpoint::Kind::Request);
  CHECK(name == "/robot/plan");
  REQUIRE(parse_dds_topic("rr/planReply", kind, name));
  CHECK(kind == DiscoveredEndpoint::Kind::Reply);
  CHECK(name == "/plan");
  CHECK_FALSE(parse_dds_topic("ros_discovery_info", kind, name));
  CHECK_FALSE(parse_dds_topic("rq/Request", kind, name));  // no service name
  CHECK_FALSE(parse_dds_topic("rx/a", kind, name));
  CHECK_FALSE(parse_dds_topic("rt", kind, name));
}

namespace {
std::optional<DiscoveredEndpoint> find(const Context& c, const std::string& name, DiscoveredEndpoint::Kind kind,
                                       bool writer) {
  for (const auto& e : c.topic_graph().snapshot().endpoints)
    if (e.name == name && e.kind == kind && e.writer == writer) return e;
  return std::nullopt;
}
}  // namespace

TEST_CASE("the topic graph lists other participants' writers and services with type and QoS") {
  auto watcher = std::make_shared<Context>();
  Node watch({"graph_watcher", "/", {}, {}, watcher});
  auto own = watch.create_publisher<std_msgs::msg::String>("/graph_own", QoS::default_profile());
  const auto v0 = watcher->topic_graph().version();
  {
    Node other({"graph_other", "/", {}, {}, std::make_shared<Context>()});
    auto latched = other.create_publisher<std_msgs::msg::String>("/graph_latched", QoS::latched());
    auto lossy = other.create_publisher<std_msgs::msg::String>("/graph_lossy", QoS::sensor_data());
    auto srv = other.create_service<nav_msgs::srv::GetPlan>("/graph_plan", [](const auto&, auto&) {});
    REQUIRE(alphanav::test::wait_until(
        [&] {
          return find(*watcher, "/graph_latched", DiscoveredEndpoint::Kind::Topic, true) &&
                 find(*watcher, "/graph_lossy", DiscoveredEndpoint::Kind::Topic, true) &&
                 find(*watcher, "/graph_plan", DiscoveredEndpoint::Kind::Request, false);
        },
        30s));
    const auto l = *find(*watcher, "/graph_latched", DiscoveredEndpoint::Kind::Topic, true);
    CHECK(l.ros_type == "std_msgs/msg/String");
    CHECK(l.dds_type == "std_msgs::msg::dds_::String_");
    CHECK(l.reliable);
    CHECK(l.transient_local);
    const auto b = *find(*watcher, "/graph_lossy", DiscoveredEndpoint::Kind::Topic, true);
    CHECK_FALSE(b.reliable);
    CHECK_FALSE(b.transient_local);
    CHECK(find(*watcher, "/graph_plan", DiscoveredEndpoint::Kind::Request, false)->ros_type ==
          "nav_msgs/srv/GetPlan_Request");
    CHECK(find(*watcher, "/graph_plan", DiscoveredEndpoint::Kind::Reply, true));
    CHECK(watcher->topic_graph().version() > v0);
    // The own participant's endpoints are left out.
    CHECK_FALSE(find(*watcher, "/graph_own", DiscoveredEndpoint::Kind::Topic, true));
  }
  // The other node and its participant are gone: so are its endpoints.
  CHECK(alphanav::test::wait_until(
      [&] { return !find(*watcher, "/graph_latched", DiscoveredEndpoint::Kind::Topic, true); }, 30s));
}

TEST_CASE("a serialized client calls a typed service with CDR bytes and gets the reply's bytes") {
  Node server({"bytes_server", "/", {}, {}, std::make_shared<Context>()});
  auto srv = server.create_service<nav_msgs::srv::GetPlan>(
      "/bytes_plan", [](const nav_msgs::srv::GetPlan::Request& req, nav_msgs::srv::GetPlan::Response& res) {
        res.plan().header().frame_id(req.goal().header().frame_id());
        res.plan().poses({req.start(), req.goal()});
      });
  Node bridge({"bytes_bridge", "/", {}, {}, std::make_shared<Context>()});
  auto client = bridge.create_serialized_client("/bytes_plan", "nav_msgs::srv::dds_::GetPlan_Request_",
                                                "nav_msgs::srv::dds_::GetPlan_Response_");
  server.start();
  bridge.start();
  REQUIRE(client->wait_for_service(30000ms));
  // The request's bytes, as a client that does not have our types would write them.
  nav_msgs::srv::GetPlan_Request req;
  req.goal().header().frame_id("map");
  req.goal().pose().position().x(2.5);
  nav_msgs::srv::GetPlan_RequestPubSubType req_type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(req_type.getSerializedSizeProvider(&req)());
  REQUIRE(req_type.serialize(&req, &payload));
  SerializedMessage bytes;
  bytes.data.assign(payload.data, payload.data + payload.length);

  std::mutex m;
  std::optional<SerializedClient::Result> got;
  client->async_send_request(bytes, 30s, [&](SerializedClient::Result&& r) {
    std::lock_guard<std::mutex> lock(m);
    got = std::move(r);
  });
  REQUIRE(alphanav::test::wait_until(
      [&] {
        std::lock_guard<std::mutex> lock(m);
        return got.has_value();
      },
      30s));
  std::lock_guard<std::mutex> lock(m);
  REQUIRE(got->ok());
  nav_msgs::srv::GetPlan_ResponsePubSubType res_type;
  eprosima::fastrtps::rtps::SerializedPayload_t back(static_cast<std::uint32_t>(got->response.data.size()));
  std::memcpy(back.data, got->response.data.data(), got->response.data.size());
  back.length = static_cast<std::uint32_t>(got->response.data.size());
  nav_msgs::srv::GetPlan_Response res;
  REQUIRE(res_type.deserialize(&back, &res));
  REQUIRE(res.plan().poses().size() == 2);
  CHECK(res.plan().poses()[1].pose().position().x() == 2.5);
  CHECK(res.plan().header().frame_id() == "map");
  // Bytes that are no GetPlan request are refused before anything is sent.
  CHECK_THROWS_WITH(client->async_send_request({{0, 1, 0, 0, 9}}, 1s, [](SerializedClient::Result&&) {}),
                    Catch::Contains("GetPlan_Request_"));
  bridge.stop();
  server.stop();
}
