#include "alphanav/runtime/worker.hpp"

#include <pthread.h>

#include <algorithm>
#include <exception>

#include "alphanav/runtime/clock.hpp"
#include "alphanav/runtime/strand.hpp"

namespace alphanav::runtime {

bool StopToken::stop_requested() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stop_;
}

bool StopToken::sleep_until(Time t) {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    const std::int64_t left = t.nanoseconds() - node_clock::now_ns();  // [ns] node time
    if (left <= 0) return true;
    // Wake at the wall time that node span takes, or sooner to see a /clock jump.
    const auto wall = std::min<std::chrono::steady_clock::duration>(
        node_clock::to_wall(std::chrono::duration<double>(static_cast<double>(left) * 1e-9)),
        Strand::kNodeClockRecheck);
    cv_.wait_for(lock, wall);
  }
  return false;
}

bool StopToken::sleep_for(std::chrono::duration<double> node_span) {
  return sleep_until(Time(node_clock::now_ns()) + node_span);
}

void StopToken::request_stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
}

Worker::Worker(std::string name, Function fn, ErrorHandler on_error)
    : name_(std::move(name)), fn_(std::move(fn)), on_error_(std::move(on_error)) {}

Worker::~Worker() {
  stop();
  if (thread_.joinable()) thread_.detach();  // only when destroyed by its own thread
}

void Worker::start() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (started_ || token_.stop_requested()) return;
  started_ = true;
  thread_ = std::thread([this] {
    // Shows in top/gdb (15 characters at most).
    pthread_setname_np(pthread_self(), name_.substr(0, 15).c_str());
    try {
      fn_(token_);
    } catch (const std::exception& e) {
      if (on_error_) on_error_(e.what());
    } catch (...) {
      if (on_error_) on_error_("unknown exception");
    }
  });
}

void Worker::stop() {
  token_.request_stop();
  std::lock_guard<std::mutex> lock(mutex_);
  if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
}

}  // namespace alphanav::runtime
