// A serialized subscription hands over the CDR bytes as they came, for a
// type named only by its DDS name; a participant never mixes it with a typed
// endpoint of the same type.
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

TEST_CASE("one participant never mixes a typed and a serialized endpoint of one type") {
  Node typed({"mix_typed", "/", {}, {}, std::make_shared<Context>()});
  auto pub = typed.create_publisher<std_msgs::msg::String>("/mix_a", QoS::default_profile());
  CHECK_THROWS_WITH(
      typed.create_serialized_subscription("/mix_b", "std_msgs::msg::dds_::String_", QoS::default_profile(),
                                           [](const SerializedMessage&, const MessageInfo&, std::int64_t) {}),
      Catch::Contains("std_msgs::msg::dds_::String_") && Catch::Contains("another type support") &&
          Catch::Contains("/mix_b"));
  Node serialized({"mix_serialized", "/", {}, {}, std::make_shared<Context>()});
  auto sub =
      serialized.create_serialized_subscription("/mix_c", "std_msgs::msg::dds_::String_", QoS::default_profile(),
                                                [](const SerializedMessage&, const MessageInfo&, std::int64_t) {});
  CHECK_THROWS_WITH(serialized.create_publisher<std_msgs::msg::String>("/mix_d", QoS::default_profile()),
                    Catch::Contains("(serialized)"));
}
