// Node parameters, declared where they are used (with type, default, range) and
// validated at once, as rclcpp does. Values given from params/launch files are
// "overrides"; one that no declaration claims is an error naming the key.
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace alphanav::runtime {

using ParameterValue = std::variant<bool, std::int64_t, double, std::string, std::vector<bool>,
                                    std::vector<std::int64_t>, std::vector<double>, std::vector<std::string>>;

/// "bool", "integer", "double", "string", "bool array", ...
std::string parameter_type_name(const ParameterValue& value);
/// YAML-like text of a value, for messages ("3", "0.5", "'abc'", "[1, 2]").
std::string parameter_value_text(const ParameterValue& value);

/// A value given for a parameter, with where it came from (for error messages).
struct ParameterOverride {
  ParameterValue value;
  std::string source;  ///< e.g. "params/sim.yaml" or "launch params/x.yaml (inline)"
};
using ParameterOverrides = std::map<std::string, ParameterOverride>;

/// Constraints checked when a parameter is declared.
struct ParameterDescriptor {
  // Not an aggregate, so a description alone ({"text"}) is a full initializer.
  ParameterDescriptor(std::string text = {}, std::optional<double> lo = {}, std::optional<double> hi = {},
                      std::vector<std::string> choices = {})
      : description(std::move(text)), min(lo), max(hi), allowed(std::move(choices)) {}
  std::string description;
  std::optional<double> min;         ///< numeric lower bound (inclusive)
  std::optional<double> max;         ///< numeric upper bound (inclusive)
  std::vector<std::string> allowed;  ///< for strings: the accepted values (empty = any)
};

/// The parameters of one node.
class ParameterStore {
 public:
  ParameterStore(std::string node_fqn, ParameterOverrides overrides);

  /// Declares `name` with a default; returns the override if one was given
  /// (type-checked, range-checked), else the default. Throws ParameterError
  /// naming node, key, source and the expected type/range.
  template <class T>
  T declare(const std::string& name, T default_value, const ParameterDescriptor& desc = {});

  template <class T>
  T get(const std::string& name) const;

  bool has(const std::string& name) const { return values_.count(name) != 0; }
  const std::map<std::string, ParameterValue>& values() const { return values_; }

  /// Throws ParameterError if an override was given that nothing declared.
  void check_all_overrides_declared() const;

 private:
  ParameterValue declare_value(const std::string& name, ParameterValue default_value, const ParameterDescriptor& desc);
  std::string node_fqn_;
  ParameterOverrides overrides_;
  std::map<std::string, ParameterValue> values_;
};

namespace detail {
template <class T>
struct ParamStorage {
  using type = T;
};
template <>
struct ParamStorage<int> {
  using type = std::int64_t;
};
template <>
struct ParamStorage<const char*> {
  using type = std::string;
};
}  // namespace detail

template <class T>
T ParameterStore::declare(const std::string& name, T default_value, const ParameterDescriptor& desc) {
  using S = typename detail::ParamStorage<T>::type;
  ParameterDescriptor d = desc;
  if constexpr (std::is_same_v<T, int>) {
    if (!d.min) d.min = static_cast<double>(std::numeric_limits<int>::min());
    if (!d.max) d.max = static_cast<double>(std::numeric_limits<int>::max());
  }
  const ParameterValue v = declare_value(name, ParameterValue(S(default_value)), d);
  return static_cast<T>(std::get<S>(v));
}

template <class T>
T ParameterStore::get(const std::string& name) const {
  using S = typename detail::ParamStorage<T>::type;
  return static_cast<T>(std::get<S>(values_.at(name)));
}

}  // namespace alphanav::runtime
