// The environment a run is configured by, checked before anything starts: a
// variable set to something that cannot be used is a bad start (ConfigError
// naming the variable, its value and what is allowed), not a default taken in
// silence.
#pragma once

namespace alphanav::runtime {

/// Checks ALPHANAV_LOG_LEVEL (debug|info|warn|error|fatal), ROS_DOMAIN_ID and
/// ROS_AUTOMATIC_DISCOVERY_RANGE (as discovery_options_from_env), and that
/// FASTRTPS_DEFAULT_PROFILES_FILE, when set, names a readable Fast DDS XML
/// profile file. Throws ConfigError for the first problem.
void check_environment();

}  // namespace alphanav::runtime
