// Sets a string parameter of a running node as rclcpp's parameter client
// does (raw Fast DDS, rmw_fastrtps' request/reply), again every 200 ms until
// killed or 60 s passed: a volatile /parameter_events reader that joins late
// then still sees a change. Prints each refusal; exit 1 if one was refused.
#include <rcl_interfaces/msg/ParameterType.h>
#include <rcl_interfaces/srv/SetParametersPubSubTypes.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "../planner_server/rmw_style_service.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s NODE PARAMETER STRING_VALUE\n", argv[0]);
    return 2;
  }
  namespace ri = rcl_interfaces;
  rmw_style::Participant dds;
  rmw_style::Service<ri::srv::SetParameters_Request, ri::srv::SetParameters_Response> set(
      dds, std::string(argv[1]) + "/set_parameters", new ri::srv::SetParameters_RequestPubSubType(),
      new ri::srv::SetParameters_ResponsePubSubType());
  if (!set.wait_matched(std::chrono::seconds(60))) {
    std::fprintf(stderr, "raw_param_set: no %s/set_parameters within 60 s\n", argv[1]);
    return 1;
  }
  ri::msg::Parameter p;
  p.name(argv[2]);
  p.value().type(ri::msg::ParameterType_Constants::PARAMETER_STRING);
  p.value().string_value(argv[3]);
  ri::srv::SetParameters_Request req;
  req.parameters({p});
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < end) {
    ri::srv::SetParameters_Response res;
    if (set.call(req, res) && !res.results().empty() && !res.results()[0].successful()) {
      std::fprintf(stderr, "raw_param_set: refused: %s\n", res.results()[0].reason().c_str());
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return 0;
}
