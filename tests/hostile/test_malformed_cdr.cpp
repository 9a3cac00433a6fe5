// A peer that sends bytes which are not the type it names: a plain Fast DDS
// writer (not our runtime) registers "nav2_msgs::msg::dds_::Costmap_" with a
// type support that writes whatever bytes it is given, and sends the CDR
// fuzzing found (a string Fast CDR refuses with BadParamException), then a
// good costmap. Our typed subscriber must drop the first, stay alive, and take
// the second.
#include <nav2_msgs/msg/Costmap.h>
#include <nav2_msgs/msg/CostmapPubSubTypes.h>
#include <catch2/catch.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include <atomic>
#include <cstring>
#include <fstream>
#include <iterator>

#include "../support/wait_until.hpp"
#include "alphanav/runtime/discovery.hpp"
#include "alphanav/runtime/node.hpp"

using namespace alphanav;
using namespace std::chrono_literals;
namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

// Sends a std::vector<uint8_t> as it is, under another type's name.
class RawBytesType : public fdds::TopicDataType {
 public:
  explicit RawBytesType(const std::string& name) {
    setName(name.c_str());
    m_typeSize = 1 << 20;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, rtps::SerializedPayload_t* payload) override {
    const auto& bytes = *static_cast<std::vector<std::uint8_t>*>(data);
    if (bytes.size() > payload->max_size) return false;
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<std::uint32_t>(bytes.size());
    return true;
  }
  bool deserialize(rtps::SerializedPayload_t*, void*) override { return false; }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return static_cast<std::uint32_t>(static_cast<std::vector<std::uint8_t>*>(data)->size()); };
  }
  void* createData() override { return new std::vector<std::uint8_t>(); }
  void deleteData(void* data) override { delete static_cast<std::vector<std::uint8_t>*>(data); }
  bool getKey(void*, rtps::InstanceHandle_t*, bool) override { return false; }
};

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  REQUIRE(f);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("a sample that is not its type is dropped and the subscriber takes the next one") {
  std::atomic<int> received{0};
  runtime::Node node({"malformed_cdr_listener", "/", {}, {}, nullptr});
  auto sub = node.create_subscription<nav2_msgs::msg::Costmap>("fuzz_costmap_raw", runtime::QoS::default_profile(),
                                                               [&](const nav2_msgs::msg::Costmap& m) {
                                                                 if (m.metadata().size_x() == 3) ++received;
                                                               });
  node.start();

  fdds::DomainParticipantQos pqos = fdds::PARTICIPANT_QOS_DEFAULT;
  const auto options = runtime::discovery_options_from_env();
  runtime::apply_discovery(options, pqos);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* peer = factory->create_participant(options.domain_id, pqos);
  REQUIRE(peer != nullptr);
  fdds::TypeSupport raw(new RawBytesType("nav2_msgs::msg::dds_::Costmap_"));
  REQUIRE(raw.register_type(peer) == ReturnCode_t::RETCODE_OK);
  fdds::Topic* topic = peer->create_topic("rt/fuzz_costmap_raw", raw.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Publisher* publisher = peer->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::DataWriterQos wqos = fdds::DATAWRITER_QOS_DEFAULT;
  wqos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  wqos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
  fdds::DataWriter* writer = publisher->create_datawriter(topic, wqos);
  REQUIRE(writer != nullptr);
  REQUIRE(test::wait_until(
      [&] {
        fdds::PublicationMatchedStatus s;
        writer->get_publication_matched_status(s);
        return s.current_count > 0;
      },
      20s));

  // The fuzzer's input: its first byte chose the message type (1: nav2 Costmap).
  auto bad = read_file(std::string(ALPHANAV_SOURCE_DIR) + "/tests/hostile/fuzz/fuzz_messages/costmap_bad_param");
  REQUIRE(bad.size() > 1);
  bad.erase(bad.begin());
  nav2_msgs::msg::Costmap good;
  good.metadata().size_x(3);
  good.metadata().size_y(1);
  good.data({0, 1, 2});
  nav2_msgs::msg::CostmapPubSubType typed;
  rtps::SerializedPayload_t payload(typed.getSerializedSizeProvider(&good)());
  REQUIRE(typed.serialize(&good, &payload));
  std::vector<std::uint8_t> good_bytes(payload.data, payload.data + payload.length);

  REQUIRE(writer->write(&bad));
  REQUIRE(writer->write(&good_bytes));
  CHECK(test::wait_until([&] { return received.load() == 1; }, 20s));
  CHECK(received.load() == 1);

  publisher->delete_datawriter(writer);
  peer->delete_publisher(publisher);
  peer->delete_topic(topic);
  factory->delete_participant(peer);
  node.stop();
}
