// ros_discovery_info is how `ros2 node list` learns which nodes live in a
// participant: read it as rmw_dds_common does, from another participant.
#include <catch2/catch.hpp>

#include <rmw_dds_common/msg/ParticipantEntitiesInfo.h>
#include <rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h>
#include <std_msgs/msg/String.h>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <algorithm>
#include <thread>

#include "alphanav/runtime/context.hpp"
#include "alphanav/runtime/node.hpp"

using namespace alphanav::runtime;
using namespace std::chrono_literals;
namespace fdds = eprosima::fastdds::dds;

namespace {
bool same_gid(const rmw_dds_common::msg::Gid& a, const Gid& b) {
  return std::equal(b.begin(), b.end(), a.data().begin());
}
}  // namespace

TEST_CASE("ros_discovery_info lists our nodes with their writer and reader GIDs") {
  auto ours = Context::default_context();
  Node node({"probe_node", "/probe_ns", {}, {}, ours});
  auto pub = node.create_publisher<std_msgs::msg::String>("probe_topic", QoS::default_profile());
  auto sub = node.create_subscription<std_msgs::msg::String>("probe_in", QoS::default_profile(),
                                                             [](const std_msgs::msg::String&) {});

  auto observer = std::make_shared<Context>();
  fdds::TypeSupport type(new rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType());
  CHECK(std::string(type.get_type_name()) == "rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_");
  fdds::Topic* topic = observer->acquire_topic("ros_discovery_info", type);
  fdds::DataReaderQos qos = observer->subscriber()->get_default_datareader_qos();
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 100;  // unkeyed: depth spans every participant publishing it
  fdds::DataReader* reader = observer->subscriber()->create_datareader(topic, qos);
  REQUIRE(reader != nullptr);

  bool found = false;
  for (int i = 0; i < 50 && !found; ++i) {
    rmw_dds_common::msg::ParticipantEntitiesInfo info;
    fdds::SampleInfo si;
    while (reader->take_next_sample(&info, &si) == ReturnCode_t::RETCODE_OK) {
      if (!si.valid_data) continue;
      for (const auto& n : info.node_entities_info_seq()) {
        if (n.node_name() != "probe_node") continue;
        CHECK(n.node_namespace() == "/probe_ns");
        const bool has_writer = std::any_of(n.writer_gid_seq().begin(), n.writer_gid_seq().end(),
                                            [&](const auto& g) { return same_gid(g, pub->gid()); });
        const bool has_reader = std::any_of(n.reader_gid_seq().begin(), n.reader_gid_seq().end(),
                                            [&](const auto& g) { return same_gid(g, sub->gid()); });
        found = has_writer && has_reader;
      }
    }
    if (!found) std::this_thread::sleep_for(100ms);
  }
  CHECK(found);
  observer->subscriber()->delete_datareader(reader);
  observer->release_topic(topic);
}
