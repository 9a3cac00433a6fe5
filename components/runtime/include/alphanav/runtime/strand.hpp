// A node's executor: one worker thread that runs the node's callbacks (timers,
// subscriptions, service requests and replies) one at a time, in order.
// Callbacks of one node therefore never run concurrently; different nodes run
// in parallel, so a node may block on a service call served by another node of
// the same process.
//
// Timers run on either clock: the steady (wall) clock, or the node clock
// (runtime/clock.hpp: scaled by time_scale, or following /clock). A node-clock
// timer fires when node time reaches its deadline, so it follows a time_scale
// change or a /clock jump (noticed within kNodeClockRecheck of wall time).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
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
  /// How long [wall] the strand sleeps at most while a node-clock timer is
  /// pending: the bound on how late it notices a /clock jump.
  static constexpr std::chrono::milliseconds kNodeClockRecheck{50};

  explicit Strand(std::string name, ErrorHandler on_error = {});
  ~Strand();
  Strand(const Strand&) = delete;
  Strand& operator=(const Strand&) = delete;

  /// Queues `task`; it runs on the worker after start(). Dropped once stopped.
  void post(std::function<void()> task);
  /// Fixed-rate timer on the steady clock (absolute deadlines; a late tick
  /// does not shift later ones unless a whole period was missed). Periods
  /// count from start() (or from now, once started). Returns an id for cancel_timer.
  int add_timer(Clock::duration period, std::function<void()> callback);
  /// The same on the node clock: `period` is node time.
  int add_node_timer(std::chrono::nanoseconds period, std::function<void()> callback);
  /// Runs `callback` once, when node time reaches `deadline_ns` [ns since the
  /// epoch]. If the node clock steps back (a /clock source restarted), the
  /// deadline keeps its distance from the time it was set at.
  int add_node_deadline(std::int64_t deadline_ns, std::function<void()> callback);
  /// Called on the strand, no callback of timer `id` runs after this; from
  /// another thread, one that is already starting may still run. Ids of fired
  /// one-shot deadlines, and 0, are ignored.
  void cancel_timer(int id);

  /// Starts the worker; tasks posted earlier run now, in order.
  void start();
  /// No callback starts after this (the running one finishes); pending tasks
  /// are dropped. Does not wait.
  void request_stop();
  /// request_stop(), then joins the worker. Safe to call twice; from the
  /// worker itself it does not join.
  void stop();
  bool running_on_worker() const { return std::this_thread::get_id() == worker_id_; }
  const std::string& name() const { return name_; }

 private:
  // Runs `fn` as a callback: an exception goes to the error handler.
  void invoke(const std::function<void()>& fn);
  struct Timer {
    bool node_clock = false;  // false: steady clock
    bool once = false;
    std::int64_t period = 0;  // [ns] on its clock; for `once`, the span it was set for
    std::int64_t next = 0;    // [ns] on its clock (steady: since the steady epoch)
    std::function<void()> callback;
  };
  int add(Timer t);
  void run();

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
