#include "alphanav/runtime/launch.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>
#include <sstream>

#include "alphanav/runtime/config_yaml.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/names.hpp"
#include "alphanav/runtime/ros_distro.hpp"

namespace alphanav::runtime {
namespace fs = std::filesystem;

namespace {

std::string line_of(const YAML::Node& n) {
  return n.Mark().line >= 0 ? ":" + std::to_string(n.Mark().line + 1) : "";
}

std::string scalar(const YAML::Node& n, const std::string& where, const std::string& key) {
  if (!n.IsScalar()) throw ConfigError(where + line_of(n) + ": '" + key + "' must be a string");
  return n.Scalar();
}

ComponentSpec parse_component(const YAML::Node& node, const std::string& path, size_t index) {
  ComponentSpec spec;
  spec.source = path + ": components[" + std::to_string(index) + "]";
  if (!node.IsMap()) throw ConfigError(spec.source + line_of(node) + ": each component must be a map");
  static const std::set<std::string> known = {"type", "name", "namespace", "parameters", "remappings"};
  for (const auto& kv : node) {
    const std::string key = config_key(kv.first, spec.source);
    if (known.count(key) == 0)
      throw ConfigError(spec.source + line_of(kv.first) + ": unknown key '" + key +
                        "' (known: type, name, namespace, parameters, remappings)");
  }
  if (!node["type"]) throw ConfigError(spec.source + line_of(node) + ": missing required key 'type'");
  spec.type = scalar(node["type"], spec.source, "type");
  spec.name = node["name"] ? scalar(node["name"], spec.source, "name") : spec.type;
  if (node["namespace"]) spec.ns = scalar(node["namespace"], spec.source, "namespace");
  try {
    validate_node_name(spec.name);
    spec.ns = normalize_namespace(spec.ns);
  } catch (const InvalidName& e) {
    throw ConfigError(spec.source + ": " + e.what());
  }
  const std::string fqn = node_fqn(spec.ns, spec.name);
  const fs::path base = fs::path(path).parent_path();
  if (const YAML::Node params = node["parameters"]) {
    if (!params.IsSequence())
      throw ConfigError(spec.source + line_of(params) +
                        ": 'parameters' must be a list of params files and/or inline maps");
    for (const auto& item : params) {
      if (item.IsScalar()) {
        fs::path file = item.Scalar();
        if (file.is_relative()) file = base / file;
        for (auto& entry : load_params_file(file.lexically_normal().string())) spec.parameters.push_back(entry);
      } else if (item.IsMap()) {
        ParamsFileEntry inline_entry;
        inline_entry.node_pattern = fqn;
        inline_entry.params = parameters_from_yaml(item, spec.source + " inline parameters");
        // ROS 2 launch's $(dirname): the launch file's folder, so files next to it are found from anywhere.
        const std::string dir = fs::absolute(base.empty() ? fs::path(".") : base).lexically_normal().string();
        for (auto& [key, value] : inline_entry.params) {
          value.base_dir = dir;  // input_file() parameters given relative are relative to the launch file
          if (auto* text = std::get_if<std::string>(&value.value))
            for (std::size_t at = text->find("$(dirname)"); at != std::string::npos; at = text->find("$(dirname)", at))
              text->replace(at, 10, dir);
        }
        spec.parameters.push_back(std::move(inline_entry));
      } else {
        throw ConfigError(spec.source + line_of(item) + ": a 'parameters' item must be a file name or a map");
      }
    }
  }
  if (const YAML::Node remaps = node["remappings"]) {
    auto add = [&](const std::string& from, const std::string& to) {
      try {
        validate_topic_name(from);
        validate_topic_name(to);
      } catch (const InvalidName& e) {
        throw ConfigError(spec.source + ": remapping " + from + " -> " + to + ": " + e.what());
      }
      spec.remaps.push_back({from, to});
    };
    if (remaps.IsMap()) {
      for (const auto& kv : remaps)
        add(config_key(kv.first, spec.source), scalar(kv.second, spec.source, "remappings"));
    } else if (remaps.IsSequence()) {
      for (const auto& r : remaps) {
        if (!r.IsMap() || !r["from"] || !r["to"])
          throw ConfigError(spec.source + line_of(r) + ": a remapping must be {from: ..., to: ...}");
        add(scalar(r["from"], spec.source, "from"), scalar(r["to"], spec.source, "to"));
      }
    } else {
      throw ConfigError(spec.source + line_of(remaps) + ": 'remappings' must be a map or a list");
    }
  }
  return spec;
}

}  // namespace

LaunchDescription parse_launch_yaml(const std::string& text, const std::string& path) {
  const YAML::Node root = load_config_yaml(text, path);
  if (!root.IsMap()) throw ConfigError(path + ": a launch file must be a map with a 'components' list");
  for (const auto& kv : root) {
    const std::string key = config_key(kv.first, path);
    if (key != "components" && key != "description" && key != "time_scale" && key != "use_sim_time" &&
        key != "ros_distro")
      throw ConfigError(path + line_of(kv.first) + ": unknown key '" + key +
                        "' (known: components, description, ros_distro, time_scale, use_sim_time)");
  }
  const YAML::Node comps = root["components"];
  if (!comps || !comps.IsSequence() || comps.size() == 0)
    throw ConfigError(path + ": 'components' must be a non-empty list");
  LaunchDescription out;
  out.path = path;
  if (const YAML::Node ts = root["time_scale"]) {
    double v = 0;
    if (!ts.IsScalar() || !YAML::convert<double>::decode(ts, v) || !(v >= 0.1 && v <= 100.0))
      throw ConfigError(path + line_of(ts) + ": 'time_scale' must be a number from 0.1 to 100 (got '" +
                        (ts.IsScalar() ? ts.Scalar() : std::string("a non-scalar")) + "')");
    out.time_scale = v;
  }
  if (const YAML::Node st = root["use_sim_time"]) {
    bool v = false;
    if (!st.IsScalar() || !YAML::convert<bool>::decode(st, v))
      throw ConfigError(path + line_of(st) + ": 'use_sim_time' must be true or false (got '" +
                        (st.IsScalar() ? st.Scalar() : std::string("a non-scalar")) + "')");
    out.use_sim_time = v;
  }
  if (const YAML::Node rd = root["ros_distro"]) {
    const std::string where = path + line_of(rd) + ": 'ros_distro'";
    if (!rd.IsScalar()) throw ConfigError(where + " must be a distribution's name (humble, jazzy)");
    try {
      parse_ros_distro(rd.Scalar());
    } catch (const ConfigError& e) {
      throw ConfigError(where + ": " + e.what());
    }
    out.ros_distro = rd.Scalar();
  }
  std::set<std::string> fqns;
  for (size_t i = 0; i < comps.size(); ++i) {
    ComponentSpec spec = parse_component(comps[i], path, i);
    const std::string fqn = node_fqn(spec.ns, spec.name);
    if (!fqns.insert(fqn).second)
      throw ConfigError(spec.source + ": a second node named " + fqn + " (node names must be unique)");
    out.components.push_back(std::move(spec));
  }
  return out;
}

LaunchDescription load_launch_file(const std::string& path) {
  return parse_launch_yaml(read_config_file(path, "launch file"), path);
}

ParameterOverrides overrides_for(const ComponentSpec& spec, const std::vector<ParamsFileEntry>& extra) {
  ParameterOverrides out;
  const std::string fqn = node_fqn(spec.ns, spec.name);
  apply_params_for_node(spec.parameters, fqn, out);
  apply_params_for_node(extra, fqn, out);
  return out;
}

}  // namespace alphanav::runtime
