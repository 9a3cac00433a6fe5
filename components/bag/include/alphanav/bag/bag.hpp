// ROS 2 bags as rosbag2 lays them out with its MCAP storage: a folder with
// `<folder>_0.mcap` and `metadata.yaml` (so `ros2 bag info DIR` works), or a
// single .mcap. The MCAP file: profile "ros2", one Schema per type (ros2msg
// text), one Channel per topic (message encoding cdr, metadata
// offered_qos_profiles as rosbag2 writes the YAML, and the type hash). Pure:
// no DDS; the recorder and player components adapt it.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "alphanav/mcap/reader.hpp"
#include "alphanav/mcap/writer.hpp"

namespace alphanav::bag {

/// The QoS of one publisher as rosbag2 records it (offered_qos_profiles).
/// Discovery does not tell history or depth: they go as rosbag2 writes them
/// then (history unknown, depth 0).
struct OfferedQos {
  bool reliable = true;
  bool transient_local = false;
};

/// offered_qos_profiles: one YAML entry per publisher, in Humble's layout
/// (numbers; Jazzy reads it too).
std::string offered_qos_yaml(const std::vector<OfferedQos>& profiles);
/// Reads offered_qos_profiles in Humble's (numbers) or Jazzy's (names)
/// layout. Throws McapError naming `topic` when it is not that YAML.
std::vector<OfferedQos> parse_offered_qos(const std::string& yaml, const std::string& topic);

struct TopicInfo {
  std::string name;       ///< "/costmap"
  std::string type;       ///< "nav_msgs/msg/OccupancyGrid"
  std::string schema;     ///< ros2msg text ("" when the writer had none)
  std::string type_hash;  ///< "RIHS01_…" or ""
  std::vector<OfferedQos> qos;
};

struct WriterOptions {
  mcap::Compression compression = mcap::Compression::kZstd;
  std::size_t chunk_size = 1u << 20;  ///< [bytes]
  std::string ros_distro = "jazzy";
};

/// Writes a bag folder. The folder must not exist (as rosbag2: a bag is never
/// overwritten); it is created with its parents. Throws McapError naming it.
class Writer {
 public:
  Writer(const std::string& folder, WriterOptions options = {});
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// A topic; returns its channel id. The type's schema is shared by its topics.
  std::uint16_t add_topic(const TopicInfo& topic);
  /// `log_ns` [ns]: received; `publish_ns` [ns]: the sample's source stamp.
  void write(std::uint16_t topic, std::uint64_t log_ns, std::uint64_t publish_ns, const std::uint8_t* data,
             std::size_t size);
  /// Closes the MCAP file and writes metadata.yaml. Throws McapError.
  void close();

  const std::string& folder() const { return folder_; }
  const mcap::Statistics& statistics() const { return mcap_->statistics(); }

 private:
  std::string folder_, file_name_;
  WriterOptions options_;
  std::unique_ptr<mcap::Writer> mcap_;
  std::map<std::string, std::uint16_t> schema_ids_;
  std::vector<TopicInfo> topics_;
  std::vector<std::uint32_t> sequences_;
  bool closed_ = false;
};

/// A bag to read: a folder (its metadata.yaml names the files; without one,
/// the folder's only .mcap) or an .mcap file. Throws McapError naming what
/// is missing.
class Reader {
 public:
  explicit Reader(const std::string& path);

  /// The MCAP files, in order.
  const std::vector<std::unique_ptr<mcap::Reader>>& files() const { return files_; }
  /// Every topic of every file, by channel topic name.
  std::vector<TopicInfo> topics() const;
  /// Messages of all files, in order, each with its topic.
  void for_each_message(const std::function<bool(const mcap::Message&, const mcap::Channel&)>& f);
  /// What the bag says about itself, for `alphanav bag info`.
  std::string info() const;

 private:
  std::string path_;
  std::vector<std::unique_ptr<mcap::Reader>> files_;
  bool has_metadata_ = false;
};

}  // namespace alphanav::bag
