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

namespace eprosima::fastdds::dds {
class DataWriter;
}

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

 private:
  struct NodeEntities {
    std::set<Gid> readers;
    std::set<Gid> writers;
  };
  void publish_locked();
  Context& context_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::mutex mutex_;
  std::map<std::pair<std::string, std::string>, NodeEntities> nodes_;
};

}  // namespace alphanav::runtime
