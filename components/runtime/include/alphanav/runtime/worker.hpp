// Workers: the threads a node owns through the runtime, for work that must
// not hold the node's strand (rendering a camera frame, a blocking driver
// read). A node declares one with Node::create_worker in its constructor; the
// runtime starts it at Node::start() and stops and joins it at Node::stop(),
// so nothing runs before the container starts the node (with use_sim_time:
// before the first /clock) and nothing runs after it stopped. An exception
// escaping a worker takes the same path as one escaping a callback: FATAL
// log, then shutdown with exit code 1.
//
// The worker function runs once and loops on its StopToken:
//
//   node.create_worker("camera", [this](runtime::StopToken& stop) {
//     for (auto next = now(); stop.sleep_until(next += period);) render();
//   });
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "alphanav/runtime/time.hpp"

namespace alphanav::runtime {

/// The stop request of one worker, and node-clock sleeps that end at it.
class StopToken {
 public:
  bool stop_requested() const;
  /// Sleeps until node time reaches `t`; false (at once) when a stop was
  /// requested. Follows time_scale changes and /clock jumps (noticed within
  /// Strand::kNodeClockRecheck of wall time).
  bool sleep_until(Time t);
  /// Sleeps `node_span` of node time; false when a stop was requested.
  bool sleep_for(std::chrono::duration<double> node_span);
  /// Asks the worker to stop; wakes its sleep.
  void request_stop();

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool stop_ = false;
};

class Worker {
 public:
  using Function = std::function<void(StopToken&)>;
  /// Called with the exception text when `fn` throws.
  using ErrorHandler = std::function<void(const std::string&)>;

  Worker(std::string name, Function fn, ErrorHandler on_error);
  /// Stops and joins.
  ~Worker();
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  const std::string& name() const { return name_; }
  /// Starts the thread (once; not after stop).
  void start();
  /// Requests the stop; does not wait.
  void request_stop() { token_.request_stop(); }
  /// Requests the stop and joins (not from the worker itself).
  void stop();

 private:
  std::string name_;
  Function fn_;
  ErrorHandler on_error_;
  StopToken token_;
  std::mutex mutex_;
  bool started_ = false;
  std::thread thread_;
};

}  // namespace alphanav::runtime
