// Launch files: which components to compose in one process.
//
//   time_scale: 1.0               # node time ÷ wall time (simulation only; default 1)
//   use_sim_time: false           # take node time from /clock (a process without
//                                 # the simulator, in a split simulated run)
//   ros_distro: humble            # the ROS 2 graph to speak (ros_distro.hpp; default:
//                                 # ROS_DISTRO, else jazzy; --ros-distro wins)
//   components:
//     - type: talker              # registered name or C++ class (required)
//       name: talker              # node name (default: the type's name)
//       namespace: /              # default "/"
//       parameters:               # applied in order, later wins:
//         - talker.yaml           #   a ROS 2 params file, relative to this file
//         - {period: 0.5}         #   inline parameters; "$(dirname)" in a string
//                                 #   value is this file's folder (as ROS 2 launch)
//       remappings:               # from: to (or a list of {from:, to:})
//         chatter: /chat
//
// Unknown keys are errors naming file and key.
#pragma once

#include <string>
#include <vector>

#include "alphanav/runtime/node.hpp"
#include "alphanav/runtime/params_file.hpp"

namespace alphanav::runtime {

struct ComponentSpec {
  std::string type;
  std::string name;
  std::string ns = "/";
  /// Params files and inline blocks, in order; inline ones have pattern = the node.
  std::vector<ParamsFileEntry> parameters;
  std::vector<Remap> remaps;
  std::string source;  ///< "file.yaml: components[2]" for messages
};

struct LaunchDescription {
  std::string path;
  double time_scale = 1.0;
  bool use_sim_time = false;
  std::string ros_distro;  ///< "" when the file does not say
  std::vector<ComponentSpec> components;
};

/// Parses a launch file; params files it names are loaded now (errors name them).
LaunchDescription load_launch_file(const std::string& path);
LaunchDescription parse_launch_yaml(const std::string& text, const std::string& path);

/// The overrides a component gets: its launch parameters, then `extra`
/// (--params-file on the command line), each filtered by the node's FQN.
ParameterOverrides overrides_for(const ComponentSpec& spec, const std::vector<ParamsFileEntry>& extra);

}  // namespace alphanav::runtime
