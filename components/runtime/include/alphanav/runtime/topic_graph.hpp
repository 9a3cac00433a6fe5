// The topics and services other participants announce (DDS discovery): what a
// bridge (the Foxglove server) or a recorder can offer, as `ros2 topic list
// -t` sees them. Filled by the participant's discovery callbacks from the
// moment the participant exists, so nothing announced before a reader of it
// is missed; read with snapshot() and polled through version().
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "alphanav/runtime/gid.hpp"

namespace alphanav::runtime {

/// One writer or reader another participant announced.
struct DiscoveredEndpoint {
  enum class Kind { Topic, Request, Reply };
  Gid gid{};
  Gid participant{};        ///< its participant's GUID prefix (entity id zero)
  Kind kind = Kind::Topic;  ///< rt/, rq/…Request or rr/…Reply
  std::string name;         ///< the ROS topic or service name ("/costmap", "/plan")
  std::string ros_type;     ///< "nav_msgs/msg/OccupancyGrid", "nav_msgs/srv/GetPlan_Request"
  std::string dds_type;     ///< as registered: "nav_msgs::msg::dds_::OccupancyGrid_"
  bool writer = false;
  bool reliable = true;
  bool transient_local = false;
};

/// What the graph holds now (another participant's endpoints only).
struct TopicGraphSnapshot {
  std::uint64_t version = 0;
  std::vector<DiscoveredEndpoint> endpoints;
};

class TopicGraph : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  /// Counts each change; equal values: nothing changed in between.
  std::uint64_t version() const;
  TopicGraphSnapshot snapshot() const;

  /// Names the own participant, whose endpoints are left out (the bridge
  /// does not offer back what it publishes for its clients).
  void set_own_participant(const Gid& prefix);

  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;
  /// A participant that left (or whose lease expired) takes its endpoints along.
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;

 private:
  void update(bool present, DiscoveredEndpoint endpoint, const std::string& dds_topic);
  mutable std::mutex mutex_;
  std::uint64_t version_ = 0;
  Gid own_{};
  std::map<Gid, DiscoveredEndpoint> endpoints_;
};

/// One topic as the graph's writers offer it: what a bridge or a recorder
/// subscribes with.
struct TopicOffer {
  std::string ros_type, dds_type;               ///< of the first writer seen
  bool types_agree = true;                      ///< false: writers of several types (nobody can read them all)
  std::vector<bool> reliable, transient_local;  ///< each writer's (as rosbag2 records them)
  bool all_reliable() const;
  bool all_transient_local() const;
};

/// The topics with at least one writer ("/_…" hidden ones only when asked).
std::map<std::string, TopicOffer> topic_offers(const TopicGraphSnapshot& snapshot, bool include_hidden);
/// The services: request readers' name → type ("nav_msgs/srv/GetPlan").
std::map<std::string, std::string> service_offers(const TopicGraphSnapshot& snapshot, bool include_hidden);
/// True for a name with a part starting with '_' ("/planner/_action/status"): ROS 2's hidden names.
bool is_hidden_name(const std::string& name);

/// Splits a DDS topic name as rmw_fastrtps names them: "rt/a" → {Topic, "/a"},
/// "rq/a/bRequest" → {Request, "/a/b"}, "rr/a/bReply" → {Reply, "/a/b"}.
/// False for names that are not ROS topics (DDS' own, ros_discovery_info).
bool parse_dds_topic(const std::string& dds_topic, DiscoveredEndpoint::Kind& kind, std::string& ros_name);

}  // namespace alphanav::runtime
