// Serialized endpoints hand over and take the CDR bytes, for a type named
// only by its DDS name; for our own types they share a participant with
// typed endpoints of the same type.
#include <catch2/catch.hpp>

#include <std_msgs/msg/String.h>
#include <std_msgs/msg/StringPubSubTypes.h>

#include <condition_variable>
#include <cstring>
#include <mutex>

#include "../support/wait_until.hpp"
#include "alphanav/runtime/node.hpp"

using namespace alphanav::runtime;
using namespace std::chrono_literals;

TEST_CASE("a serialized subscription gets each sample's CDR bytes, encapsulation first") {
  Node talker({"serialized_talker", "/", {}, {}, std::make_shared<Context>()});
  auto pub = talker.create_publisher<std_msgs::msg::String>("/serialized_probe", QoS::default_profile());
  Node bridge({"serialized_bridge", "/", {}, {}, std::make_shared<Context>()});  // a context of its own
  std::mutex m;
  std::condition_variable cv;
  std::vector<std::uint8_t> got;
  std::int64_t received = 0;
  auto sub = bridge.create_serialized_subscription(
      "/serialized_probe", "std_msgs::msg::dds_::String_", QoS::default_profile(),
      [&](const SerializedMessage& msg, const MessageInfo& info, std::int64_t receive_ns) {
        std::lock_guard<std::mutex> lock(m);
        got = msg.data;
        received = receive_ns;
        CHECK(info.publisher == pub->gid());
        cv.notify_all();
      });
  talker.start();
  bridge.start();
  REQUIRE(pub->wait_for_matched(1, 30000ms));
  std_msgs::msg::String hello;
  hello.data("hello");
  // Until the reader has matched the writer on the writer's side too, a
  // volatile sample may be lost: publish until one arrives (deadline 30 s).
  const bool arrived = alphanav::test::repeat_until([&] { pub->publish(hello); },
                                                    [&] {
                                                      std::lock_guard<std::mutex> lock(m);
                                                      return !got.empty();
                                                    },
                                                    100ms, 30s);
  REQUIRE(arrived);
  std::lock_guard<std::mutex> lock(m);
  // XCDR1 little endian: 00 01 00 00, then the string's length with its NUL, then the text.
  const std::vector<std::uint8_t> want = {0, 1, 0, 0, 6, 0, 0, 0, 'h', 'e', 'l', 'l', 'o', 0};
  REQUIRE(got.size() >= want.size());
  CHECK(std::vector<std::uint8_t>(got.begin(), got.begin() + static_cast<std::ptrdiff_t>(want.size())) == want);
  CHECK(received > 0);
  // The generated type reads the same bytes back.
  std_msgs::msg::StringPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(got.size()));
  std::memcpy(payload.data, got.data(), got.size());
  payload.length = static_cast<std::uint32_t>(got.size());
  std_msgs::msg::String back;
  REQUIRE(type.deserialize(&payload, &back));
  CHECK(back.data() == "hello");
  bridge.stop();
  talker.stop();
}

namespace {
std::vector<std::uint8_t> string_cdr(const std::string& text) {
  std::vector<std::uint8_t> out = {0, 1, 0, 0};
  const auto n = static_cast<std::uint32_t>(text.size() + 1);
  for (int b = 0; b < 4; ++b) out.push_back(static_cast<std::uint8_t>(n >> (8 * b)));
  out.insert(out.end(), text.begin(), text.end());
  out.push_back(0);
  return out;
}
}  // namespace

TEST_CASE("serialized endpoints of our types share one participant with typed ones both ways") {
  // One context: the typed support serves both (msgs/type_registry.hpp).
  Node node({"mix_node", "/", {}, {}, std::make_shared<Context>()});
  std::mutex m;
  std::vector<std::uint8_t> bytes;
  std::string text;
  auto typed_pub = node.create_publisher<std_msgs::msg::String>("/mix_a", QoS::default_profile());
  auto bytes_sub =
      node.create_serialized_subscription("/mix_a", "std_msgs::msg::dds_::String_", QoS::default_profile(),
                                          [&](const SerializedMessage& msg, const MessageInfo&, std::int64_t) {
                                            std::lock_guard<std::mutex> lock(m);
                                            bytes = msg.data;
                                          });
  auto bytes_pub = node.create_serialized_publisher("/mix_b", "std_msgs::msg::dds_::String_", QoS::default_profile());
  auto typed_sub = node.create_subscription<std_msgs::msg::String>("/mix_b", QoS::default_profile(),
                                                                   [&](const std_msgs::msg::String& s) {
                                                                     std::lock_guard<std::mutex> lock(m);
                                                                     text = s.data();
                                                                   });
  node.start();
  std_msgs::msg::String hi;
  hi.data("typed");
  REQUIRE(alphanav::test::repeat_until([&] { typed_pub->publish(hi); },
                                       [&] {
                                         std::lock_guard<std::mutex> lock(m);
                                         return !bytes.empty();
                                       },
                                       100ms, 30s));
  REQUIRE(alphanav::test::repeat_until([&] { CHECK(bytes_pub->publish({string_cdr("as bytes")})); },
                                       [&] {
                                         std::lock_guard<std::mutex> lock(m);
                                         return !text.empty();
                                       },
                                       100ms, 30s));
  std::lock_guard<std::mutex> lock(m);
  const auto want = string_cdr("typed");
  REQUIRE(bytes.size() >= want.size());
  CHECK(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(want.size())) == want);
  CHECK(text == "as bytes");
  // Bytes that are not a String are refused, not sent.
  CHECK_FALSE(bytes_pub->publish({{0, 1, 0, 0, 200, 0, 0, 0, 'x'}}));
  CHECK_FALSE(bytes_pub->publish({{0, 1}}));
  node.stop();
}

TEST_CASE("a serialized reader made first keeps the raw bytes and a typed endpoint after it is refused") {
  Node node({"raw_first", "/", {}, {}, std::make_shared<Context>()});
  auto sub = node.create_serialized_subscription("/raw_first_a", "std_msgs::msg::dds_::String_", QoS::default_profile(),
                                                 [](const SerializedMessage&, const MessageInfo&, std::int64_t) {});
  CHECK_THROWS_WITH(node.create_publisher<std_msgs::msg::String>("/raw_first_b", QoS::default_profile()),
                    Catch::Contains("std_msgs::msg::dds_::String_") && Catch::Contains("(serialized)") &&
                        Catch::Contains("/raw_first_b"));
}

TEST_CASE("a serialized endpoint of a type we do not have carries the bytes as they are") {
  Node node({"raw_node", "/", {}, {}, std::make_shared<Context>()});
  std::mutex m;
  std::vector<std::uint8_t> got;
  auto sub =
      node.create_serialized_subscription("/raw_probe", "other_msgs::msg::dds_::Unknown_", QoS::default_profile(),
                                          [&](const SerializedMessage& msg, const MessageInfo&, std::int64_t) {
                                            std::lock_guard<std::mutex> lock(m);
                                            got = msg.data;
                                          });
  auto pub = node.create_serialized_publisher("/raw_probe", "other_msgs::msg::dds_::Unknown_", QoS::default_profile());
  node.start();
  const std::vector<std::uint8_t> payload = {0, 1, 0, 0, 1, 2, 3, 4, 5};
  REQUIRE(alphanav::test::repeat_until([&] { pub->publish({payload}); },
                                       [&] {
                                         std::lock_guard<std::mutex> lock(m);
                                         return !got.empty();
                                       },
                                       100ms, 30s));
  std::lock_guard<std::mutex> lock(m);
  CHECK(got == payload);
  node.stop();
}
