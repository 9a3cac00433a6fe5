// The generated tables (type_hashes.cpp, type_schemas.cpp) are sorted by
// ros_name: a lookup is a binary search.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string_view>

namespace alphanav::msgs {

template <class Entry>
const Entry* find_by_ros_name(const Entry* table, std::size_t count, std::string_view ros_name) {
  const Entry* end = table + count;
  const Entry* it = std::lower_bound(
      table, end, ros_name, [](const Entry& e, std::string_view n) { return std::string_view(e.ros_name) < n; });
  return it != end && std::string_view(it->ros_name) == ros_name ? it : nullptr;
}

}  // namespace alphanav::msgs
