// A client's send queue stays within its limit by dropping the oldest
// message data, keeps control messages, and says when a client must go.
#include <catch2/catch.hpp>

#include "alphanav/foxglove/send_queue.hpp"

using alphanav::foxglove::Frame;
using alphanav::foxglove::SendQueue;

namespace {
Frame data(char tag, std::size_t n) {
  return {std::string(n, tag), true, true};
}
Frame control(char tag, std::size_t n) {
  return {std::string(n, tag), false, false};
}
}  // namespace

TEST_CASE("message data past the limit drops the oldest first") {
  SendQueue q(1000);
  for (char c = 'a'; c <= 'j'; ++c) REQUIRE(q.push(data(c, 300)));  // 10 × 300 into 1000
  CHECK(q.bytes() <= 1000);
  CHECK(q.dropped() == 7);
  std::string order;
  while (auto f = q.pop()) order += f->bytes[0];
  CHECK(order == "hij");  // the newest three
  CHECK(q.bytes() == 0);
}

TEST_CASE("control messages are kept while message data gives way around them") {
  SendQueue q(1000);
  REQUIRE(q.push(data('a', 400)));
  REQUIRE(q.push(control('C', 300)));
  REQUIRE(q.push(data('b', 400)));  // 1100: 'a' goes
  CHECK(q.dropped() == 1);
  std::string order;
  while (auto f = q.pop()) order += f->bytes[0];
  CHECK(order == "Cb");
}

TEST_CASE("a frame larger than the limit is dropped itself") {
  SendQueue q(1000);
  REQUIRE(q.push(data('a', 500)));
  REQUIRE(q.push(data('b', 1001)));
  CHECK(q.dropped() == 1);
  CHECK(q.pop()->bytes[0] == 'a');
}

TEST_CASE("control messages past the hard limit mean the client does not read") {
  SendQueue q(1000);
  std::size_t pushed = 0;
  bool ok = true;
  while (ok && pushed < 10 * q.hard_limit()) {
    ok = q.push(control('c', 1000));
    pushed += 1000;
  }
  CHECK_FALSE(ok);
  CHECK(pushed > q.hard_limit());
  CHECK(pushed <= q.hard_limit() + 1000);
}

TEST_CASE("a subscription that ended takes its queued frames along") {
  SendQueue q(10000);
  REQUIRE(q.push({"a1", true, true, 1}));
  REQUIRE(q.push({"b1", true, true, 2}));
  REQUIRE(q.push({"C", false, false, 0}));
  REQUIRE(q.push({"a2", true, true, 1}));
  q.drop_tagged(1);
  std::string order;
  while (auto f = q.pop()) order += f->bytes;
  CHECK(order == "b1C");
  CHECK(q.dropped() == 0);
  CHECK(q.bytes() == 0);
}
