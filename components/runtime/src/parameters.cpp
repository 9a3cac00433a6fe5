#include "alphanav/runtime/parameters.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "alphanav/runtime/errors.hpp"

namespace alphanav::runtime {
namespace {

std::string number_text(double v) {
  std::ostringstream os;
  os.precision(15);
  os << v;
  return os.str();
}

template <class T>
std::string join(const std::vector<T>& items) {
  std::string out = "[";
  for (size_t i = 0; i < items.size(); ++i) {
    if (i) out += ", ";
    out += parameter_value_text(ParameterValue(items[i]));
  }
  return out + "]";
}

std::string join(const std::vector<bool>& items) {
  std::string out = "[";
  for (size_t i = 0; i < items.size(); ++i) out += std::string(i ? ", " : "") + (items[i] ? "true" : "false");
  return out + "]";
}

// The number of elements of an array value; none for a scalar.
struct ArraySize {
  template <class T>
  std::optional<std::size_t> operator()(const T&) const {
    return {};
  }
  template <class T>
  std::optional<std::size_t> operator()(const std::vector<T>& v) const {
    return v.size();
  }
};
std::optional<std::size_t> array_size(const ParameterValue& value) {
  return std::visit(ArraySize{}, value);
}

}  // namespace

std::string parameter_type_name(const ParameterValue& value) {
  static const char* names[] = {"bool",       "integer",       "double",       "string",
                                "bool array", "integer array", "double array", "string array"};
  return names[value.index()];
}

std::string parameter_value_text(const ParameterValue& value) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return number_text(d); }
    std::string operator()(const std::string& s) const { return "'" + s + "'"; }
    std::string operator()(const std::vector<bool>& v) const { return join(v); }
    std::string operator()(const std::vector<std::int64_t>& v) const { return join(v); }
    std::string operator()(const std::vector<double>& v) const { return join(v); }
    std::string operator()(const std::vector<std::string>& v) const { return join(v); }
  };
  return std::visit(Visitor{}, value);
}

std::optional<ParameterValue> coerce_parameter(const ParameterValue& given, const ParameterValue& declared) {
  if (given.index() == declared.index()) return given;
  if (std::holds_alternative<double>(declared) && std::holds_alternative<std::int64_t>(given))
    return static_cast<double>(std::get<std::int64_t>(given));  // YAML "1" for a double is fine
  if (std::holds_alternative<std::vector<double>>(declared) &&
      std::holds_alternative<std::vector<std::int64_t>>(given)) {
    std::vector<double> converted;
    for (auto i : std::get<std::vector<std::int64_t>>(given)) converted.push_back(static_cast<double>(i));
    return converted;
  }
  if (declared.index() >= 4 && std::holds_alternative<std::vector<std::string>>(given) &&
      std::get<std::vector<std::string>>(given).empty()) {
    // "[]" carries no element type: it empties whatever array was declared.
    return std::visit(
        [](auto v) -> ParameterValue {
          if constexpr (!std::is_same_v<decltype(v), bool> && !std::is_same_v<decltype(v), std::int64_t> &&
                        !std::is_same_v<decltype(v), double> && !std::is_same_v<decltype(v), std::string>)
            v.clear();
          return v;
        },
        declared);
  }
  return std::nullopt;
}

std::string parameter_violation(const ParameterValue& value, const ParameterDescriptor& desc) {
  std::string why;
  auto check_number = [&](double v) {
    if (!why.empty()) return;
    if (std::isnan(v)) {
      why = "is NaN";
    } else if (!std::isfinite(v)) {
      why = "is not finite";
    } else if (desc.min && v < *desc.min) {
      why = "is below the minimum " + number_text(*desc.min);
    } else if (desc.max && v > *desc.max) {
      why = "is above the maximum " + number_text(*desc.max);
    }
  };
  if (auto* i = std::get_if<std::int64_t>(&value)) check_number(static_cast<double>(*i));
  if (auto* d = std::get_if<double>(&value)) check_number(*d);
  if (auto* vd = std::get_if<std::vector<double>>(&value))
    for (double d : *vd) check_number(d);
  if (auto* vi = std::get_if<std::vector<std::int64_t>>(&value))
    for (auto i : *vi) check_number(static_cast<double>(i));
  if (!why.empty()) return why;
  if (const auto n = array_size(value); desc.length && n && *n != *desc.length)
    return "has " + std::to_string(*n) + " elements, needs " + std::to_string(*desc.length);
  if (auto* s = std::get_if<std::string>(&value); s != nullptr && !desc.allowed.empty()) {
    bool ok = false;
    std::string list;
    for (const auto& a : desc.allowed) {
      ok = ok || a == *s;
      list += (list.empty() ? "" : ", ") + a;
    }
    if (!ok) return "is not one of: " + list;
  }
  return {};
}

ParameterStore::ParameterStore(std::string node_fqn, ParameterOverrides overrides)
    : node_fqn_(std::move(node_fqn)), overrides_(std::move(overrides)) {}

