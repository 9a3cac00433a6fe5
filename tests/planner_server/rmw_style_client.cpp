// A GetPlan client written the way rmw_fastrtps writes one, with raw Fast DDS
// and none of alphanav's runtime: the request carries
// related_sample_identity.writer_guid = the reply reader's GUID, and the reply
// must come back with related_sample_identity = {that GUID, the request's
// sequence number}. Exit 0 for a correlated non-empty plan, 3 for a correlated
// empty one (the server's "no plan"), 1 for no correlated reply.
// Usage: rmw_style_client SERVICE SX SY GX GY
#include <fastdds/rtps/common/WriteParams.h>
#include <nav_msgs/srv/GetPlanPubSubTypes.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "alphanav/runtime/discovery.hpp"

using namespace eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::WriteParams;

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: %s SERVICE SX SY GX GY\n", argv[0]);
    return 2;
  }
  const std::string service = argv[1];
  auto* factory = DomainParticipantFactory::get_instance();
  DomainParticipantQos pqos = factory->get_default_participant_qos();
  const auto discovery = alphanav::runtime::discovery_options_from_env();
  alphanav::runtime::apply_discovery(discovery, pqos);
  DomainParticipant* p = factory->create_participant(discovery.domain_id, pqos);
  TypeSupport req_type(new nav_msgs::srv::GetPlan_RequestPubSubType());
  TypeSupport rep_type(new nav_msgs::srv::GetPlan_ResponsePubSubType());
  req_type.register_type(p);
  rep_type.register_type(p);
  Topic* rq = p->create_topic("rq" + service + "Request", req_type.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* rr = p->create_topic("rr" + service + "Reply", rep_type.get_type_name(), TOPIC_QOS_DEFAULT);
  Publisher* pub = p->create_publisher(PUBLISHER_QOS_DEFAULT);
  Subscriber* sub = p->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  DataWriterQos wq = pub->get_default_datawriter_qos();
  wq.reliability().kind = RELIABLE_RELIABILITY_QOS;
  wq.history().kind = KEEP_LAST_HISTORY_QOS;
  wq.history().depth = 10;
  DataReaderQos rqos = sub->get_default_datareader_qos();
  rqos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  rqos.history().kind = KEEP_LAST_HISTORY_QOS;
  rqos.history().depth = 10;
  DataWriter* writer = pub->create_datawriter(rq, wq);
  DataReader* reader = sub->create_datareader(rr, rqos);
  int rc = 1;
  // Wait (deadline 60 s, for a loaded machine) until the server's request reader and
  // reply writer both match us; the server replies once its writer matches our reader.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    PublicationMatchedStatus pm;
    SubscriptionMatchedStatus sm;
    writer->get_publication_matched_status(pm);
    reader->get_subscription_matched_status(sm);
    if (pm.current_count > 0 && sm.current_count > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  nav_msgs::srv::GetPlan_Request req;
  req.start().header().frame_id("map");
  req.start().pose().position().x(std::stod(argv[2]));
  req.start().pose().position().y(std::stod(argv[3]));
  req.goal().header().frame_id("map");
  req.goal().pose().position().x(std::stod(argv[4]));
  req.goal().pose().position().y(std::stod(argv[5]));
  req.tolerance(0.1f);
  WriteParams params;
  params.related_sample_identity().writer_guid(reader->guid());  // rmw_fastrtps: "reply to this reader"
  writer->write(&req, params);
  const auto sent = params.sample_identity();
  bool answered = false;
  const auto reply_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!answered && std::chrono::steady_clock::now() < reply_deadline) {
    nav_msgs::srv::GetPlan_Response res;
    SampleInfo info;
    while (reader->take_next_sample(&res, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const auto& rel = info.related_sample_identity;
      const bool correlated = rel.writer_guid() == reader->guid() && rel.sequence_number() == sent.sequence_number();
      std::printf("rmw_style_client: reply with %zu poses, correlated %s\n", res.plan().poses().size(),
                  correlated ? "yes" : "NO");
      if (correlated) {
        answered = true;
        rc = res.plan().poses().empty() ? 3 : 0;
      }
    }
    if (!answered) reader->wait_for_unread_message(Duration_t(0, 50000000));
  }
  p->delete_contained_entities();
  factory->delete_participant(p);
  if (!answered) std::printf("rmw_style_client: no correlated reply\n");
  return rc;
}
