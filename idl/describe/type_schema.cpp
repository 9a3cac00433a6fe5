#include "alphanav/msgs/type_schema.hpp"

#include <algorithm>

namespace alphanav::msgs {

const char* type_schema(std::string_view ros_name) {
  const TypeSchemaEntry* end = kTypeSchemas + kTypeSchemaCount;
  const TypeSchemaEntry* it =
      std::lower_bound(kTypeSchemas, end, ros_name,
                       [](const TypeSchemaEntry& e, std::string_view n) { return std::string_view(e.ros_name) < n; });
  return it != end && std::string_view(it->ros_name) == ros_name ? it->schema : nullptr;
}

}  // namespace alphanav::msgs
