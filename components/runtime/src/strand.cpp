#include "alphanav/runtime/strand.hpp"

#include <algorithm>
#include <exception>
#include <limits>

#include "alphanav/runtime/clock.hpp"

namespace alphanav::runtime {
namespace {

std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Strand::Clock::now().time_since_epoch()).count();
}

}  // namespace

Strand::Strand(std::string name, ErrorHandler on_error) : name_(std::move(name)), on_error_(std::move(on_error)) {}

Strand::~Strand() {
  stop();
}

void Strand::post(std::function<void()> task) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) return;
    tasks_.push_back(std::move(task));
  }
  cv_.notify_one();
}

int Strand::add(Timer t) {
  int id = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    id = next_timer_id_++;
    timers_[id] = std::move(t);
  }
  cv_.notify_one();
  return id;
}

int Strand::add_timer(Clock::duration period, std::function<void()> callback) {
  Timer t;
  t.period = std::max<std::int64_t>(1, std::chrono::duration_cast<std::chrono::nanoseconds>(period).count());
  t.next = steady_ns() + t.period;
  t.callback = std::move(callback);
  return add(std::move(t));
}

int Strand::add_node_timer(std::chrono::nanoseconds period, std::function<void()> callback) {
  Timer t;
  t.node_clock = true;
  t.period = std::max<std::int64_t>(1, period.count());
  t.next = node_clock::now_ns() + t.period;
  t.callback = std::move(callback);
  return add(std::move(t));
}

int Strand::add_node_deadline(std::int64_t deadline_ns, std::function<void()> callback) {
  Timer t;
  t.node_clock = true;
  t.once = true;
  t.next = deadline_ns;
  t.period = std::max<std::int64_t>(0, deadline_ns - node_clock::now_ns());
  t.callback = std::move(callback);
  return add(std::move(t));
}

void Strand::cancel_timer(int id) {
  std::lock_guard<std::mutex> lock(mutex_);
  timers_.erase(id);
}

void Strand::start() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (started_ || stopping_) return;
  started_ = true;
  // Periods count from the start: a node constructed long before it started
  // (the container waiting for /clock) does not begin with a burst of ticks.
  const std::int64_t steady = steady_ns(), node = node_clock::now_ns();
  for (auto& [id, t] : timers_)
    if (!t.once) t.next = (t.node_clock ? node : steady) + t.period;
  worker_ = std::thread([this] { run(); });
}

void Strand::request_stop() {
  std::deque<std::function<void()>> dropped;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    dropped.swap(tasks_);
  }
  cv_.notify_all();
  // `dropped` is destroyed here, outside the lock: a task's captures may post or cancel.
}

void Strand::stop() {
  request_stop();
  if (worker_.joinable() && std::this_thread::get_id() != worker_.get_id()) worker_.join();
}

void Strand::invoke(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const std::exception& e) {
    if (on_error_) on_error_(e.what());
  } catch (...) {
    if (on_error_) on_error_("unknown exception");
  }
}

void Strand::run() {
  worker_id_ = std::this_thread::get_id();
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    if (!tasks_.empty()) {
      auto task = std::move(tasks_.front());
      tasks_.pop_front();
      lock.unlock();
      invoke(task);
      lock.lock();
      continue;
    }
    if (timers_.empty()) {
      cv_.wait(lock);
      continue;
    }
    // The timer due first, by the wall time left until it is due.
    const std::int64_t steady = steady_ns(), node = node_clock::now_ns();
    const double scale = node_clock::time_scale();
    bool any_node = false;
    std::int64_t soonest = std::numeric_limits<std::int64_t>::max();  // [ns] wall
    auto due = timers_.end();
    for (auto it = timers_.begin(); it != timers_.end(); ++it) {
      Timer& t = it->second;
      std::int64_t left = 0;
      if (t.node_clock) {
        any_node = true;
        // The node clock stepped back (a /clock source restarted): keep the distance.
        if (t.next - node > t.period) t.next = node + t.period;
        left = static_cast<std::int64_t>(static_cast<double>(t.next - node) / scale);
      } else {
        left = t.next - steady;
      }
      if (left < soonest) {
        soonest = left;
        due = it;
      }
    }
    if (soonest > 0) {
      auto wait = std::chrono::nanoseconds(soonest);
      if (any_node) wait = std::min<std::chrono::nanoseconds>(wait, kNodeClockRecheck);
      cv_.wait_for(lock, wait);
      continue;
    }
    std::function<void()> callback;
    if (due->second.once) {
      callback = std::move(due->second.callback);
      timers_.erase(due);
    } else {
      Timer& t = due->second;
      const std::int64_t now = t.node_clock ? node : steady;
      t.next += t.period;
      if (t.next < now) t.next = now + t.period;  // missed whole periods: skip them
      callback = t.callback;                      // copy: the timer may be cancelled from inside
    }
    lock.unlock();
    invoke(callback);
    lock.lock();
  }
}

}  // namespace alphanav::runtime
