// The ROS 2 distribution whose graph wire format this process speaks, chosen
// at run time so one binary serves both: Humble's ros_discovery_info carries
// 24-byte Gids, Iron's, Jazzy's and later ones 16-byte Gids.
//
// From set_ros_distro() (`alphanav run --ros-distro`, or a launch file's
// `ros_distro:`), else ROS_DISTRO (every ROS 2 setup.bash sets it), else jazzy.
// Read once, when the first participant is made: set it before that.
#pragma once

#include <cstddef>
#include <string>

namespace alphanav::runtime {

enum class RosDistro { kHumble, kJazzy };

struct RosDistroChoice {
  RosDistro distro = RosDistro::kJazzy;
  std::string name;    ///< as given ("humble", "rolling", ...), or "jazzy" by default
  std::string source;  ///< "--ros-distro", "launch file", "ROS_DISTRO" or "default"
};

/// Maps a distribution's name: foxy, galactic, humble (and the older ones)
/// → kHumble; any other (iron, jazzy, kilted, rolling, a later one) → kJazzy.
/// Throws ConfigError for an empty name or one that is not lower-case letters.
RosDistro parse_ros_distro(const std::string& name);

/// Chooses the distribution (`source` names who chose it, for the log).
/// Throws ConfigError as parse_ros_distro, or once a participant exists and
/// the choice would change it.
void set_ros_distro(const std::string& name, const std::string& source);
/// The choice in effect; the first call fixes it for the process' life.
const RosDistroChoice& ros_distro();
/// "jazzy (16-byte Gid, from ROS_DISTRO)": for the start log and --help.
std::string ros_distro_text(const RosDistroChoice& c);

/// Bytes of rmw_dds_common/msg/Gid on the wire: 24 (Humble) or 16.
inline std::size_t gid_wire_size(RosDistro d) {
  return d == RosDistro::kHumble ? 24 : 16;
}

}  // namespace alphanav::runtime
