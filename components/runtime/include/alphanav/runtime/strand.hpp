// A node's executor: one worker thread that runs the node's callbacks (timers,
// subscriptions, service requests) one at a time, in order. Callbacks of one
// node therefore never run concurrently; different nodes run in parallel, so a
// node may block on a service call served by another node of the same process.
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>

namespace alphanav::runtime {

class Strand {
 public:
  using Clock = std::chrono::steady_clock;
  /// Called with the exception text when a callback throws.
  using ErrorHandler = std::function<void(const std::string&)>;

  explicit Strand(std::string name, ErrorHandler on_error = {});
  ~Strand();
  Strand(const Strand&) = delete;
  Strand& operator=(const Strand&) = delete;

  /// Queues `task`; it runs on the worker after start(). Dropped once stopped.
  void post(std::function<void()> task);
  /// Fixed-rate timer (absolute deadlines; a late tick does not shift later ones
  /// unless a whole period was missed). Returns an id for cancel_timer.
  int add_timer(Clock::duration period, std::function<void()> callback);
  void cancel_timer(int id);

  /// Starts the worker; tasks posted earlier run now, in order.
  void start();
  /// Stops the worker after the running callback returns and joins it; pending
  /// tasks are dropped. Safe to call twice, not from the worker itself.
  void stop();
  bool running_on_worker() const { return std::this_thread::get_id() == worker_id_; }
  const std::string& name() const { return name_; }

 private:
  struct Timer {
    Clock::duration period;
    Clock::time_point next;
    std::function<void()> callback;
  };
  void run();
  void invoke(const std::function<void()>& fn);

  std::string name_;
  ErrorHandler on_error_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::function<void()>> tasks_;
  std::map<int, Timer> timers_;
  int next_timer_id_ = 1;
  bool started_ = false;
  bool stopping_ = false;
  std::thread worker_;
  std::thread::id worker_id_;
};

}  // namespace alphanav::runtime
