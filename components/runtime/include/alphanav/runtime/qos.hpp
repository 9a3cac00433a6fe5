// QoS presets matching ROS 2 (rmw/qos_profiles.h). Only reliability and
// durability decide whether a reader and writer match: a reliable reader never
// matches a best-effort writer, a transient-local reader never a volatile writer.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace eprosima::fastdds::dds {
class DataWriterQos;
class DataReaderQos;
}  // namespace eprosima::fastdds::dds

namespace alphanav::runtime {

enum class Reliability { Reliable, BestEffort };
enum class Durability { Volatile, TransientLocal };
enum class History { KeepLast, KeepAll };

struct QoS {
  Reliability reliability = Reliability::Reliable;
  Durability durability = Durability::Volatile;
  History history = History::KeepLast;
  std::size_t depth = 10;
  double lifespan = 0.0;  ///< [s] how long a written sample stays deliverable (0: forever); writers only

  /// rmw_qos_profile_default: reliable, volatile, keep last 10.
  static QoS default_profile() { return {}; }
  /// rmw_qos_profile_sensor_data: best effort, volatile, keep last 5. Matches
  /// any writer, so it also receives realsense-ros' reliable transient-local images.
  static QoS sensor_data() { return {Reliability::BestEffort, Durability::Volatile, History::KeepLast, 5}; }
  /// Maps and costmaps (nav2_map_server, RViz's Map display): reliable,
  /// transient local, keep last 1. A late-joining reader gets the last sample.
  static QoS latched() { return {Reliability::Reliable, Durability::TransientLocal, History::KeepLast, 1}; }
  /// rmw_qos_profile_services_default.
  static QoS services() { return {}; }
  /// What realsense-ros offers under Fast DDS with SYSTEM_DEFAULT (the Fast DDS
  /// DataWriterQos defaults): reliable, transient local, keep last 1.
  static QoS realsense_default() { return latched(); }
  /// /clock as rclcpp's ClockQoS: best effort, volatile, keep last 1.
  static QoS clock() { return {Reliability::BestEffort, Durability::Volatile, History::KeepLast, 1}; }
  /// ros_discovery_info: reliable, transient local, keep last 1.
  static QoS graph_info() { return latched(); }
  /// /rosout as rcl_qos_profile_rosout_default: reliable, transient local,
  /// keep last 1000, lifespan 10 s (a late reader gets the last 10 s of lines).
  static QoS rosout() {
    QoS q{Reliability::Reliable, Durability::TransientLocal, History::KeepLast, 1000};
    q.lifespan = 10.0;
    return q;
  }
  /// /parameter_events as rmw_qos_profile_parameter_events: reliable, volatile, keep last 1000.
  static QoS parameter_events() { return {Reliability::Reliable, Durability::Volatile, History::KeepLast, 1000}; }

  /// A reader that matches every writer of a topic (foxglove_bridge's and
  /// rosbag2's rule): reliable only when every writer is, transient local
  /// only when every writer is (such a reader never matches a volatile
  /// writer), keep last 10.
  static QoS matching(bool all_writers_reliable, bool all_writers_transient_local) {
    QoS q;
    if (!all_writers_reliable) q.reliability = Reliability::BestEffort;
    if (all_writers_transient_local) q.durability = Durability::TransientLocal;
    return q;
  }

  QoS& keep_last(std::size_t d) {
    history = History::KeepLast;
    depth = d;
    return *this;
  }
  QoS& reliable() {
    reliability = Reliability::Reliable;
    return *this;
  }
  QoS& best_effort() {
    reliability = Reliability::BestEffort;
    return *this;
  }
  QoS& transient_local() {
    durability = Durability::TransientLocal;
    return *this;
  }
  QoS& durability_volatile() {
    durability = Durability::Volatile;
    return *this;
  }

  /// The preset named `name` in parameters: "default", "sensor_data",
  /// "latched", "realsense_default", "services", "clock" (the static functions
  /// above). ConfigError naming `what` and the names otherwise.
  static QoS from_name(const std::string& name, const std::string& what);
  /// Every name from_name accepts, for a parameter's choices.
  static const std::vector<std::string>& profile_names();

  /// Parses "reliable"/"best_effort" and "volatile"/"transient_local"
  /// (ConfigError naming `what` otherwise).
  static Reliability parse_reliability(const std::string& text, const std::string& what);
  static Durability parse_durability(const std::string& text, const std::string& what);
  std::string describe() const;
};

void apply_qos(const QoS& qos, eprosima::fastdds::dds::DataWriterQos& out);
void apply_qos(const QoS& qos, eprosima::fastdds::dds::DataReaderQos& out);
/// Jazzy's endpoint USER_DATA, "typehash=RIHS01_<hex>;" (rmw_dds_common's
/// form, which `ros2 topic info -v` shows), for the DDS type `dds_type_name`;
/// nothing when speaking Humble's graph (its rmw never reads it) or for a
/// type no IDL file of ours defines.
void apply_type_hash(const std::string& dds_type_name, eprosima::fastdds::dds::DataWriterQos& out);
void apply_type_hash(const std::string& dds_type_name, eprosima::fastdds::dds::DataReaderQos& out);

}  // namespace alphanav::runtime
