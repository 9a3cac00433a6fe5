// Console logging in the rcutils layout:
//   [INFO] [1702400000.123456] [node_name]: message
// Written to stderr like rcutils (RCUTILS_LOGGING_USE_STDOUT=1 selects stdout).
// Each record also goes to the sinks: a node's forwards its own lines to
// /rosout as rcl_interfaces/msg/Log, with the file, function and line that
// logged them.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>

namespace alphanav::runtime {

enum class LogLevel { Debug = 10, Info = 20, Warn = 30, Error = 40, Fatal = 50 };

/// "debug"/"INFO"/... -> level; nullopt for anything else.
std::optional<LogLevel> parse_log_level(std::string_view text);
std::string_view log_level_name(LogLevel level);

/// Process-wide minimum level (default Info, or ALPHANAV_LOG_LEVEL / --log-level).
void set_log_level(LogLevel level);
LogLevel log_level();

/// Where a line was logged: the caller's, by default arguments (C++17 has no
/// std::source_location; GCC and Clang give these builtins).
struct SourceLocation {
  const char* file = "";
  const char* function = "";
  int line = 0;
  static constexpr SourceLocation current(const char* file = __builtin_FILE(),
                                          const char* function = __builtin_FUNCTION(), int line = __builtin_LINE()) {
    return {file, function, line};
  }
};

/// One emitted line, as a sink receives it.
struct LogRecord {
  LogLevel level;
  std::string_view logger;
  std::string_view message;
  SourceLocation location;
  std::int64_t stamp_ns;  ///< [ns] since the Unix epoch (system clock), as the console line's stamp
};

/// Receives every emitted record (after level filtering), on the thread that
/// logged it; a sink's own logging is not fed back to the sinks.
using LogSink = std::function<void(const LogRecord&)>;
/// Adds a sink; returns an id for remove_log_sink.
int add_log_sink(LogSink sink);
void remove_log_sink(int id);

/// Formats and writes one record; thread-safe, one write per line.
void log_message(LogLevel level, std::string_view logger, std::string_view message,
                 SourceLocation location = SourceLocation::current());

/// A named logger, cheap to copy.
class Logger {
 public:
  explicit Logger(std::string name) : name_(std::move(name)) {}
  const std::string& name() const { return name_; }
  bool enabled(LogLevel level) const { return level >= log_level(); }
  void log(LogLevel level, std::string_view message, SourceLocation at = SourceLocation::current()) const {
    if (enabled(level)) log_message(level, name_, message, at);
  }
  void debug(std::string_view m, SourceLocation at = SourceLocation::current()) const { log(LogLevel::Debug, m, at); }
  void info(std::string_view m, SourceLocation at = SourceLocation::current()) const { log(LogLevel::Info, m, at); }
  void warn(std::string_view m, SourceLocation at = SourceLocation::current()) const { log(LogLevel::Warn, m, at); }
  void error(std::string_view m, SourceLocation at = SourceLocation::current()) const { log(LogLevel::Error, m, at); }
  void fatal(std::string_view m, SourceLocation at = SourceLocation::current()) const { log(LogLevel::Fatal, m, at); }

 private:
  std::string name_;
};

/// Logs a message for `key` at most once per `period`; the suppressed count is
/// appended to the next emitted line. Used for per-cause error logging of
/// bad input (one clear line, not a flood).
class ThrottledLog {
 public:
  explicit ThrottledLog(std::chrono::steady_clock::duration period) : period_(period) {}
  void log(const Logger& logger, LogLevel level, const std::string& key, std::string_view message,
           SourceLocation at = SourceLocation::current());

 private:
  struct Entry {
    std::chrono::steady_clock::time_point last{};
    unsigned suppressed = 0;
    bool seen = false;
  };
  std::chrono::steady_clock::duration period_;
  std::mutex mutex_;
  std::unordered_map<std::string, Entry> entries_;
};

}  // namespace alphanav::runtime
