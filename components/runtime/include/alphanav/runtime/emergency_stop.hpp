// What must happen on every way out of the process that the runtime controls,
// the immediate ones too: motors off. A node that drives hardware registers its
// stop; the signal watcher runs every registered stop before a second signal
// exits at once, and so does the terminate handler `alphanav run` installs. The
// normal ways out (the first signal, a fatal callback, a finished job) go through
// the nodes' on_shutdown(), which stops the motors itself.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace alphanav::runtime {

/// A registered stop, for as long as this handle lives.
class EmergencyStop {
 public:
  /// `what` names it in the log ("/motor_step_controller motors").
  EmergencyStop(std::string what, std::function<void()> stop);
  ~EmergencyStop();
  EmergencyStop(const EmergencyStop&) = delete;
  EmergencyStop& operator=(const EmergencyStop&) = delete;

 private:
  std::uint64_t id_;
};

/// Runs every registered stop (an exception is logged, the rest still run) and
/// says each at INFO with `why`; returns how many ran. Safe from any thread; not
/// from a signal handler (the runtime takes signals on a thread of its own).
std::size_t run_emergency_stops(const std::string& why);

}  // namespace alphanav::runtime
