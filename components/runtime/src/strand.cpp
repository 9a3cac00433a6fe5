#include "alphanav/runtime/strand.hpp"

#include <exception>

namespace alphanav::runtime {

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

int Strand::add_timer(Clock::duration period, std::function<void()> callback) {
  int id = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    id = next_timer_id_++;
    timers_[id] = Timer{period, Clock::now() + period, std::move(callback)};
  }
  cv_.notify_one();
  return id;
}

void Strand::cancel_timer(int id) {
  std::lock_guard<std::mutex> lock(mutex_);
  timers_.erase(id);
}

void Strand::start() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (started_ || stopping_) return;
  started_ = true;
  worker_ = std::thread([this] { run(); });
}

void Strand::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    tasks_.clear();
  }
  cv_.notify_all();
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
    // The earliest due timer, if any.
    auto due = timers_.end();
    for (auto it = timers_.begin(); it != timers_.end(); ++it)
      if (due == timers_.end() || it->second.next < due->second.next) due = it;
    if (due == timers_.end()) {
      cv_.wait(lock);
      continue;
    }
    const auto now = Clock::now();
    if (due->second.next > now) {
      cv_.wait_until(lock, due->second.next);
      continue;
    }
    Timer& t = due->second;
    t.next += t.period;
    if (t.next < now) t.next = now + t.period;  // missed whole periods: skip them
    auto callback = t.callback;                 // copy: the timer may be cancelled from inside
    lock.unlock();
    invoke(callback);
    lock.lock();
  }
}

}  // namespace alphanav::runtime