ParameterValue ParameterStore::declare_value(const std::string& name, ParameterValue default_value,
                                             const ParameterDescriptor& desc) {
  if (values_.count(name) != 0) throw ParameterError("node " + node_fqn_ + ": parameter '" + name + "' declared twice");
  ParameterValue value = default_value;
  std::string where = "default";
  auto it = overrides_.find(name);
  if (it != overrides_.end()) {
    const ParameterValue& given = it->second.value;
    where = it->second.source;
    auto bad_type = [&]() {
      return ParameterError(where + ": node " + node_fqn_ + ": parameter '" + name + "' must be " +
                            parameter_type_name(default_value) + ", got " + parameter_type_name(given) + " " +
                            parameter_value_text(given));
    };
    const std::optional<ParameterValue> coerced = coerce_parameter(given, default_value);
    if (!coerced) throw bad_type();
    value = *coerced;
    auto* path = std::get_if<std::string>(&value);
    if (desc.is_input_file && path != nullptr && !path->empty() && std::filesystem::path(*path).is_relative() &&
        !it->second.base_dir.empty())
      *path = (std::filesystem::path(it->second.base_dir) / *path).lexically_normal().string();
  }
  if (const std::string why = parameter_violation(value, desc); !why.empty())
    throw ParameterError(where + ": node " + node_fqn_ + ": parameter '" + name + "' = " + parameter_value_text(value) +
                         " " + why);
  values_[name] = value;
  sources_[name] = where;
  descriptors_[name] = desc;
  return value;
}

const ParameterDescriptor* ParameterStore::descriptor(const std::string& name) const {
  const auto it = descriptors_.find(name);
  return it == descriptors_.end() ? nullptr : &it->second;
}

ParameterStore::Checked ParameterStore::check(const std::string& name, const ParameterValue& value) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return {std::nullopt, "parameter '" + name + "' is not declared by node " + node_fqn_};
  const std::optional<ParameterValue> coerced = coerce_parameter(value, it->second);
  if (!coerced)
    return {std::nullopt, "parameter '" + name + "' must be " + parameter_type_name(it->second) + ", got " +
                              parameter_type_name(value) + " " + parameter_value_text(value)};
  const ParameterDescriptor& desc = descriptors_.at(name);
  if (!desc.is_dynamic)
    return {std::nullopt, "parameter '" + name + "' is read-only: node " + node_fqn_ +
                              " reads it at start only (give it in a params file and restart)"};
  if (const std::string why = parameter_violation(*coerced, desc); !why.empty())
    return {std::nullopt, "parameter '" + name + "' = " + parameter_value_text(*coerced) + " " + why};
  return {coerced, {}};
}

void ParameterStore::assign(const std::string& name, ParameterValue value, std::string source) {
  values_.at(name) = std::move(value);
  sources_[name] = std::move(source);
}

ParameterError ParameterStore::invalid(const std::string& name, const std::string& why) const {
  auto v = values_.find(name);
  auto src = sources_.find(name);
  const std::string where = src == sources_.end() ? std::string("default") : src->second;
  const std::string value = v == values_.end() ? std::string() : " = " + parameter_value_text(v->second);
  return ParameterError(where + ": node " + node_fqn_ + ": parameter '" + name + "'" + value + " " + why);
}

void ParameterStore::renamed(const std::string& old_key, const std::string& new_key) const {
  auto it = overrides_.find(old_key);
  if (it == overrides_.end()) return;
  throw ParameterError(it->second.source + ": node " + node_fqn_ + ": parameter '" + old_key + "' was renamed to '" +
                       new_key + "'");
}

void ParameterStore::check_all_overrides_declared() const {
  for (const auto& [key, ov] : overrides_) {
    if (values_.count(key) == 0) {
      std::string known;
      for (const auto& [k, v] : values_) known += (known.empty() ? "" : ", ") + k;
      // A key moved under a prefix ("max_range" -> "obstacle_layer.max_range")
      // keeps its last name: point at the declared keys ending in it.
      const std::string leaf = key.substr(key.rfind('.') == std::string::npos ? 0 : key.rfind('.') + 1);
      std::string similar;
      for (const auto& [k, v] : values_) {
        const bool same_leaf = k.size() > leaf.size() && k.compare(k.size() - leaf.size(), leaf.size(), leaf) == 0 &&
                               k[k.size() - leaf.size() - 1] == '.';
        if (same_leaf || (k == leaf && k != key)) similar += (similar.empty() ? "" : "' or '") + k;
      }
      throw ParameterError(ov.source + ": node " + node_fqn_ + ": unknown parameter '" + key + "'" +
                           (similar.empty() ? "" : " (did you mean '" + similar + "'?)") +
                           " (this node declares: " + (known.empty() ? "none" : known) + ")");
    }
  }
}

}  // namespace alphanav::runtime
