// The Foxglove protocol's messages: what the server writes reads back as the
// spec lays it out (JSON fields, little-endian binary), and every malformed
// client message is refused with an error naming what was wrong.
#include <catch2/catch.hpp>

#include <cstring>

#include "alphanav/foxglove/protocol.hpp"
#include "alphanav/json/json_value.hpp"

using namespace alphanav::foxglove;
using alphanav::json::parse_json;

namespace {
std::uint64_t le(const std::string& s, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int b = bytes - 1; b >= 0; --b) v = (v << 8) | static_cast<std::uint8_t>(s[at + static_cast<std::size_t>(b)]);
  return v;
}
std::string u32(std::uint32_t v) {
  std::string s(4, '\0');
  for (int b = 0; b < 4; ++b) s[static_cast<std::size_t>(b)] = static_cast<char>(v >> (8 * b));
  return s;
}
}  // namespace

TEST_CASE("serverInfo and advertise carry the fields the spec names") {
  ServerInfo info{
      "alphanav /foxglove_server", {"clientPublish", "services"}, {"cdr"}, {{"ROS_DISTRO", "jazzy"}}, "ab12"};
  const auto v = parse_json(server_info_json(info));
  CHECK(v.at("op").as_string() == "serverInfo");
  CHECK(v.at("capabilities").as_array().size() == 2);
  CHECK(v.at("supportedEncodings").as_array()[0].as_string() == "cdr");
  CHECK(v.at("metadata").at("ROS_DISTRO").as_string() == "jazzy");
  CHECK(v.at("sessionId").as_string() == "ab12");

  Channel c{7, "/costmap", "cdr", "nav_msgs/msg/OccupancyGrid", "ros2msg", "std_msgs/Header header\n\"quoted\"\n"};
  const auto a = parse_json(advertise_json({c}));
  const auto& ch = a.at("channels").as_array().at(0);
  CHECK(ch.at("id").as_integer(0, 100) == 7);
  CHECK(ch.at("topic").as_string() == "/costmap");
  CHECK(ch.at("encoding").as_string() == "cdr");
  CHECK(ch.at("schemaName").as_string() == "nav_msgs/msg/OccupancyGrid");
  CHECK(ch.at("schemaEncoding").as_string() == "ros2msg");
  CHECK(ch.at("schema").as_string() == c.schema);  // newlines and quotes survive
  CHECK(parse_json(unadvertise_json({3, 4})).at("channelIds").as_array().size() == 2);
}

TEST_CASE("advertiseServices carries the request and response schemas both ways the spec has had") {
  Service s{2,
            "/plan",
            "nav_msgs/srv/GetPlan",
            {"cdr", "nav_msgs/srv/GetPlan_Request", "ros2msg", "REQ"},
            {"cdr", "nav_msgs/srv/GetPlan_Response", "ros2msg", "RES"}};
  const auto v = parse_json(advertise_services_json({s}));
  const auto& e = v.at("services").as_array().at(0);
  CHECK(e.at("name").as_string() == "/plan");
  CHECK(e.at("type").as_string() == "nav_msgs/srv/GetPlan");
  CHECK(e.at("request").at("schemaName").as_string() == "nav_msgs/srv/GetPlan_Request");
  CHECK(e.at("response").at("schema").as_string() == "RES");
  CHECK(e.at("requestSchema").as_string() == "REQ");
  CHECK(e.at("responseSchema").as_string() == "RES");
}

TEST_CASE("parameterValues writes each ROS parameter type") {
  const auto v = parse_json(parameter_values_json({{"/a.b", true},
                                                   {"/a.i", std::int64_t{-3}},
                                                   {"/a.d", 1.0},
                                                   {"/a.s", std::string("x")},
                                                   {"/a.bytes", std::vector<std::uint8_t>{'M', 'a', 'n'}},
                                                   {"/a.da", std::vector<double>{0.5, 2}}},
                                                  "q1"));
  const auto& p = v.at("parameters").as_array();
  REQUIRE(p.size() == 6);
  CHECK(p[0].at("value").as_bool());
  CHECK(p[1].at("value").as_number() == -3);
  CHECK(p[2].at("type").as_string() == "float64");  // 1.0 stays a double
  CHECK(p[3].at("value").as_string() == "x");
  CHECK(p[4].at("value").as_string() == "TWFu");  // base64
  CHECK(p[4].at("type").as_string() == "byte_array");
  CHECK(p[5].at("type").as_string() == "float64_array");
  CHECK(v.at("id").as_string() == "q1");
}

TEST_CASE("binary frames are laid out little endian with the payload last") {
  const std::string payload("\x00\x01\x00\x00xyz", 7);
  const auto m = message_data_frame(0x01020304, 0x1122334455667788ull, payload);
  REQUIRE(m.size() == kMessageDataHeaderSize + payload.size());
  CHECK(m[0] == 1);
  CHECK(le(m, 1, 4) == 0x01020304);
  CHECK(le(m, 5, 8) == 0x1122334455667788ull);
  CHECK(m.substr(kMessageDataHeaderSize) == payload);

  const auto t = time_frame(42);
  CHECK(t.size() == 9);
  CHECK(t[0] == 2);
  CHECK(le(t, 1, 8) == 42);

  const auto r = service_call_response_frame(5, 6, "cdr", "PAY");
  CHECK(r[0] == 3);
  CHECK(le(r, 1, 4) == 5);
  CHECK(le(r, 5, 4) == 6);
  CHECK(le(r, 9, 4) == 3);
  CHECK(r.substr(13) == "cdrPAY");
}

