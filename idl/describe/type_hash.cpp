#include "alphanav/msgs/type_hash.hpp"

#include "sorted_table.hpp"

namespace alphanav::msgs {

const char* type_hash(std::string_view ros_name) {
  const TypeHashEntry* e = find_by_ros_name(kTypeHashes, kTypeHashCount, ros_name);
  return e != nullptr ? e->hash : nullptr;
}

}  // namespace alphanav::msgs
