#include "alphanav/runtime/params_file.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "alphanav/runtime/errors.hpp"

namespace alphanav::runtime {
namespace {

std::string at(const std::string& source, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return source;
  return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

[[noreturn]] void fail(const std::string& where, const std::string& key, const std::string& why) {
  throw ConfigError(where + ": " + (key.empty() ? "" : "key '" + key + "': ") + why);
}

ParameterValue scalar_value(const YAML::Node& node, const std::string& source, const std::string& key) {
  const std::string text = node.Scalar();
  if (node.Tag() == "!") return text;  // quoted: always a string
  static const std::regex int_re(R"(^[-+]?[0-9]+$)");
  static const std::regex float_re(R"(^[-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?$)");
  static const char* trues[] = {"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON"};
  static const char* falses[] = {"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF"};
  for (const char* t : trues)
    if (text == t) return true;
  for (const char* f : falses)
    if (text == f) return false;
  if (std::regex_match(text, int_re)) {
    try {
      return static_cast<std::int64_t>(std::stoll(text));
    } catch (const std::out_of_range&) {
      fail(at(source, node), key, "integer " + text + " does not fit in 64 bits");
    }
  }
  if (std::regex_match(text, float_re)) return std::stod(text);
  if (text == ".inf" || text == ".Inf" || text == "+.inf") return std::numeric_limits<double>::infinity();
  if (text == "-.inf" || text == "-.Inf") return -std::numeric_limits<double>::infinity();
  if (text == ".nan" || text == ".NaN") return std::numeric_limits<double>::quiet_NaN();
  return text;
}

ParameterValue sequence_value(const YAML::Node& node, const std::string& source, const std::string& key) {
  if (node.size() == 0) return std::vector<std::string>{};  // typed at declaration
  std::vector<ParameterValue> items;
  for (const auto& item : node) {
    if (!item.IsScalar())
      fail(at(source, item), key, "array elements must be scalars (nested arrays/maps are not parameters)");
    items.push_back(scalar_value(item, source, key));
  }
  bool all_numbers = true;
  bool any_double = false;
  for (const auto& v : items) {
    all_numbers = all_numbers && (std::holds_alternative<std::int64_t>(v) || std::holds_alternative<double>(v));
    any_double = any_double || std::holds_alternative<double>(v);
  }
  if (all_numbers && any_double) {
    std::vector<double> out;
    for (const auto& v : items)
      out.push_back(std::holds_alternative<double>(v) ? std::get<double>(v)
                                                      : static_cast<double>(std::get<std::int64_t>(v)));
    return out;
  }
  const size_t kind = items.front().index();
  for (const auto& v : items) {
    if (v.index() != kind)
      fail(at(source, node), key,
           "array mixes " + parameter_type_name(items.front()) + " and " + parameter_type_name(v) +
               " elements; all elements of a parameter array must have one type");
  }
  auto collect = [&items](auto tag) {
    using T = decltype(tag);
    std::vector<T> out;
    for (const auto& v : items) out.push_back(std::get<T>(v));
    return out;
  };
  switch (kind) {
    case 0:
      return collect(bool{});
    case 1:
      return collect(std::int64_t{});
    case 2:
      return collect(double{});
    default:
      return collect(std::string{});
  }
}

void flatten(const YAML::Node& map, const std::string& prefix, const std::string& source, ParameterOverrides& out) {
  for (const auto& kv : map) {
    const std::string name = kv.first.as<std::string>();
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    const YAML::Node& value = kv.second;
    if (value.IsMap()) {
      flatten(value, key, source, out);
    } else if (value.IsSequence()) {
      out[key] = {sequence_value(value, source, key), source};
    } else if (value.IsScalar()) {
      out[key] = {scalar_value(value, source, key), source};
    } else {
      fail(at(source, kv.first), key, "has no value (null is not a parameter value)");
    }
  }
}

void collect_entries(const YAML::Node& map, const std::string& path, const std::string& source,
                     std::vector<ParamsFileEntry>& out) {
  for (const auto& kv : map) {
    const std::string name = kv.first.as<std::string>();
    if (name == "ros__parameters") {
      if (path.empty()) fail(at(source, kv.first), name, "must be nested under a node name");
      if (!kv.second.IsMap()) fail(at(source, kv.second), path, "'ros__parameters' must be a map of parameters");
      ParamsFileEntry entry;
      entry.node_pattern = path;
      flatten(kv.second, "", source, entry.params);
      out.push_back(std::move(entry));
      continue;
    }
    if (!kv.second.IsMap())
      fail(at(source, kv.first), name,
           "expected a node name or namespace mapping to 'ros__parameters' (got a " +
               std::string(kv.second.IsSequence() ? "list" : "scalar") + ")");
    std::string child = name;
    if (child.front() != '/') child = "/" + child;
    while (child.size() > 1 && child.back() == '/') child.pop_back();
    collect_entries(kv.second, path == "/" ? child : path + child, source, out);
  }
}

bool match_tokens(const std::vector<std::string>& p, size_t pi, const std::vector<std::string>& n, size_t ni) {
  if (pi == p.size()) return ni == n.size();
  if (p[pi] == "**") {
    for (size_t k = ni; k <= n.size(); ++k)
      if (match_tokens(p, pi + 1, n, k)) return true;
    return false;
  }
  if (ni == n.size()) return false;
  if (p[pi] != "*" && p[pi] != n[ni]) return false;
  return match_tokens(p, pi + 1, n, ni + 1);
}

std::vector<std::string> tokens(const std::string& name) {
  std::vector<std::string> out;
  std::stringstream ss(name);
  std::string t;
  while (std::getline(ss, t, '/'))
    if (!t.empty()) out.push_back(t);
  return out;
}

}  // namespace

ParameterOverrides parameters_from_yaml(const YAML::Node& map, const std::string& source) {
  ParameterOverrides out;
  if (!map.IsMap()) fail(at(source, map), "", "parameters must be a map of name: value");
  flatten(map, "", source, out);
  return out;
}

std::vector<ParamsFileEntry> parse_params_yaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                      ": YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(source + ": a params file must be a map of node names to 'ros__parameters'");
  std::vector<ParamsFileEntry> out;
  collect_entries(root, "", source, out);
  if (out.empty()) throw ConfigError(source + ": no 'ros__parameters' block found");
  return out;
}

std::vector<ParamsFileEntry> load_params_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open params file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_params_yaml(ss.str(), path);
}

bool node_pattern_matches(const std::string& pattern, const std::string& fqn) {
  return match_tokens(tokens(pattern), 0, tokens(fqn), 0);
}

void apply_params_for_node(const std::vector<ParamsFileEntry>& entries, const std::string& fqn,
                           ParameterOverrides& out) {
  for (const auto& e : entries) {
    if (!node_pattern_matches(e.node_pattern, fqn)) continue;
    for (const auto& [k, v] : e.params) out[k] = v;
  }
}

}  // namespace alphanav::runtime
