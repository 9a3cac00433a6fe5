// Node parameters, declared where they are used (with type, default, range) and
// validated at once, as rclcpp does. Values given from params/launch files are
// "overrides"; one that no declaration claims is an error naming the key.
//
// A component declares each of its parameter structs in one function beside
// the struct, taking the ParameterScope to declare under (components/talker
// is the smallest example, costmap_builder_params.hpp one with nested structs).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "alphanav/runtime/errors.hpp"

namespace alphanav::runtime {

using ParameterValue = std::variant<bool, std::int64_t, double, std::string, std::vector<bool>,
                                    std::vector<std::int64_t>, std::vector<double>, std::vector<std::string>>;

/// "bool", "integer", "double", "string", "bool array", ...
std::string parameter_type_name(const ParameterValue& value);
/// YAML-like text of a value, for messages ("3", "0.5", "'abc'", "[1, 2]").
std::string parameter_value_text(const ParameterValue& value);

/// A new value for a running node's parameter (Node::on_set_parameters).
struct ParameterChange {
  std::string name;  ///< the full key ("obstacle_layer.max_range")
  ParameterValue value;
};

/// Takes a set request's changes ("" back) or refuses them (the reason back);
/// it refuses before it changes anything, so a refused set leaves the node as it was.
using SetParametersCallback = std::function<std::string(const std::vector<ParameterChange>&)>;

/// Where a node's SetParametersCallback lives: the parameter services call
/// it under the slot's lock, and clearing it waits for a call running now.
class SetParametersSlot {
 public:
  /// The callback's answer; "" (taken) when there is none.
  std::string call(const std::vector<ParameterChange>& changes) {
    std::lock_guard<std::mutex> lock(mutex_);
    return callback_ ? callback_(changes) : std::string();
  }
  void set(SetParametersCallback callback) {
    std::lock_guard<std::mutex> lock(mutex_);
    callback_ = std::move(callback);
  }

 private:
  std::mutex mutex_;
  SetParametersCallback callback_;
};

/// Node::on_set_parameters' registration: the callback is called while this
/// lives; destroying it waits for a call running now and ends the calls. A
/// component keeps it as its last member, so no set reaches a component
/// whose members are gone.
class SetParametersHandle {
 public:
  SetParametersHandle() = default;
  explicit SetParametersHandle(std::shared_ptr<SetParametersSlot> slot) : slot_(std::move(slot)) {}
  SetParametersHandle(SetParametersHandle&&) = default;
  SetParametersHandle& operator=(SetParametersHandle&& other) {
    reset();
    slot_ = std::move(other.slot_);
    return *this;
  }
  ~SetParametersHandle() { reset(); }
  void reset() {
    if (slot_) slot_->set(nullptr);
    slot_.reset();
  }

 private:
  std::shared_ptr<SetParametersSlot> slot_;
};

/// A value given for a parameter, with where it came from (for error messages).
struct ParameterOverride {
  ParameterValue value;
  std::string source;  ///< e.g. "params/sim.yaml" or "launch params/x.yaml (inline)"
  /// The directory of the file the value was written in: a relative path in an
  /// input_file() parameter is taken from there ("" on the command line: the
  /// working directory).
  std::string base_dir = {};
};
using ParameterOverrides = std::map<std::string, ParameterOverride>;

/// What a parameter means and what values it accepts, checked when it is
/// declared. Written with named setters, as rclcpp's ParameterDescriptor fields
/// read in Nav2. Each setter returns a copy (nothing dangles when one is kept):
///
///   p.declare("inflation_radius", 0.55, describe("[m] how far costs spread").range(0.0, 50.0));
///   p.declare<std::string>("pose_source", "tf", describe("robot pose from").choices({"tf", "odom"}));
class ParameterDescriptor {
 public:
  ParameterDescriptor() = default;
  /// A description alone ({"[m] text"}); ranges and choices only by name, below.
  ParameterDescriptor(std::string text) : description(std::move(text)) {}  // NOLINT: implicit on purpose

  /// What the parameter is, with its unit ("[m] ...", REP-103 frames).
  [[nodiscard]] ParameterDescriptor describe(std::string text) const {
    ParameterDescriptor d = *this;
    d.description = std::move(text);
    return d;
  }
  /// Numbers (and every element of a number array) in [lo, hi].
  [[nodiscard]] ParameterDescriptor range(double lo, double hi) const {
    ParameterDescriptor d = *this;
    d.min = lo;
    d.max = hi;
    return d;
  }
  [[nodiscard]] ParameterDescriptor at_least(double lo) const {
    ParameterDescriptor d = *this;
    d.min = lo;
    return d;
  }
  [[nodiscard]] ParameterDescriptor at_most(double hi) const {
    ParameterDescriptor d = *this;
    d.max = hi;
    return d;
  }
  /// A string must be one of these.
  [[nodiscard]] ParameterDescriptor choices(std::vector<std::string> values) const {
    ParameterDescriptor d = *this;
    d.allowed = std::move(values);
    return d;
  }
  /// An array must have exactly this many elements (e.g. 3 for an xyz).
  [[nodiscard]] ParameterDescriptor array_length(std::size_t n) const {
    ParameterDescriptor d = *this;
    d.length = n;
    return d;
  }
  /// A parameter the node applies while it runs: set_parameters may change
  /// it (validated as at declaration; the node's on_set_parameters callback
  /// applies it or refuses). The others are read at start only (read_only
  /// in describe_parameters).
  [[nodiscard]] ParameterDescriptor dynamic() const {
    ParameterDescriptor d = *this;
    d.is_dynamic = true;
    return d;
  }
  /// A string naming a file or folder to read: given relative in a launch or
  /// params file, it is relative to that file's directory (as $(dirname)/...).
  [[nodiscard]] ParameterDescriptor input_file() const {
    ParameterDescriptor d = *this;
    d.is_input_file = true;
    return d;
  }

