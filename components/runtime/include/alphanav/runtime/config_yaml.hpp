// Reading the YAML of params and launch files the way ROS 2 reads parameters:
// plain data only. Aliases and anchors are refused (ROS 2's parameter parser
// does not expand them, and expanding nested aliases is how a 1 kB file grows
// to gigabytes), nesting is bounded, and every failure is a ConfigError naming
// the file, line and column.
#pragma once

#include <cstddef>
#include <string>

namespace YAML {
class Node;
}

namespace alphanav::runtime {

/// Files larger than this are not configuration [bytes].
constexpr std::size_t kMaxConfigFileBytes = std::size_t{16} << 20;
/// Maps and lists nested deeper than this are refused.
constexpr int kMaxConfigDepth = 64;

/// The text of `path`; `what` names it in errors ("params file", "launch file").
/// Throws ConfigError for a missing, unreadable or oversized file, or a directory.
std::string read_config_file(const std::string& path, const char* what);

/// Parses one YAML document of plain data; `source` names it in errors.
YAML::Node load_config_yaml(const std::string& text, const std::string& source);

/// A mapping key as text; throws ConfigError at `where` for a key that is not a
/// scalar (a YAML complex key such as `? [a, b]`).
std::string config_key(const YAML::Node& key, const std::string& where);

}  // namespace alphanav::runtime
