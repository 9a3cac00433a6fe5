// Discovery configuration as ROS 2 Jazzy reads it from the environment:
//   ROS_DOMAIN_ID                  0..232 (unset: 0)
//   ROS_AUTOMATIC_DISCOVERY_RANGE  LOCALHOST | SUBNET | OFF | SYSTEM_DEFAULT (unset: SUBNET)
//   ROS_STATIC_PEERS               ';'-separated IPv4 addresses or host names
// LOCALHOST: UDPv4 bound to 127.0.0.1 only, shared memory, initial peer
// 127.0.0.1, no multicast: nothing is sent on any other interface.
#pragma once

#include <string>
#include <vector>

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}

namespace alphanav::runtime {

enum class DiscoveryRange { Localhost, Subnet, Off, SystemDefault };

struct DiscoveryOptions {
  DiscoveryRange range = DiscoveryRange::Subnet;
  std::vector<std::string> static_peers;
  unsigned domain_id = 0;
  std::vector<std::string> warnings;  ///< e.g. an unknown range value that fell back to LOCALHOST
};

/// Reads the variables above. Throws ConfigError for a bad ROS_DOMAIN_ID.
DiscoveryOptions discovery_options_from_env();
DiscoveryOptions parse_discovery_options(const char* domain_id, const char* range, const char* static_peers,
                                         const char* localhost_only);

std::string discovery_range_name(DiscoveryRange range);

/// Applies range and static peers to participant QoS the way rmw_fastrtps does,
/// plus a 127.0.0.1 interface whitelist for LOCALHOST (so Cyclone DDS peers on
/// loopback see 127.0.0.1 locators). SYSTEM_DEFAULT leaves the QoS as loaded
/// from FASTRTPS_DEFAULT_PROFILES_FILE. Throws ConfigError for an unresolvable peer.
void apply_discovery(const DiscoveryOptions& options, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace alphanav::runtime
