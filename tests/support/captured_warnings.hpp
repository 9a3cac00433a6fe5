// The WARN lines logged while one of these lives, for tests that expect a
// warning (naming a topic, a publisher, a key).
#pragma once

#include <mutex>
#include <string>
#include <vector>

#include "alphanav/runtime/logging.hpp"

namespace alphanav::test {

class CapturedWarnings {
 public:
  CapturedWarnings()
      : id_(runtime::add_log_sink([this](const runtime::LogRecord& r) {
          if (r.level != runtime::LogLevel::Warn) return;
          std::lock_guard<std::mutex> lock(mutex_);
          items_.emplace_back(r.message);
        })) {}
  ~CapturedWarnings() { runtime::remove_log_sink(id_); }
  CapturedWarnings(const CapturedWarnings&) = delete;
  CapturedWarnings& operator=(const CapturedWarnings&) = delete;

  /// The first warning that contains every one of `parts`, or "".
  std::string find(const std::vector<std::string>& parts) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& m : items_) {
      bool all = true;
      for (const auto& p : parts) all = all && m.find(p) != std::string::npos;
      if (all) return m;
    }
    return {};
  }
  bool contains(const std::string& text) { return !find({text}).empty(); }

 private:
  std::mutex mutex_;
  std::vector<std::string> items_;
  int id_;
};

}  // namespace alphanav::test
