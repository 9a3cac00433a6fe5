// Publishes ros_discovery_info (rmw_dds_common ParticipantEntitiesInfo) for this
// process' participant, listing each node with the GIDs of its readers and
// writers, so `ros2 node list` and `ros2 node info` see our nodes.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "alphanav/runtime/gid.hpp"

#include <fastdds/dds/subscriber/DataReaderListener.hpp>

namespace eprosima::fastdds::dds {
class DataReader;
class DataWriter;
class Topic;
}  // namespace eprosima::fastdds::dds

namespace alphanav::runtime {

class Context;

class GraphPublisher {
 public:
  explicit GraphPublisher(Context& context);
  ~GraphPublisher();
  GraphPublisher(const GraphPublisher&) = delete;
  GraphPublisher& operator=(const GraphPublisher&) = delete;

  void add_node(const std::string& ns, const std::string& name);
  void remove_node(const std::string& ns, const std::string& name);
  void add_reader(const std::string& ns, const std::string& name, const Gid& gid);
  void remove_reader(const std::string& ns, const std::string& name, const Gid& gid);
  void add_writer(const std::string& ns, const std::string& name, const Gid& gid);
  void remove_writer(const std::string& ns, const std::string& name, const Gid& gid);
  /// "/ns/name" of this process' node that owns `writer`, or "".
  std::string node_of_writer(const Gid& writer) const;

 private:
  struct NodeEntities {
    std::set<Gid> readers;
    std::set<Gid> writers;
  };
  void publish_locked();
  Context& context_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, std::string>, NodeEntities> nodes_;
};

/// Reads every participant's ros_discovery_info (as rmw_dds_common's graph
/// cache does) to name the node behind a writer GID: who sent a bad message.
class GraphCache : private eprosima::fastdds::dds::DataReaderListener {
 public:
  explicit GraphCache(Context& context);
  ~GraphCache() override;
  GraphCache(const GraphCache&) = delete;
  GraphCache& operator=(const GraphCache&) = delete;

  /// "/ns/name" of the node that announced `writer`, or "" while unknown.
  std::string node_of_writer(const Gid& writer) const;

 private:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
  Context& context_;
  eprosima::fastdds::dds::Topic* topic_ = nullptr;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  mutable std::mutex mutex_;
  std::map<Gid, std::map<Gid, std::string>> writers_;  // participant -> writer -> node
};

}  // namespace alphanav::runtime
