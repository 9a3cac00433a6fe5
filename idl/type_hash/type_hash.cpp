#include "alphanav/msgs/type_hash.hpp"

#include <algorithm>

namespace alphanav::msgs {

const char* type_hash(std::string_view ros_name) {
  const TypeHashEntry* end = kTypeHashes + kTypeHashCount;
  const TypeHashEntry* it = std::lower_bound(kTypeHashes, end, ros_name, [](const TypeHashEntry& e, std::string_view n) {
    return std::string_view(e.ros_name) < n;
  });
  return it != end && std::string_view(it->ros_name) == ros_name ? it->hash : nullptr;
}

std::string ros_type_name(std::string_view dds) {
  // pkg::msg::dds_::Name_ -> pkg/msg/Name
  const auto a = dds.find("::");
  if (a == std::string_view::npos) return {};
  const auto b = dds.find("::", a + 2);
  if (b == std::string_view::npos || dds.compare(b, 8, "::dds_::") != 0) return {};
  const std::string_view name = dds.substr(b + 8);
  if (name.size() < 2 || name.back() != '_' || name.find("::") != std::string_view::npos) return {};
  return std::string(dds.substr(0, a)) + "/" + std::string(dds.substr(a + 2, b - a - 2)) + "/" +
         std::string(name.substr(0, name.size() - 1));
}

}  // namespace alphanav::msgs
