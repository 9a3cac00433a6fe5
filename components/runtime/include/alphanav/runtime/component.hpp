// Component registration, as rclcpp_components: a component is a Node subclass
// constructible from NodeOptions, registered with one line at the end of its .cpp:
//
//   ALPHANAV_REGISTER_COMPONENT(alphanav::components::Talker, "talker")
//
// The container, standalone runs and tests all create components through
// ComponentRegistry. Component sources are linked as an OBJECT library, so the
// linker cannot drop a registration (tests/runtime/test_registry.cpp checks it).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "alphanav/runtime/node.hpp"

namespace alphanav::runtime {

using ComponentFactory = std::function<std::unique_ptr<Node>(NodeOptions)>;

struct ComponentInfo {
  std::string name;        ///< what launch files use in `type:` ("talker")
  std::string class_name;  ///< the C++ class ("alphanav::components::Talker")
  ComponentFactory factory;
};

class ComponentRegistry {
 public:
  static ComponentRegistry& instance();
  void add(ComponentInfo info);
  /// Looks up by name or class name; nullptr if unknown.
  const ComponentInfo* find(const std::string& type) const;
  /// Creates a component; throws UnknownComponent listing the known types.
  std::unique_ptr<Node> create(const std::string& type, NodeOptions options) const;
  std::vector<const ComponentInfo*> list() const;

 private:
  std::map<std::string, ComponentInfo> components_;
};

struct ComponentRegistrar {
  ComponentRegistrar(const char* name, const char* class_name, ComponentFactory factory) {
    ComponentRegistry::instance().add({name, class_name, std::move(factory)});
  }
};

}  // namespace alphanav::runtime

#define ALPHANAV_COMPONENT_CONCAT_(a, b) a##b
#define ALPHANAV_COMPONENT_CONCAT(a, b) ALPHANAV_COMPONENT_CONCAT_(a, b)
#define ALPHANAV_REGISTER_COMPONENT(Class, name)                                                                 \
  namespace {                                                                                                    \
  const ::alphanav::runtime::ComponentRegistrar ALPHANAV_COMPONENT_CONCAT(alphanav_registrar_, __LINE__)(        \
      name, #Class, [](::alphanav::runtime::NodeOptions options) -> std::unique_ptr<::alphanav::runtime::Node> { \
        return std::make_unique<Class>(std::move(options));                                                      \
      });                                                                                                        \
  }