TEST_CASE("the client's text messages are read with every field") {
  auto s = std::get<Subscribe>(parse_client_text(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":9}]})"));
  REQUIRE(s.subscriptions.size() == 1);
  CHECK(s.subscriptions[0].id == 1);
  CHECK(s.subscriptions[0].channel_id == 9);
  auto u = std::get<Unsubscribe>(parse_client_text(R"({"op":"unsubscribe","subscriptionIds":[1,2]})"));
  CHECK(u.subscription_ids == std::vector<std::uint32_t>{1, 2});
  auto a = std::get<ClientAdvertise>(parse_client_text(
      R"({"op":"advertise","channels":[{"id":3,"topic":"/goal_pose","encoding":"cdr","schemaName":"geometry_msgs/msg/PoseStamped"}]})"));
  REQUIRE(a.channels.size() == 1);
  CHECK(a.channels[0].topic == "/goal_pose");
  CHECK(a.channels[0].schema.empty());
  auto g = std::get<GetParameters>(parse_client_text(R"({"op":"getParameters","parameterNames":["/n.p"],"id":"x"})"));
  CHECK(g.names == std::vector<std::string>{"/n.p"});
  CHECK(g.id == "x");
  CHECK(std::get<GetParameters>(parse_client_text(R"({"op":"getParameters"})")).names.empty());
  CHECK(std::get<Unsupported>(parse_client_text(R"({"op":"subscribeConnectionGraph"})")).op ==
        "subscribeConnectionGraph");
}

TEST_CASE("malformed client text is refused naming what was wrong") {
  CHECK_THROWS_WITH(parse_client_text("{not json"), Catch::Contains("not JSON"));
  CHECK_THROWS_WITH(parse_client_text("[1,2]"), Catch::Contains("JSON object"));
  CHECK_THROWS_WITH(parse_client_text(R"({"subscriptions":[]})"), Catch::Contains("op"));
  CHECK_THROWS_WITH(parse_client_text(R"({"op":"explode"})"), Catch::Contains("unknown op 'explode'"));
  CHECK_THROWS_WITH(parse_client_text(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":2},{"id":2}]})"),
                    Catch::Contains("subscriptions[1]") && Catch::Contains("channelId"));
  CHECK_THROWS_WITH(parse_client_text(R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":2}]})"),
                    Catch::Contains("subscriptions[0].id"));
  CHECK_THROWS_WITH(parse_client_text(R"({"op":"subscribe","subscriptions":[{"id":1.5,"channelId":2}]})"),
                    Catch::Contains("subscriptions[0].id"));
  CHECK_THROWS_WITH(parse_client_text(R"({"op":"advertise","channels":[{"id":1,"topic":5}]})"),
                    Catch::Contains("channels[0].topic"));
  std::string deep(100, '[');
  CHECK_THROWS_AS(parse_client_text(deep), ProtocolError);
  CHECK_THROWS_AS(parse_client_text(std::string(2u << 20, ' ')), ProtocolError);  // over 1 MiB
}

TEST_CASE("the client binary messages are read and short or unknown ones refused") {
  // The views point into the frame: it must outlive them.
  const std::string data_frame = std::string("\x01", 1) + u32(7) + "PAYLOAD";
  const auto m = std::get<ClientMessageData>(parse_client_binary(data_frame));
  CHECK(m.channel_id == 7);
  CHECK(m.payload == "PAYLOAD");
  const std::string call_frame = std::string("\x02", 1) + u32(3) + u32(9) + u32(3) + "cdr" + "REQ";
  const auto r = std::get<ServiceCallRequest>(parse_client_binary(call_frame));
  CHECK(r.service_id == 3);
  CHECK(r.call_id == 9);
  CHECK(r.encoding == "cdr");
  CHECK(r.payload == "REQ");
  CHECK_THROWS_WITH(parse_client_binary(""), Catch::Contains("empty"));
  CHECK_THROWS_WITH(parse_client_binary(std::string("\x01\x02", 2)), Catch::Contains("needs 5"));
  CHECK_THROWS_WITH(parse_client_binary(std::string("\x02", 1) + u32(3) + u32(9) + u32(1000) + "cdr"),
                    Catch::Contains("encoding length 1000"));
  CHECK_THROWS_WITH(parse_client_binary(std::string("\x09", 1)), Catch::Contains("unknown binary opcode 9"));
}

TEST_CASE("text messages are valid UTF-8 whatever bytes a string held") {
  const auto j = status_json(StatusLevel::kInfo, "caf\xc3\xa9 \xff\xfe end \xe2\x82");
  CHECK_THAT(j, Catch::Contains("caf\xc3\xa9"));  // well-formed: kept
  CHECK_THAT(j, Catch::Contains("\xef\xbf\xbd\xef\xbf\xbd end \xef\xbf\xbd\xef\xbf\xbd"));
  CHECK(alphanav::json::parse_json(j).at("message").as_string().find('\xff') == std::string::npos);
}
