// A process whose shutdown hangs, as `alphanav run` would run it: a simulated
// motor controller and a node whose on_shutdown never returns (shut down first,
// in reverse order, so the motor controller's own on_shutdown is never reached).
// Only the emergency stop can turn the motors off; run_emergency_exit.sh sends
// the signals and reads the log.
#include <chrono>
#include <cstdio>
#include <thread>

#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/container.hpp"
#include "alphanav/runtime/launch.hpp"

namespace {
class HangOnShutdown : public alphanav::runtime::Node {
 public:
  explicit HangOnShutdown(alphanav::runtime::NodeOptions options) : Node(std::move(options)) {}
  void on_shutdown() override {
    std::printf("hanging in on_shutdown\n");
    std::fflush(stdout);
    for (;;) std::this_thread::sleep_for(std::chrono::hours(1));  // what is tested: a shutdown that never ends
  }
};
}  // namespace
ALPHANAV_REGISTER_COMPONENT(HangOnShutdown, "hang_on_shutdown")

int main() {
  using namespace alphanav::runtime;
  SignalWatcher signals;
  const auto launch = parse_launch_yaml(R"(components:
  - type: motor_step_controller
    parameters: [{driver: sim, sim.robot: emergency_exit}]
  - type: hang_on_shutdown
)",
                                        "emergency_exit.yaml");
  Container container;
  for (const auto& spec : launch.components) container.add(spec);
  container.start();
  std::printf("started\n");
  std::fflush(stdout);
  wait_for_shutdown();
  container.shutdown();  // hangs; only a second signal ends the process
  return 0;
}
