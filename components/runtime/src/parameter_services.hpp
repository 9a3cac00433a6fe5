// A node's parameters for ROS 2 tools, as rclcpp's ParameterService and
// parameter events give them: `<node>/list_parameters`, `get_parameters`,
// `get_parameter_types`, `describe_parameters`, `set_parameters`,
// `set_parameters_atomically` (rcl_interfaces/srv), and /parameter_events
// (rcl_interfaces/msg/ParameterEvent: every declared parameter when the node
// starts, each change after). Requests run on the node's strand; a set is
// checked as a params file is (declared, type, range, choices, length), must
// be of a parameter declared dynamic(), and then goes to the node's
// on_set_parameters callback, which applies it or refuses with a reason.
#pragma once

#include <rcl_interfaces/msg/ParameterEvent.h>
#include <rcl_interfaces/srv/DescribeParameters.h>
#include <rcl_interfaces/srv/GetParameterTypes.h>
#include <rcl_interfaces/srv/GetParameters.h>
#include <rcl_interfaces/srv/ListParameters.h>
#include <rcl_interfaces/srv/SetParameters.h>
#include <rcl_interfaces/srv/SetParametersAtomically.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "alphanav/runtime/endpoint_owner.hpp"
#include "alphanav/runtime/parameters.hpp"
#include "alphanav/runtime/publisher.hpp"
#include "alphanav/runtime/service.hpp"

namespace alphanav::runtime {

class ParameterServices {
 public:
  /// `node_fqn` "/ns/name"; `store` outlives this.
  ParameterServices(EndpointOwner owner, std::string node_fqn, ParameterStore& store,
                    std::shared_ptr<SetParametersSlot> callback);
  /// /parameter_events: every declared parameter as new (when the node starts).
  void announce_declared();

 private:
  rcl_interfaces::msg::SetParametersResult set(const std::vector<rcl_interfaces::msg::Parameter>& parameters);
  void publish_event(const std::vector<ParameterChange>& changed, bool as_new);

  std::string node_fqn_;
  ParameterStore& store_;
  std::shared_ptr<SetParametersSlot> callback_;
  std::shared_ptr<Publisher<rcl_interfaces::msg::ParameterEvent>> events_;
  std::shared_ptr<Service<rcl_interfaces::srv::ListParameters>> list_;
  std::shared_ptr<Service<rcl_interfaces::srv::GetParameters>> get_;
  std::shared_ptr<Service<rcl_interfaces::srv::GetParameterTypes>> get_types_;
  std::shared_ptr<Service<rcl_interfaces::srv::DescribeParameters>> describe_;
  std::shared_ptr<Service<rcl_interfaces::srv::SetParameters>> set_;
  std::shared_ptr<Service<rcl_interfaces::srv::SetParametersAtomically>> set_atomically_;
};

}  // namespace alphanav::runtime