  std::string description;
  std::optional<double> min;          ///< numeric lower bound (inclusive)
  std::optional<double> max;          ///< numeric upper bound (inclusive)
  std::vector<std::string> allowed;   ///< for strings: the accepted values (empty = any)
  std::optional<std::size_t> length;  ///< for arrays: the required number of elements
  bool is_input_file = false;         ///< see input_file()
  bool is_dynamic = false;            ///< see dynamic()
};

/// `given` as a value of the declared one's type: itself, an integer for a
/// double (YAML's "1"), an empty array for any array; nullopt otherwise.
std::optional<ParameterValue> coerce_parameter(const ParameterValue& given, const ParameterValue& declared);
/// Why `value` breaks `desc` (range, finiteness, choices, length), as "is
/// above the maximum 5"; "" when it does not.
std::string parameter_violation(const ParameterValue& value, const ParameterDescriptor& desc);

/// A descriptor with a description, to chain the other setters on.
inline ParameterDescriptor describe(std::string text) {
  return ParameterDescriptor().describe(std::move(text));
}

class ParameterScope;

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

  /// Declares under "<prefix>." ("": the top level; nested structs:
  /// scope("a").scope("b") declares "a.b.<name>").
  ParameterScope scope(const std::string& prefix = {});

  /// A ParameterError for a declared parameter whose value is valid alone but
  /// not with the others (e.g. min above max): names node, source, key and value.
  ParameterError invalid(const std::string& name, const std::string& why) const;

  bool has(const std::string& name) const { return values_.count(name) != 0; }
  /// What `name` was declared with; nullptr when it was not.
  const ParameterDescriptor* descriptor(const std::string& name) const;

  /// A value for a running node's parameter (set_parameters): `value` as the
  /// value to store, or nullopt and `why` ("parameter 'x' is not declared",
  /// "... must be double, got string 'a'", "... is read-only: ...",
  /// "... = 9 is above the maximum 5").
  struct Checked {
    std::optional<ParameterValue> value;
    std::string why;
  };
  Checked check(const std::string& name, const ParameterValue& value) const;
  /// Stores a value check() returned; `source` is where it came from ("set_parameters").
  void assign(const std::string& name, ParameterValue value, std::string source);
  const std::map<std::string, ParameterValue>& values() const { return values_; }

  /// `old_key` is now `new_key` (full keys): a value given under the old key is
  /// a ParameterError saying so, rather than the plain unknown-key error.
  void renamed(const std::string& old_key, const std::string& new_key) const;

  /// Throws ParameterError if an override was given that nothing declared
  /// (with "did you mean" when a declared key ends in the same name).
  void check_all_overrides_declared() const;

 private:
  ParameterValue declare_value(const std::string& name, ParameterValue default_value, const ParameterDescriptor& desc);
  std::string node_fqn_;
  ParameterOverrides overrides_;
  std::map<std::string, ParameterValue> values_;
  std::map<std::string, std::string> sources_;  // key -> where its value came from ("default" or a file)
  std::map<std::string, ParameterDescriptor> descriptors_;
};

/// The parameters of one struct, declared under a prefix: a declare function
/// beside each parameter struct (as Nav2's ParameterHandler) takes one, so the
/// same struct can sit at the top level or nested ("obstacle_layer.max_range").
///
///   ObstacleParams declare_obstacle_layer_params(const runtime::ParameterScope& p);
///   declare_obstacle_layer_params(node.parameters().scope("obstacle_layer"));
class ParameterScope {
 public:
  ParameterScope(ParameterStore& store, std::string prefix) : store_(&store), prefix_(std::move(prefix)) {}

  /// The full key of `name` ("obstacle_layer.max_range").
  std::string key(const std::string& name) const { return prefix_.empty() ? name : prefix_ + "." + name; }
  const std::string& prefix() const { return prefix_; }
  /// The scope of a nested struct.
  ParameterScope scope(const std::string& name) const { return {*store_, key(name)}; }

  /// ParameterStore::declare of key(name).
  template <class T>
  T declare(const std::string& name, T default_value, const ParameterDescriptor& desc = {}) const {
    return store_->declare<T>(key(name), std::move(default_value), desc);
  }
  /// ParameterStore::renamed: `old_key` (the full key it had, wherever that
  /// was) is now `name` in this scope.
  void renamed(const std::string& old_key, const std::string& name) const { store_->renamed(old_key, key(name)); }
  /// ParameterStore::invalid for key(name).
  ParameterError invalid(const std::string& name, const std::string& why) const {
    return store_->invalid(key(name), why);
  }

 private:
  ParameterStore* store_;
  std::string prefix_;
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

inline ParameterScope ParameterStore::scope(const std::string& prefix) {
  return {*this, prefix};
}

template <class T>
T ParameterStore::get(const std::string& name) const {
  using S = typename detail::ParamStorage<T>::type;
  return static_cast<T>(std::get<S>(values_.at(name)));
}

}  // namespace alphanav::runtime
