// The process' DDS context: one DomainParticipant shared by every node of the
// process (as rclcpp does), one DDS Publisher and Subscriber, a topic cache and
// the graph publisher. Nodes and their entities hold it by shared_ptr, so it
// is deleted after the last of them.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <fastdds/dds/topic/TypeSupport.hpp>

#include "alphanav/runtime/discovery.hpp"
#include "alphanav/runtime/topic_graph.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipant;
class DomainParticipantFactory;
class Publisher;
class Subscriber;
class Topic;
}  // namespace eprosima::fastdds::dds

namespace alphanav::runtime {

class GraphCache;
class GraphPublisher;

struct ContextOptions {
  DiscoveryOptions discovery = discovery_options_from_env();
  std::string enclave = "/";
};

class Context {
 public:
  explicit Context(ContextOptions options = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  /// The process-wide context, created on first use from the environment.
  static std::shared_ptr<Context> default_context();
  /// Drops the process-wide reference (entities still holding it keep it alive).
  static void reset_default_context();

  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }
  GraphPublisher& graph() { return *graph_; }
  /// Every participant's nodes and their writers, as announced on ros_discovery_info.
  const GraphCache& graph_cache() const { return *graph_cache_; }
  const DiscoveryOptions& discovery() const { return options_.discovery; }
  /// What it was made with: another context like it (a bridge's own) takes these.
  const ContextOptions& options() const { return options_; }
  /// The topics and services the other participants announced.
  const TopicGraph& topic_graph() const { return *topic_graph_; }

  /// Registers `type` (once per name) and returns the shared Topic for `dds_name`,
  /// creating it on first use. Balanced by release_topic. Throws DdsError.
  eprosima::fastdds::dds::Topic* acquire_topic(const std::string& dds_name, eprosima::fastdds::dds::TypeSupport type);
  void release_topic(eprosima::fastdds::dds::Topic* topic);

 private:
  ContextOptions options_;
  std::shared_ptr<eprosima::fastdds::dds::DomainParticipantFactory> factory_;
  std::unique_ptr<TopicGraph> topic_graph_;  // the participant's listener: outlives it
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::unique_ptr<GraphPublisher> graph_;
  std::unique_ptr<GraphCache> graph_cache_;
  std::mutex topics_mutex_;
  struct TopicRef {
    eprosima::fastdds::dds::Topic* topic;
    int refs;
  };
  std::map<std::string, TopicRef> topics_;
};

}  // namespace alphanav::runtime
