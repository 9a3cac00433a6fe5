#include "alphanav/runtime/emergency_stop.hpp"

#include <exception>
#include <map>
#include <mutex>
#include <utility>

#include "alphanav/runtime/logging.hpp"

namespace alphanav::runtime {
namespace {

struct Entry {
  std::string what;
  std::function<void()> stop;
};

struct Registry {
  // Held while a stop runs, so a handle is never destroyed (and its node with
  // it) while its stop is being called.
  std::mutex mutex;
  std::map<std::uint64_t, Entry> entries;
  std::uint64_t next_id = 1;
};

Registry& registry() {
  static Registry r;  // never destroyed before the last handle: handles live in nodes, nodes in main
  return r;
}

}  // namespace

EmergencyStop::EmergencyStop(std::string what, std::function<void()> stop) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  id_ = r.next_id++;
  r.entries.emplace(id_, Entry{std::move(what), std::move(stop)});
}

EmergencyStop::~EmergencyStop() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.entries.erase(id_);
}

std::size_t run_emergency_stops(const std::string& why) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  std::size_t ran = 0;
  for (auto& [id, entry] : r.entries) {
    try {
      entry.stop();
      ++ran;
      log_message(LogLevel::Info, "alphanav", entry.what + " stopped (" + why + ")");
    } catch (const std::exception& e) {
      log_message(LogLevel::Error, "alphanav", entry.what + ": stop failed (" + why + "): " + e.what());
    } catch (...) {
      log_message(LogLevel::Error, "alphanav", entry.what + ": stop failed (" + why + ")");
    }
  }
  return ran;
}

}  // namespace alphanav::runtime
