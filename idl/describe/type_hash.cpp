#include "alphanav/msgs/type_hash.hpp"

#include <algorithm>

namespace alphanav::msgs {

const char* type_hash(std::string_view ros_name) {
  const TypeHashEntry* end = kTypeHashes + kTypeHashCount;
  const TypeHashEntry* it =
      std::lower_bound(kTypeHashes, end, ros_name,
                       [](const TypeHashEntry& e, std::string_view n) { return std::string_view(e.ros_name) < n; });
  return it != end && std::string_view(it->ros_name) == ros_name ? it->hash : nullptr;
}

}  // namespace alphanav::msgs
