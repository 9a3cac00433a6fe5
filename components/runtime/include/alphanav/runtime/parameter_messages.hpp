// Parameters as rcl_interfaces puts them on the wire: values, their type
// codes (ParameterType), and descriptors with our ranges and descriptions.
#pragma once

#include <rcl_interfaces/msg/ParameterDescriptor.h>
#include <rcl_interfaces/msg/ParameterValue.h>

#include <cstdint>
#include <optional>
#include <string>

#include "alphanav/runtime/parameters.hpp"

namespace alphanav::runtime {

/// ParameterType's code of a value (PARAMETER_BOOL 1 … PARAMETER_STRING_ARRAY 9).
std::uint8_t parameter_type_code(const ParameterValue& value);
rcl_interfaces::msg::ParameterValue to_parameter_value_msg(const ParameterValue& value);
/// The value a message carries; nullopt, with `why`, for PARAMETER_NOT_SET
/// (an undeclare: our parameters stay declared), byte arrays (none of ours
/// is one) and unknown type codes.
std::optional<ParameterValue> from_parameter_value_msg(const rcl_interfaces::msg::ParameterValue& message,
                                                       std::string& why);
/// describe_parameters' answer for `name` (declared as `value` with `desc`):
/// type, description, constraints in words (choices, length, a file path),
/// read_only unless dynamic(), and the range as floating_point_range or
/// integer_range (step 0).
rcl_interfaces::msg::ParameterDescriptor to_descriptor_msg(const std::string& name, const ParameterValue& value,
                                                           const ParameterDescriptor& desc);

}  // namespace alphanav::runtime
