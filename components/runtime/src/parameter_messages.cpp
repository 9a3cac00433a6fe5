#include "alphanav/runtime/parameter_messages.hpp"

#include <rcl_interfaces/msg/ParameterType.h>

#include <cmath>
#include <limits>

namespace alphanav::runtime {

namespace types = rcl_interfaces::msg::ParameterType_Constants;

std::uint8_t parameter_type_code(const ParameterValue& value) {
  // ParameterValue's alternatives in order: bool, integer, double, string, then their arrays.
  static constexpr std::uint8_t codes[] = {types::PARAMETER_BOOL,         types::PARAMETER_INTEGER,
                                           types::PARAMETER_DOUBLE,       types::PARAMETER_STRING,
                                           types::PARAMETER_BOOL_ARRAY,   types::PARAMETER_INTEGER_ARRAY,
                                           types::PARAMETER_DOUBLE_ARRAY, types::PARAMETER_STRING_ARRAY};
  static_assert(std::variant_size_v<ParameterValue> == sizeof codes);
  return codes[value.index()];
}

rcl_interfaces::msg::ParameterValue to_parameter_value_msg(const ParameterValue& value) {
  rcl_interfaces::msg::ParameterValue m;
  m.type(parameter_type_code(value));
  if (auto* b = std::get_if<bool>(&value)) m.bool_value(*b);
  if (auto* i = std::get_if<std::int64_t>(&value)) m.integer_value(*i);
  if (auto* d = std::get_if<double>(&value)) m.double_value(*d);
  if (auto* s = std::get_if<std::string>(&value)) m.string_value(*s);
  if (auto* vb = std::get_if<std::vector<bool>>(&value)) m.bool_array_value(*vb);
  if (auto* vi = std::get_if<std::vector<std::int64_t>>(&value)) m.integer_array_value(*vi);
  if (auto* vd = std::get_if<std::vector<double>>(&value)) m.double_array_value(*vd);
  if (auto* vs = std::get_if<std::vector<std::string>>(&value)) m.string_array_value(*vs);
  return m;
}

std::optional<ParameterValue> from_parameter_value_msg(const rcl_interfaces::msg::ParameterValue& m, std::string& why) {
  switch (m.type()) {
    case types::PARAMETER_BOOL:
      return m.bool_value();
    case types::PARAMETER_INTEGER:
      return m.integer_value();
    case types::PARAMETER_DOUBLE:
      return m.double_value();
    case types::PARAMETER_STRING:
      return m.string_value();
    case types::PARAMETER_BOOL_ARRAY:
      return m.bool_array_value();
    case types::PARAMETER_INTEGER_ARRAY:
      return m.integer_array_value();
    case types::PARAMETER_DOUBLE_ARRAY:
      return m.double_array_value();
    case types::PARAMETER_STRING_ARRAY:
      return m.string_array_value();
    case types::PARAMETER_NOT_SET:
      why = "cannot be undeclared (a value of type PARAMETER_NOT_SET)";
      return std::nullopt;
    case types::PARAMETER_BYTE_ARRAY:
      why = "cannot be a byte array (no parameter here is one)";
      return std::nullopt;
    default:
      why = "has the unknown type code " + std::to_string(m.type());
      return std::nullopt;
  }
}

rcl_interfaces::msg::ParameterDescriptor to_descriptor_msg(const std::string& name, const ParameterValue& value,
                                                           const ParameterDescriptor& desc) {
  rcl_interfaces::msg::ParameterDescriptor m;
  m.name(name);
  m.type(parameter_type_code(value));
  m.description(desc.description);
  std::string constraints;
  auto add = [&](const std::string& text) { constraints += (constraints.empty() ? "" : "; ") + text; };
  if (!desc.allowed.empty()) {
    std::string list;
    for (const auto& a : desc.allowed) list += (list.empty() ? "" : ", ") + a;
    add("one of: " + list);
  }
  if (desc.length) add("exactly " + std::to_string(*desc.length) + " elements");
  if (desc.is_input_file) add("a file path, relative to the params file that gives it");
  m.additional_constraints(constraints);
  m.read_only(!desc.is_dynamic);
  m.dynamic_typing(false);
  const bool integer =
      std::holds_alternative<std::int64_t>(value) || std::holds_alternative<std::vector<std::int64_t>>(value);
  const bool floating = std::holds_alternative<double>(value) || std::holds_alternative<std::vector<double>>(value);
  if ((desc.min || desc.max) && floating) {
    rcl_interfaces::msg::FloatingPointRange r;
    r.from_value(desc.min.value_or(std::numeric_limits<double>::lowest()));
    r.to_value(desc.max.value_or(std::numeric_limits<double>::max()));
    r.step(0.0);
    m.floating_point_range().push_back(r);
  }
  if ((desc.min || desc.max) && integer) {
    // Bounds are kept as doubles: the integers they admit.
    constexpr double lo = static_cast<double>(std::numeric_limits<std::int64_t>::min());
    constexpr double hi = 9.2e18;  // below 2^63: converts back without overflow
    rcl_interfaces::msg::IntegerRange r;
    r.from_value(desc.min ? static_cast<std::int64_t>(std::ceil(std::max(*desc.min, lo)))
                          : std::numeric_limits<std::int64_t>::min());
    r.to_value(desc.max ? static_cast<std::int64_t>(std::floor(std::min(*desc.max, hi)))
                        : std::numeric_limits<std::int64_t>::max());
    r.step(0);
    m.integer_range().push_back(r);
  }
  return m;
}

}  // namespace alphanav::runtime
