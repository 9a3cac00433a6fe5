#include "alphanav/msgs/type_schema.hpp"

#include "sorted_table.hpp"

namespace alphanav::msgs {

const char* type_schema(std::string_view ros_name) {
  const TypeSchemaEntry* e = find_by_ros_name(kTypeSchemas, kTypeSchemaCount, ros_name);
  return e != nullptr ? e->schema : nullptr;
}

}  // namespace alphanav::msgs
