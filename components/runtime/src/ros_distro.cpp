#include "alphanav/runtime/ros_distro.hpp"

#include <cstdlib>
#include <mutex>
#include <optional>

#include "alphanav/runtime/errors.hpp"

namespace alphanav::runtime {

namespace {
std::mutex mutex;
std::optional<RosDistroChoice> chosen;  // by set_ros_distro
std::optional<RosDistroChoice> fixed;   // once ros_distro() was read

RosDistroChoice choice(const std::string& name, const std::string& source) {
  return {parse_ros_distro(name), name, source};
}
}  // namespace

RosDistro parse_ros_distro(const std::string& name) {
  if (name.empty()) throw ConfigError("ROS 2 distribution: an empty name (use humble, jazzy, or a later one)");
  for (const char c : name)
    if (c < 'a' || c > 'z')
      throw ConfigError("ROS 2 distribution '" + name +
                        "': a distribution's name is lower-case letters (humble, jazzy)");
  // The distributions before Iron put 24-byte Gids in ros_discovery_info.
  for (const char* old : {"ardent", "bouncy", "crystal", "dashing", "eloquent", "foxy", "galactic", "humble"})
    if (name == old) return RosDistro::kHumble;
  return RosDistro::kJazzy;
}

void set_ros_distro(const std::string& name, const std::string& source) {
  const RosDistroChoice c = choice(name, source);
  std::lock_guard<std::mutex> lock(mutex);
  if (fixed && fixed->distro != c.distro)
    throw ConfigError("ROS 2 distribution '" + name + "' (" + source + ") comes after this process began speaking " +
                      ros_distro_text(*fixed));
  chosen = c;
}

const RosDistroChoice& ros_distro() {
  std::lock_guard<std::mutex> lock(mutex);
  if (!fixed) {
    if (chosen) {
      fixed = chosen;
    } else if (const char* env = std::getenv("ROS_DISTRO"); env != nullptr && *env != '\0') {
      fixed = choice(env, "ROS_DISTRO");
    } else {
      fixed = RosDistroChoice{RosDistro::kJazzy, "jazzy", "default"};
    }
  }
  return *fixed;
}

std::string ros_distro_text(const RosDistroChoice& c) {
  return c.name + " (" + std::to_string(gid_wire_size(c.distro)) + "-byte Gid, " +
         (c.source == "default" ? std::string("the default: ROS_DISTRO is not set") : "from " + c.source) + ")";
}

}  // namespace alphanav::runtime
