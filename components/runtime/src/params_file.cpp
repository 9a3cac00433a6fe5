#include "alphanav/runtime/params_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <limits>
#include <sstream>

#include "alphanav/runtime/config_yaml.hpp"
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

// What a plain scalar is as a number, by YAML 1.2's core schema (as ROS 2 reads
// it): [-+]?[0-9]+ an integer; [-+]?(.[0-9]+|[0-9]+(.[0-9]*)?)([eE][-+]?[0-9]+)? a
// double. A scan, not a backtracking regex: a 30 000-digit number overflowed
// std::regex's recursion and the stack.
enum class NumberKind { kNone, kInteger, kDouble };
NumberKind number_kind(const std::string& t) {
  std::size_t i = 0;
  const std::size_t n = t.size();
  auto digits = [&] {
    const std::size_t from = i;
    while (i < n && t[i] >= '0' && t[i] <= '9') ++i;
    return i - from;
  };
  if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
  const std::size_t whole = digits();
  bool fraction = false;
  if (i < n && t[i] == '.') {
    ++i;
    fraction = true;
    if (digits() == 0 && whole == 0) return NumberKind::kNone;
  } else if (whole == 0) {
    return NumberKind::kNone;
  }
  bool exponent = false;
  if (i < n && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
    if (digits() == 0) return NumberKind::kNone;
    exponent = true;
  }
  if (i != n) return NumberKind::kNone;
  return fraction || exponent ? NumberKind::kDouble : NumberKind::kInteger;
}

// The power of ten of a double's text (its first non-zero digit's place plus the
// exponent), to tell an overflow from an underflow: from_chars reports both as
// out of range. Saturates: an exponent of a thousand digits stays an int.
long decimal_magnitude(const std::string& t) {
  const std::size_t end = std::min(t.find_first_of("eE"), t.size());
  const std::size_t dot = t.find('.');
  const std::size_t int_end = dot < end ? dot : end;
  long magnitude = 0;
  std::size_t k = (t[0] == '+' || t[0] == '-') ? 1 : 0;
  while (k < int_end && t[k] == '0') ++k;
  if (k < int_end) {
    magnitude = static_cast<long>(int_end - k) - 1;  // 123.4 -> 2
  } else if (int_end < end) {
    std::size_t f = int_end + 1;
    while (f < end && t[f] == '0') ++f;
    magnitude = -static_cast<long>(f - int_end);  // 0.004 -> -3
  }
  long exponent = 0;
  if (end < t.size()) {
    std::size_t e = end + 1;
    const bool negative = e < t.size() && t[e] == '-';
    if (e < t.size() && (t[e] == '+' || t[e] == '-')) ++e;
    for (; e < t.size() && exponent < 100000000L; ++e) exponent = exponent * 10 + (t[e] - '0');
    if (negative) exponent = -exponent;
  }
  return magnitude + exponent;
}

// A number for a message: long ones shortened, with their length.
std::string shown(const std::string& t) {
  if (t.size() <= 40) return t;
  return t.substr(0, 24) + "..." + t.substr(t.size() - 8) + " (" + std::to_string(t.size()) + " characters)";
}

ParameterValue scalar_value(const YAML::Node& node, const std::string& source, const std::string& key) {
  const std::string text = node.Scalar();
  if (node.Tag() == "!") return text;  // quoted: always a string
  static const char* trues[] = {"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON"};
  static const char* falses[] = {"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF"};
  for (const char* t : trues)
    if (text == t) return true;
  for (const char* f : falses)
    if (text == f) return false;
  const NumberKind kind = number_kind(text);
  if (kind != NumberKind::kNone) {
    // from_chars takes no leading '+'.
    const char* begin = text.data() + (text[0] == '+' ? 1 : 0);
    const char* end = text.data() + text.size();
    if (kind == NumberKind::kInteger) {
      std::int64_t v = 0;
      const auto r = std::from_chars(begin, end, v);
      if (r.ec == std::errc() && r.ptr == end) return v;
      fail(at(source, node), key, "integer " + shown(text) + " does not fit in 64 bits");
    }
    double v = 0;
    const auto r = std::from_chars(begin, end, v);
    if (r.ec == std::errc() && r.ptr == end) return v;
    if (r.ec == std::errc::result_out_of_range && decimal_magnitude(text) < 0)
      return text[0] == '-' ? -0.0 : 0.0;  // below the smallest double: rounds to zero, as strtod does
    fail(at(source, node), key,
         "number " + shown(text) + " is outside a double's range (about 2.2e-308 to 1.8e308; .inf is infinity)");
  }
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
    const std::string name = config_key(kv.first, source);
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
    const std::string name = config_key(kv.first, source);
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
  const YAML::Node root = load_config_yaml(text, source);
  if (!root.IsMap()) throw ConfigError(source + ": a params file must be a map of node names to 'ros__parameters'");
  std::vector<ParamsFileEntry> out;
  collect_entries(root, "", source, out);
  if (out.empty()) throw ConfigError(source + ": no 'ros__parameters' block found");
  return out;
}

std::vector<ParamsFileEntry> load_params_file(const std::string& path) {
  auto entries = parse_params_yaml(read_config_file(path, "params file"), path);
  // input_file() parameters given relative are relative to the params file.
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  const std::string dir =
      std::filesystem::absolute(parent.empty() ? std::filesystem::path(".") : parent).lexically_normal().string();
  for (auto& e : entries)
    for (auto& [key, value] : e.params) value.base_dir = dir;
  return entries;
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
