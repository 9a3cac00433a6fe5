#include "alphanav/runtime/discovery.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <cstdlib>
#include <sstream>

#include "alphanav/runtime/errors.hpp"

namespace alphanav::runtime {
namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

DiscoveryOptions parse_discovery_options(const char* domain_id, const char* range, const char* static_peers,
                                         const char* localhost_only) {
  DiscoveryOptions out;
  if (domain_id != nullptr && *domain_id != '\0') {
    char* end = nullptr;
    const long id = std::strtol(domain_id, &end, 10);
    if (*end != '\0' || id < 0 || id > 232)
      throw ConfigError(std::string("ROS_DOMAIN_ID='") + domain_id + "' must be an integer in 0..232");
    out.domain_id = static_cast<unsigned>(id);
  }
  const std::string r = range != nullptr ? range : "";
  if (r.empty()) {
    out.range = (localhost_only != nullptr && std::string(localhost_only) == "1") ? DiscoveryRange::Localhost
                                                                                  : DiscoveryRange::Subnet;
  } else if (r == "LOCALHOST") {
    out.range = DiscoveryRange::Localhost;
  } else if (r == "SUBNET") {
    out.range = DiscoveryRange::Subnet;
  } else if (r == "OFF") {
    out.range = DiscoveryRange::Off;
  } else if (r == "SYSTEM_DEFAULT") {
    out.range = DiscoveryRange::SystemDefault;
  } else {
    out.range = DiscoveryRange::Localhost;  // what rcl does with an invalid value
    out.warnings.push_back("invalid ROS_AUTOMATIC_DISCOVERY_RANGE='" + r +
                           "' (use LOCALHOST, SUBNET, OFF or SYSTEM_DEFAULT); assuming LOCALHOST");
  }
  if (static_peers != nullptr) {
    std::stringstream ss(static_peers);
    std::string peer;
    while (std::getline(ss, peer, ';'))
      if (!peer.empty()) out.static_peers.push_back(peer);
  }
  return out;
}

DiscoveryOptions discovery_options_from_env() {
  return parse_discovery_options(std::getenv("ROS_DOMAIN_ID"), std::getenv("ROS_AUTOMATIC_DISCOVERY_RANGE"),
                                 std::getenv("ROS_STATIC_PEERS"), std::getenv("ROS_LOCALHOST_ONLY"));
}

std::string discovery_range_name(DiscoveryRange range) {
  switch (range) {
    case DiscoveryRange::Localhost:
      return "LOCALHOST";
    case DiscoveryRange::Subnet:
      return "SUBNET";
    case DiscoveryRange::Off:
      return "OFF";
    case DiscoveryRange::SystemDefault:
      return "SYSTEM_DEFAULT";
  }
  return "SUBNET";
}

void apply_discovery(const DiscoveryOptions& options, dds::DomainParticipantQos& qos) {
  auto& builtin = qos.wire_protocol().builtin;
  auto unicast_only = [&builtin]() {
    builtin.metatrafficMulticastLocatorList.clear();
    // A unicast locator with no address/port stops Fast DDS from adding its
    // default multicast one; it is filled in with the default port.
    builtin.metatrafficUnicastLocatorList.push_back(Locator_t());
  };
  switch (options.range) {
    case DiscoveryRange::SystemDefault:
    case DiscoveryRange::Subnet:
      break;
    case DiscoveryRange::Off:
      qos.allocation().participants.initial = 1;
      qos.allocation().participants.maximum = 1;
      qos.allocation().participants.increment = 0;
      unicast_only();
      break;
    case DiscoveryRange::Localhost: {
      unicast_only();
      qos.transport().use_builtin_transports = false;
      auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
      // Room for a 2000x2000 costmap in one segment.
      shm->segment_size(8 * 1024 * 1024);
      qos.transport().user_transports.push_back(shm);
      auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
      udp->interfaceWhiteList.emplace_back("127.0.0.1");
      // Unicast discovery probes participant ports 0..31 on 127.0.0.1: up to
      // 32 processes per host (rmw_fastrtps' choice).
      udp->maxInitialPeersRange = 32;
      qos.transport().user_transports.push_back(udp);
      Locator_t localhost;
      IPLocator::setIPv4(localhost, "127.0.0.1");
      builtin.initialPeersList.push_back(localhost);
      break;
    }
  }
  if (options.range == DiscoveryRange::Localhost || options.range == DiscoveryRange::Subnet) {
    for (const auto& peer : options.static_peers) {
      Locator_t loc;
      auto resolved = IPLocator::resolveNameDNS(peer);
      if (resolved.first.empty()) throw ConfigError("ROS_STATIC_PEERS: cannot resolve peer '" + peer + "'");
      IPLocator::setIPv4(loc, *resolved.first.begin());
      builtin.initialPeersList.push_back(loc);
    }
    if (options.range == DiscoveryRange::Subnet && !builtin.initialPeersList.empty()) {
      Locator_t multicast;
      IPLocator::setIPv4(multicast, 239, 255, 0, 1);
      builtin.initialPeersList.push_back(multicast);
    }
  }
}

}  // namespace alphanav::runtime
