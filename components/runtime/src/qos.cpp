#include "alphanav/runtime/qos.hpp"

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "alphanav/msgs/type_hash.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/runtime/names.hpp"
#include "alphanav/runtime/ros_distro.hpp"
#include "dds_wait.hpp"

namespace alphanav::runtime {
namespace dds = eprosima::fastdds::dds;

namespace {
template <class Q>
void apply_common(const QoS& qos, Q& out) {
  out.reliability().kind =
      qos.reliability == Reliability::Reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  out.durability().kind =
      qos.durability == Durability::TransientLocal ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  out.history().kind = qos.history == History::KeepLast ? dds::KEEP_LAST_HISTORY_QOS : dds::KEEP_ALL_HISTORY_QOS;
  out.history().depth = static_cast<int32_t>(qos.depth == 0 ? 1 : qos.depth);
  // As rmw_fastrtps: let histories grow instead of preallocating for the
  // largest sample (maps and images vary in size).
  out.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
}
}  // namespace

void apply_qos(const QoS& qos, dds::DataWriterQos& out) {
  apply_common(qos, out);
  out.publish_mode().kind = dds::SYNCHRONOUS_PUBLISH_MODE;
  if (qos.lifespan > 0)
    out.lifespan().duration = dds_duration(std::chrono::nanoseconds(static_cast<std::int64_t>(qos.lifespan * 1e9)));
}

void apply_qos(const QoS& qos, dds::DataReaderQos& out) {
  apply_common(qos, out);
}

namespace {
template <class Q>
void set_type_hash(const std::string& dds_type_name, Q& out) {
  if (ros_distro().distro == RosDistro::kHumble) return;
  const char* hash = msgs::type_hash(ros_type_name(dds_type_name));
  if (hash == nullptr) return;
  const std::string text = std::string("typehash=") + hash + ";";
  out.user_data().data_vec(std::vector<eprosima::fastrtps::rtps::octet>(text.begin(), text.end()));
}
}  // namespace

void apply_type_hash(const std::string& dds_type_name, dds::DataWriterQos& out) {
  set_type_hash(dds_type_name, out);
}
void apply_type_hash(const std::string& dds_type_name, dds::DataReaderQos& out) {
  set_type_hash(dds_type_name, out);
}

namespace {
struct NamedProfile {
  const char* name;
  QoS (*make)();
};
const NamedProfile kProfiles[] = {
    {"default", &QoS::default_profile}, {"sensor_data", &QoS::sensor_data},
    {"latched", &QoS::latched},         {"realsense_default", &QoS::realsense_default},
    {"services", &QoS::services},       {"clock", &QoS::clock},
};
}  // namespace

QoS QoS::from_name(const std::string& name, const std::string& what) {
  for (const auto& p : kProfiles)
    if (name == p.name) return p.make();
  std::string names;
  for (const auto& n : profile_names()) names += (names.empty() ? "'" : ", '") + n + "'";
  throw ConfigError(what + ": unknown QoS profile '" + name + "' (one of " + names + ")");
}

const std::vector<std::string>& QoS::profile_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& p : kProfiles) out.emplace_back(p.name);
    return out;
  }();
  return names;
}

Reliability QoS::parse_reliability(const std::string& text, const std::string& what) {
  if (text == "reliable") return Reliability::Reliable;
  if (text == "best_effort") return Reliability::BestEffort;
  throw ConfigError(what + ": reliability must be 'reliable' or 'best_effort', got '" + text + "'");
}

Durability QoS::parse_durability(const std::string& text, const std::string& what) {
  if (text == "volatile") return Durability::Volatile;
  if (text == "transient_local") return Durability::TransientLocal;
  throw ConfigError(what + ": durability must be 'volatile' or 'transient_local', got '" + text + "'");
}

std::string QoS::describe() const {
  return std::string(reliability == Reliability::Reliable ? "reliable" : "best_effort") + ", " +
         (durability == Durability::TransientLocal ? "transient_local" : "volatile") + ", " +
         (history == History::KeepLast ? "keep_last " + std::to_string(depth) : std::string("keep_all"));
}

}  // namespace alphanav::runtime
