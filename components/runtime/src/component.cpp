#include "alphanav/runtime/component.hpp"

#include "alphanav/runtime/errors.hpp"

namespace alphanav::runtime {

ComponentRegistry& ComponentRegistry::instance() {
  static ComponentRegistry registry;
  return registry;
}

void ComponentRegistry::add(ComponentInfo info) {
  const std::string key = info.name;
  components_[key] = std::move(info);
}

const ComponentInfo* ComponentRegistry::find(const std::string& type) const {
  auto it = components_.find(type);
  if (it != components_.end()) return &it->second;
  for (const auto& [name, info] : components_)
    if (info.class_name == type) return &info;
  return nullptr;
}

std::unique_ptr<Node> ComponentRegistry::create(const std::string& type, NodeOptions options) const {
  const ComponentInfo* info = find(type);
  if (info == nullptr) {
    std::string known;
    for (const auto& [name, i] : components_) known += (known.empty() ? "" : ", ") + name;
    throw UnknownComponent("unknown component type '" + type + "' (known: " + (known.empty() ? "none" : known) + ")");
  }
  return info->factory(std::move(options));
}

std::vector<const ComponentInfo*> ComponentRegistry::list() const {
  std::vector<const ComponentInfo*> out;
  for (const auto& [name, info] : components_) out.push_back(&info);
  return out;
}

}  // namespace alphanav::runtime
