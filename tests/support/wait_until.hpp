// Waiting in tests: for a condition, with a deadline, never for a fixed time.
// A fixed sleep passes on an idle machine and fails on a loaded one (or, made
// long enough for the loaded one, wastes time on the idle one); a deadline on
// the condition returns as soon as it holds and fails only when it never does.
#pragma once

#include <chrono>
#include <thread>

namespace alphanav::test {

/// Polls `condition` every `poll` until it returns true (→ true) or `timeout`
/// has passed (→ false, after one last look). `timeout` is a generous bound
/// for a loaded machine, not an expectation of how long it takes.
template <class Condition>
bool wait_until(Condition&& condition, std::chrono::steady_clock::duration timeout,
                std::chrono::steady_clock::duration poll = std::chrono::milliseconds(5)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= deadline) return condition();
    std::this_thread::sleep_for(poll);
  }
  return true;
}

/// Calls `act` (e.g. publish one probe), then checks `condition`, every
/// `period` until the condition holds (→ true) or `timeout` passed (→ false).
/// For what must be repeated until it is seen: a best-effort message, a
/// command stream a watchdog expects at a rate.
template <class Act, class Condition>
bool repeat_until(Act&& act, Condition&& condition, std::chrono::steady_clock::duration period,
                  std::chrono::steady_clock::duration timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  auto next = std::chrono::steady_clock::now();
  while (true) {
    act();
    next += period;
    while (std::chrono::steady_clock::now() < next) {
      if (condition()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (condition()) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
  }
}

}  // namespace alphanav::test
