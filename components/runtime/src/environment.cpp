#include "alphanav/runtime/environment.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "alphanav/runtime/discovery.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/logging.hpp"
#include "alphanav/runtime/ros_distro.hpp"

namespace alphanav::runtime {

void check_environment() {
  if (const char* level = std::getenv("ALPHANAV_LOG_LEVEL"); level != nullptr && !parse_log_level(level))
    throw ConfigError(std::string("ALPHANAV_LOG_LEVEL='") + level + "': use debug, info, warn, error or fatal");
  discovery_options_from_env();  // throws for a bad ROS_DOMAIN_ID
  if (const char* distro = std::getenv("ROS_DISTRO"); distro != nullptr && *distro != '\0') {
    try {
      parse_ros_distro(distro);
    } catch (const ConfigError& e) {
      throw ConfigError(std::string("ROS_DISTRO='") + distro + "': " + e.what());
    }
  }
  const char* profiles = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  if (profiles == nullptr || *profiles == '\0') return;
  const std::string path = profiles;
  const std::string where = "FASTRTPS_DEFAULT_PROFILES_FILE='" + path + "'";
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw ConfigError(where + ": no such file");
  if (!std::filesystem::is_regular_file(path, ec)) throw ConfigError(where + ": not a regular file");
  std::ifstream in(path);
  if (!in) throw ConfigError(where + ": cannot be read");
  // Fast DDS logs a profile it cannot parse and goes on with its defaults; a
  // file that is not even XML with a profiles (or dds) root is refused here.
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.find("<profiles") == std::string::npos && head.find("<dds") == std::string::npos)
    throw ConfigError(where + ": not a Fast DDS XML profile (no <profiles> or <dds> element at its start)");
}

}  // namespace alphanav::runtime
