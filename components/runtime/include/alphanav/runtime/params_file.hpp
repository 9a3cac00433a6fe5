// ROS 2 parameter files, loaded unchanged from what `ros2 run --params-file` takes:
//
//   /**:                       # every node
//     ros__parameters: {use_sim_time: false}
//   /**/planner_server:        # a node of that name in any namespace
//     ros__parameters:
//       algorithm: dstar_lite
//       costmap: {resolution: 0.05}   # nested keys -> "costmap.resolution"
//   /robot:                    # namespaces may also nest as keys
//     talker: {ros__parameters: {rate: 2.0}}
#pragma once

#include <string>
#include <vector>

#include "alphanav/runtime/parameters.hpp"

namespace YAML {
class Node;
}

namespace alphanav::runtime {

/// One `<node pattern>: ros__parameters:` block of a params file.
struct ParamsFileEntry {
  std::string node_pattern;  ///< absolute; may contain * and ** tokens
  ParameterOverrides params;
};

/// Parses a params file. Throws ConfigError naming file, line and key.
std::vector<ParamsFileEntry> load_params_file(const std::string& path);

/// Parses params from YAML text (`source` names it in errors).
std::vector<ParamsFileEntry> parse_params_yaml(const std::string& text, const std::string& source);

/// Converts a `ros__parameters` map into dotted-name overrides (used by inline
/// launch-file parameters too). Throws ConfigError naming source and key.
ParameterOverrides parameters_from_yaml(const YAML::Node& map, const std::string& source);

/// True when node FQN `fqn` matches `pattern` ("*" one token, "**" any number).
bool node_pattern_matches(const std::string& pattern, const std::string& fqn);

/// Merges, in order, every entry whose pattern matches `fqn` (later wins).
void apply_params_for_node(const std::vector<ParamsFileEntry>& entries, const std::string& fqn,
                           ParameterOverrides& out);

}  // namespace alphanav::runtime
