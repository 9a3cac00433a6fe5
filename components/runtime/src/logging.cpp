#include "alphanav/runtime/logging.hpp"

#include <atomic>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <vector>

namespace alphanav::runtime {
namespace {

LogLevel initial_level() {
  if (const char* env = std::getenv("ALPHANAV_LOG_LEVEL")) {
    if (auto level = parse_log_level(env)) return *level;
  }
  return LogLevel::Info;
}

std::atomic<LogLevel>& level_ref() {
  static std::atomic<LogLevel> level{initial_level()};
  return level;
}

// A sink is called under its own lock, not the registry's: a slow sink (a
// DDS write) holds up only its own next record, and remove_log_sink waits
// for a call running now by taking that lock.
struct SinkEntry {
  std::mutex mutex;
  LogSink sink;
  bool removed = false;
};
struct Sinks {
  std::mutex mutex;
  std::map<int, std::shared_ptr<SinkEntry>> sinks;
  int next_id = 1;
};
Sinks& sinks() {
  static Sinks s;
  return s;
}

FILE* output_stream() {
  static FILE* stream = [] {
    const char* env = std::getenv("RCUTILS_LOGGING_USE_STDOUT");
    return (env != nullptr && std::string_view(env) == "1") ? stdout : stderr;
  }();
  return stream;
}

thread_local bool in_sink = false;

}  // namespace

std::optional<LogLevel> parse_log_level(std::string_view text) {
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "debug") return LogLevel::Debug;
  if (lower == "info") return LogLevel::Info;
  if (lower == "warn" || lower == "warning") return LogLevel::Warn;
  if (lower == "error") return LogLevel::Error;
  if (lower == "fatal") return LogLevel::Fatal;
  return std::nullopt;
}

std::string_view log_level_name(LogLevel level) {
  switch (level) {
    case LogLevel::Debug:
      return "DEBUG";
    case LogLevel::Info:
      return "INFO";
    case LogLevel::Warn:
      return "WARN";
    case LogLevel::Error:
      return "ERROR";
    case LogLevel::Fatal:
      return "FATAL";
  }
  return "INFO";
}

void set_log_level(LogLevel level) {
  level_ref().store(level);
}
LogLevel log_level() {
  return level_ref().load();
}

int add_log_sink(LogSink sink) {
  auto entry = std::make_shared<SinkEntry>();
  entry->sink = std::move(sink);
  std::lock_guard<std::mutex> lock(sinks().mutex);
  const int id = sinks().next_id++;
  sinks().sinks.emplace(id, std::move(entry));
  return id;
}

void remove_log_sink(int id) {
  std::shared_ptr<SinkEntry> entry;
  {
    std::lock_guard<std::mutex> lock(sinks().mutex);
    const auto it = sinks().sinks.find(id);
    if (it == sinks().sinks.end()) return;
    entry = it->second;
    sinks().sinks.erase(it);
  }
  std::lock_guard<std::mutex> lock(entry->mutex);  // a call running now ends first
  entry->removed = true;
}

void log_message(LogLevel level, std::string_view logger, std::string_view message, SourceLocation location) {
  if (level < log_level()) return;
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(now).count();
  const auto us = ns / 1000;
  char stamp[32];
  std::snprintf(stamp, sizeof stamp, "%lld.%06lld", static_cast<long long>(us / 1000000),
                static_cast<long long>(us % 1000000));
  std::string line;
  line.reserve(message.size() + logger.size() + 48);
  line.append("[").append(log_level_name(level)).append("] [").append(stamp).append("] [");
  line.append(logger).append("]: ").append(message).append("\n");
  std::fwrite(line.data(), 1, line.size(), output_stream());
  std::fflush(output_stream());
  if (in_sink) return;  // a sink that logs must not recurse
  struct InSink {
    InSink() { in_sink = true; }
    ~InSink() { in_sink = false; }
  } guard;
  std::vector<std::shared_ptr<SinkEntry>> entries;
  {
    std::lock_guard<std::mutex> lock(sinks().mutex);
    for (const auto& [id, entry] : sinks().sinks) entries.push_back(entry);
  }
  const LogRecord record{level, logger, message, location, static_cast<std::int64_t>(ns)};
  for (const auto& entry : entries) {
    std::lock_guard<std::mutex> lock(entry->mutex);
    if (!entry->removed) entry->sink(record);
  }
}

void ThrottledLog::log(const Logger& logger, LogLevel level, const std::string& key, std::string_view message,
                       SourceLocation at) {
  const auto now = std::chrono::steady_clock::now();
  unsigned suppressed = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Entry& e = entries_[key];
    if (e.seen && now - e.last < period_) {
      ++e.suppressed;
      return;
    }
    suppressed = e.suppressed;
    e = Entry{now, 0, true};
  }
  if (suppressed == 0) {
    logger.log(level, message, at);
  } else {
    logger.log(level, std::string(message) + " (" + std::to_string(suppressed) + " similar messages suppressed)", at);
  }
}

}  // namespace alphanav::runtime
