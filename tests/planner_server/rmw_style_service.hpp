// A ROS 2 service client as rmw_fastrtps writes one, on raw Fast DDS and none
// of alphanav's runtime: a request writer on rq<name>Request and a reply reader
// on rr<name>Reply (rmw_qos_profile_services_default), the request carrying
// related_sample_identity.writer_guid = the reply reader's GUID, a reply taken
// only when its related_sample_identity is {that GUID, the request's sequence
// number}. Shared by the tests' GetPlan and action clients.
#pragma once

#include <fastdds/rtps/common/WriteParams.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <thread>

#include "alphanav/runtime/discovery.hpp"

namespace rmw_style {

/// One participant (discovery from the environment, as alphanav's), with a publisher and a subscriber.
struct Participant {
  eprosima::fastdds::dds::DomainParticipant* dds = nullptr;
  eprosima::fastdds::dds::Publisher* publisher = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber = nullptr;
  Participant() {
    using namespace eprosima::fastdds::dds;
    auto* factory = DomainParticipantFactory::get_instance();
    DomainParticipantQos pqos = factory->get_default_participant_qos();
    const auto discovery = alphanav::runtime::discovery_options_from_env();
    alphanav::runtime::apply_discovery(discovery, pqos);
    dds = factory->create_participant(discovery.domain_id, pqos);
    publisher = dds->create_publisher(PUBLISHER_QOS_DEFAULT);
    subscriber = dds->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  }
  ~Participant() {
    dds->delete_contained_entities();
    eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->delete_participant(dds);
  }
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
};

template <class Req, class Rep>
class Service {
 public:
  /// `name`: the service's full name ("/plan"); the types as fastddsgen generates them (owned after this).
  Service(Participant& p, const std::string& name, eprosima::fastdds::dds::TopicDataType* req_type,
          eprosima::fastdds::dds::TopicDataType* rep_type) {
    using namespace eprosima::fastdds::dds;
    TypeSupport rq(req_type), rr(rep_type);
    rq.register_type(p.dds);
    rr.register_type(p.dds);
    DataWriterQos wq = p.publisher->get_default_datawriter_qos();
    wq.reliability().kind = RELIABLE_RELIABILITY_QOS;
    wq.history().kind = KEEP_LAST_HISTORY_QOS;
    wq.history().depth = 10;
    DataReaderQos q = p.subscriber->get_default_datareader_qos();
    q.reliability().kind = RELIABLE_RELIABILITY_QOS;
    q.history().kind = KEEP_LAST_HISTORY_QOS;
    q.history().depth = 10;
    writer_ = p.publisher->create_datawriter(
        p.dds->create_topic("rq" + name + "Request", rq.get_type_name(), TOPIC_QOS_DEFAULT), wq);
    reader_ = p.subscriber->create_datareader(
        p.dds->create_topic("rr" + name + "Reply", rr.get_type_name(), TOPIC_QOS_DEFAULT), q);
  }
  /// The server's request reader and reply writer both match ours (it replies
  /// once its writer matches our reader).
  bool matched() const {
    eprosima::fastdds::dds::PublicationMatchedStatus pm;
    eprosima::fastdds::dds::SubscriptionMatchedStatus sm;
    writer_->get_publication_matched_status(pm);
    reader_->get_subscription_matched_status(sm);
    return pm.current_count > 0 && sm.current_count > 0;
  }
  /// Waits for matched() until `deadline` passes; false then.
  bool wait_matched(std::chrono::seconds deadline) const {
    const auto end = std::chrono::steady_clock::now() + deadline;
    while (!matched()) {
      if (std::chrono::steady_clock::now() >= end) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return true;
  }
  /// One call: false when no correlated reply came within `deadline`.
  bool call(const Req& req, Rep& rep, std::chrono::seconds deadline = std::chrono::seconds(60)) {
    const auto sent = send(req);
    return sent && wait_reply(*sent, rep, deadline);
  }
  /// Sends a request without waiting: its sequence number, nullopt when DDS refused it.
  std::optional<eprosima::fastrtps::rtps::SequenceNumber_t> send(const Req& req) {
    eprosima::fastrtps::rtps::WriteParams params;
    params.related_sample_identity().writer_guid(reader_->guid());  // rmw_fastrtps: "reply to this reader"
    if (!writer_->write(const_cast<Req*>(&req), params)) return std::nullopt;
    return params.sample_identity().sequence_number();
  }
  /// The reply to request `seq`; replies to the others that come meanwhile are kept for their own wait.
  bool wait_reply(const eprosima::fastrtps::rtps::SequenceNumber_t& seq, Rep& rep,
                  std::chrono::seconds deadline = std::chrono::seconds(60)) {
    using namespace eprosima::fastdds::dds;
    const auto end = std::chrono::steady_clock::now() + deadline;
    while (true) {
      SampleInfo info;
      Rep r;
      while (reader_->take_next_sample(&r, &info) == ReturnCode_t::RETCODE_OK) {
        const auto& rel = info.related_sample_identity;
        if (info.valid_data && rel.writer_guid() == reader_->guid())
          early_.emplace(rel.sequence_number().to64long(), r);
      }
      if (auto it = early_.find(seq.to64long()); it != early_.end()) {
        rep = it->second;
        early_.erase(it);
        return true;
      }
      if (std::chrono::steady_clock::now() >= end) return false;
      reader_->wait_for_unread_message(Duration_t(0, 50000000));
    }
  }

 private:
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  std::map<std::uint64_t, Rep> early_;  // replies taken while waiting for another, by sequence number
};

}  // namespace rmw_style
