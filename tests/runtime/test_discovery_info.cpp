// ros_discovery_info is how `ros2 node list` learns which nodes live in a
// participant: read it as rmw_dds_common does, from another participant (raw
// Fast DDS, with the types fastddsgen makes of idl/: Jazzy's layout, the
// default when ROS_DISTRO is unset; run_graph_distros.sh reads both layouts
// with Cyclone).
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

#include "../planner_server/rmw_style_service.hpp"
#include "alphanav/runtime/context.hpp"
#include "alphanav/runtime/node.hpp"
// The runtime's own serializer of the sample (private to it: tested here through its TopicDataType).
#include "../../components/runtime/src/participant_info_type.hpp"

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

  rmw_style::Participant observer;
  fdds::TypeSupport type(new rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType());
  CHECK(std::string(type.get_type_name()) == "rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_");
  REQUIRE(type.register_type(observer.dds) == ReturnCode_t::RETCODE_OK);
  fdds::Topic* topic = observer.dds->create_topic("ros_discovery_info", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::DataReaderQos qos = observer.subscriber->get_default_datareader_qos();
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 100;  // unkeyed: depth spans every participant publishing it
  fdds::DataReader* reader = observer.subscriber->create_datareader(topic, qos);
  REQUIRE(reader != nullptr);

  bool found = false;
  // Polled with a deadline (60 s, for a loaded machine).
  for (int i = 0; i < 600 && !found; ++i) {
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
}

TEST_CASE("ParticipantEntitiesInfoType: both Gid layouts round trip, and a cut or foreign sample is refused") {
  ParticipantEntitiesInfo info;
  info.gid = Gid{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 0, 0, 1, 0xc1};
  info.nodes.push_back({"/ns", "planner_server", {Gid{7}, Gid{8}}, {Gid{9}}});
  info.nodes.push_back({"/", "talker", {}, {Gid{0xaa, 0xbb}}});
  for (const std::size_t size : {std::size_t{16}, std::size_t{24}}) {
    INFO(size << "-byte Gids");
    ParticipantEntitiesInfoType type(size);
    eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&info)());
    REQUIRE(type.serialize(&info, &payload));
    CHECK(payload.length == type.getSerializedSizeProvider(&info)());
    ParticipantEntitiesInfo back;
    REQUIRE(type.deserialize(&payload, &back));
    CHECK(back.gid == info.gid);
    REQUIRE(back.nodes.size() == 2);
    CHECK(back.nodes[0].node_namespace == "/ns");
    CHECK(back.nodes[0].node_name == "planner_server");
    CHECK(back.nodes[0].reader_gids == info.nodes[0].reader_gids);
    CHECK(back.nodes[1].writer_gids == info.nodes[1].writer_gids);
    // Every shorter payload is refused, none read past its end.
    const std::uint32_t full = payload.length;
    for (std::uint32_t cut = 4; cut < full; ++cut) {
      payload.length = cut;
      ParticipantEntitiesInfo partial;
      CHECK_FALSE(type.deserialize(&payload, &partial));
    }
    payload.length = full;
    // Read in the other distribution's layout it is refused (Humble's zero
    // padding would read as Jazzy's node count 0, the rest left unread).
    ParticipantEntitiesInfoType other(size == 16 ? 24 : 16);
    ParticipantEntitiesInfo foreign;
    CHECK_FALSE(other.deserialize(&payload, &foreign));
    // A participant with no nodes yet is a valid sample in both layouts.
    ParticipantEntitiesInfo empty;
    empty.gid = info.gid;
    eprosima::fastrtps::rtps::SerializedPayload_t alone(type.getSerializedSizeProvider(&empty)());
    REQUIRE(type.serialize(&empty, &alone));
    ParticipantEntitiesInfo back_alone;
    CHECK(type.deserialize(&alone, &back_alone));
    CHECK(back_alone.nodes.empty());
  }
}
