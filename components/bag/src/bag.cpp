#include "alphanav/bag/bag.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace alphanav::bag {
namespace fs = std::filesystem;
using mcap::McapError;

namespace {

// rmw's "infinite" duration, as rosbag2 writes it for deadline, lifespan and lease.
const char* kInfinite = "\n    sec: 2147483647\n    nsec: 4294967295";

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string offered_qos_yaml(const std::vector<OfferedQos>& profiles) {
  std::string out;
  for (const auto& q : profiles) {
    out += "- history: 3\n  depth: 0\n  reliability: " + std::string(q.reliable ? "1" : "2") +
           "\n  durability: " + std::string(q.transient_local ? "1" : "2") + "\n  deadline:" + kInfinite +
           "\n  lifespan:" + kInfinite + "\n  liveliness: 1\n  liveliness_lease_duration:" + kInfinite +
           "\n  avoid_ros_namespace_conventions: false\n";
  }
  if (!out.empty()) out.pop_back();
  return out;
}

std::vector<OfferedQos> parse_offered_qos(const std::string& yaml, const std::string& topic) {
  std::vector<OfferedQos> out;
  if (yaml.empty()) return out;
  try {
    const YAML::Node list = YAML::Load(yaml);
    if (!list.IsSequence()) throw McapError(topic + ": offered_qos_profiles is not a YAML list");
    for (const auto& p : list) {
      OfferedQos q;
      // Humble: 1 reliable, 2 best effort; 1 transient local, 2 volatile. Jazzy: the names.
      const std::string r = p["reliability"] ? p["reliability"].as<std::string>() : "1";
      const std::string d = p["durability"] ? p["durability"].as<std::string>() : "2";
      q.reliable = r == "1" || r == "reliable";
      q.transient_local = d == "1" || d == "transient_local";
      out.push_back(q);
    }
  } catch (const YAML::Exception& e) {
    throw McapError(topic + ": offered_qos_profiles is not YAML: " + e.what());
  }
  return out;
}

// ---------------------------------------------------------------- Writer

Writer::Writer(const std::string& folder, WriterOptions options) : folder_(folder), options_(std::move(options)) {
  if (fs::exists(folder_)) throw McapError("bag folder " + folder_ + " exists already (a bag is never overwritten)");
  std::error_code ec;
  fs::create_directories(folder_, ec);
  if (ec) throw McapError("cannot create the bag folder " + folder_ + ": " + ec.message());
  file_name_ = fs::path(folder_).filename().string() + "_0.mcap";
  mcap_ = std::make_unique<mcap::Writer>(
      (fs::path(folder_) / file_name_).string(),
      mcap::WriterOptions{"ros2", "alphanav", options_.compression, options_.chunk_size});
}

Writer::~Writer() {
  if (closed_) return;
  try {
    close();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bag: closing %s: %s\n", folder_.c_str(), e.what());
  }
}

std::uint16_t Writer::add_topic(const TopicInfo& topic) {
  auto s = schema_ids_.find(topic.type);
  if (s == schema_ids_.end())
    s = schema_ids_.emplace(topic.type, mcap_->add_schema(topic.type, "ros2msg", topic.schema)).first;
  std::map<std::string, std::string> metadata = {{"offered_qos_profiles", offered_qos_yaml(topic.qos)}};
  if (!topic.type_hash.empty()) metadata["topic_type_hash"] = topic.type_hash;
  const std::uint16_t id = mcap_->add_channel(s->second, topic.name, "cdr", metadata);
  topics_.push_back(topic);
  sequences_.push_back(0);
  return id;
}

void Writer::write(std::uint16_t topic, std::uint64_t log_ns, std::uint64_t publish_ns, const std::uint8_t* data,
                   std::size_t size) {
  mcap_->write(topic, ++sequences_.at(topic), log_ns, publish_ns, data, size);
}

void Writer::close() {
  if (closed_) return;
  closed_ = true;
  const mcap::Statistics st = mcap_->statistics();
  mcap_->close();
  const std::uint64_t start = st.message_start_time, duration = st.message_end_time - st.message_start_time;
  std::ostringstream y;
  y << "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: mcap\n  duration:\n    nanoseconds: "
    << duration << "\n  starting_time:\n    nanoseconds_since_epoch: " << start
    << "\n  message_count: " << st.message_count << "\n  topics_with_message_count:\n";
  for (std::size_t i = 0; i < topics_.size(); ++i) {
    const auto n = st.channel_message_counts.count(static_cast<std::uint16_t>(i))
                       ? st.channel_message_counts.at(static_cast<std::uint16_t>(i))
                       : 0;
    y << "    - topic_metadata:\n        name: " << topics_[i].name << "\n        type: " << topics_[i].type
      << "\n        serialization_format: cdr\n        offered_qos_profiles: "
      << quote(offered_qos_yaml(topics_[i].qos)) << "\n        type_description_hash: " << quote(topics_[i].type_hash)
      << "\n      message_count: " << n << "\n";
  }
  y << "  compression_format: \"\"\n  compression_mode: \"\"\n  relative_file_paths:\n    - " << file_name_
    << "\n  files:\n    - path: " << file_name_ << "\n      starting_time:\n        nanoseconds_since_epoch: " << start
    << "\n      duration:\n        nanoseconds: " << duration << "\n      message_count: " << st.message_count
    << "\n  custom_data: ~\n  ros_distro: " << options_.ros_distro << "\n";
  const std::string path = (fs::path(folder_) / "metadata.yaml").string();
  std::ofstream out(path);
  out << y.str();
  if (!out.flush()) throw McapError("cannot write " + path);
}

// ---------------------------------------------------------------- Reader

Reader::Reader(const std::string& path) : path_(path) {
  std::vector<std::string> files;
  if (fs::is_directory(path)) {
    const fs::path meta = fs::path(path) / "metadata.yaml";
    if (fs::exists(meta)) {
      has_metadata_ = true;
      try {
        const YAML::Node info = YAML::LoadFile(meta.string())["rosbag2_bagfile_information"];
        if (!info) throw McapError(meta.string() + ": no rosbag2_bagfile_information");
        const std::string storage = info["storage_identifier"] ? info["storage_identifier"].as<std::string>() : "";
        if (storage != "mcap")
          throw McapError(meta.string() + ": storage_identifier '" + storage + "': this reader reads mcap bags");
        for (const auto& f : info["relative_file_paths"])
          files.push_back((fs::path(path) / f.as<std::string>()).string());
      } catch (const YAML::Exception& e) {
        throw McapError(meta.string() + ": " + e.what());
      }
    } else {
      for (const auto& e : fs::directory_iterator(path))
        if (e.path().extension() == ".mcap") files.push_back(e.path().string());
      std::sort(files.begin(), files.end());
      if (files.empty()) throw McapError(path + ": no metadata.yaml and no .mcap file in the folder");
    }
  } else if (fs::exists(path)) {
    files.push_back(path);
  } else {
    throw McapError(path + ": no such bag (a bag folder or an .mcap file)");
  }
  for (const auto& f : files) {
    if (!fs::exists(f)) throw McapError(path + ": metadata.yaml names " + f + ", which is missing");
    files_.push_back(std::make_unique<mcap::Reader>(f));
    if (files_.back()->summary().profile != "ros2")
      throw McapError(f + ": profile '" + files_.back()->summary().profile + "', not a ROS 2 bag (profile ros2)");
  }
}

std::vector<TopicInfo> Reader::topics() const {
  std::map<std::string, TopicInfo> by_name;
  for (const auto& f : files_) {
    const auto& s = f->summary();
    for (const auto& [id, c] : s.channels) {
      TopicInfo t;
      t.name = c.topic;
      if (const auto sc = s.schemas.find(c.schema_id); sc != s.schemas.end()) {
        t.type = sc->second.name;
        t.schema = sc->second.data;
      }
      if (const auto q = c.metadata.find("offered_qos_profiles"); q != c.metadata.end())
        t.qos = parse_offered_qos(q->second, c.topic);
      if (const auto h = c.metadata.find("topic_type_hash"); h != c.metadata.end()) t.type_hash = h->second;
      by_name.try_emplace(t.name, std::move(t));
    }
  }
  std::vector<TopicInfo> out;
  for (auto& [n, t] : by_name) out.push_back(std::move(t));
  return out;
}

void Reader::for_each_message(const std::function<bool(const mcap::Message&, const mcap::Channel&)>& f) {
  bool go_on = true;
  for (const auto& file : files_) {
    file->for_each_message([&](const mcap::Message& m, const mcap::Channel& c) { return go_on = f(m, c); });
    if (!go_on) return;
  }
}

namespace {
std::string stamp_text(std::uint64_t ns) {
  const std::time_t s = static_cast<std::time_t>(ns / 1000000000ull);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%b %e %Y %H:%M:%S", &tm);
  char out[128];
  std::snprintf(out, sizeof out, "%s.%09llu (%llu.%09llu)", buf, static_cast<unsigned long long>(ns % 1000000000ull),
                static_cast<unsigned long long>(ns / 1000000000ull),
                static_cast<unsigned long long>(ns % 1000000000ull));
  return out;
}
std::string size_text(std::uint64_t b) {
  char out[32];
  if (b >= (1ull << 30))
    std::snprintf(out, sizeof out, "%.1f GiB", static_cast<double>(b) / (1ull << 30));
  else if (b >= (1ull << 20))
    std::snprintf(out, sizeof out, "%.1f MiB", static_cast<double>(b) / (1ull << 20));
  else if (b >= 1024)
    std::snprintf(out, sizeof out, "%.1f KiB", static_cast<double>(b) / 1024);
  else
    std::snprintf(out, sizeof out, "%llu B", static_cast<unsigned long long>(b));
  return out;
}
}  // namespace

std::string Reader::info() const {
  std::uint64_t size = 0, count = 0, start = ~0ull, end = 0;
  std::set<std::string> compressions;
  std::map<std::string, std::pair<std::string, std::uint64_t>> topics;  // name → type, count
  std::vector<std::string> names, warnings;
  bool closed = true;
  for (const auto& f : files_) {
    const auto& s = f->summary();
    names.push_back(fs::path(f->path()).filename().string());
    size += s.file_size;
    count += s.statistics.message_count;
    if (s.statistics.message_count > 0) {
      start = std::min(start, s.statistics.message_start_time);
      end = std::max(end, s.statistics.message_end_time);
    }
    for (const auto& c : s.compressions) compressions.insert(c.empty() ? "none" : c);
    closed = closed && s.closed;
    for (const auto& w : s.warnings) warnings.push_back(names.back() + ": " + w);
    for (const auto& [id, c] : s.channels) {
      auto& t = topics[c.topic];
      if (const auto sc = s.schemas.find(c.schema_id); sc != s.schemas.end()) t.first = sc->second.name;
      if (const auto n = s.statistics.channel_message_counts.find(id); n != s.statistics.channel_message_counts.end())
        t.second += n->second;
    }
  }
  if (count == 0) start = end = 0;
  std::ostringstream o;
  o << "Files:             ";
  for (std::size_t i = 0; i < names.size(); ++i) o << (i ? "\n                   " : "") << names[i];
  char dur[64];
  std::snprintf(dur, sizeof dur, "%.9fs", static_cast<double>(end - start) * 1e-9);
  o << "\nBag size:          " << size_text(size) << "\nStorage id:        mcap\nDuration:          " << dur
    << "\nStart:             " << stamp_text(start) << "\nEnd:               " << stamp_text(end)
    << "\nMessages:          " << count << "\nTopic information: ";
  bool first = true;
  for (const auto& [name, t] : topics) {
    o << (first ? "" : "\n                   ") << "Topic: " << name << " | Type: " << t.first
      << " | Count: " << t.second << " | Serialization Format: cdr";
    first = false;
  }
  std::string comp;
  for (const auto& c : compressions) comp += (comp.empty() ? "" : ", ") + c;
  o << "\nCompression:       " << (comp.empty() ? "no chunks" : comp + " (MCAP chunks)");
  o << "\nClosed:            " << (closed ? "yes" : "NO (the recorder did not finish; every complete chunk was read)");
  if (!has_metadata_ && fs::is_directory(path_)) o << "\nNote:              no metadata.yaml (ros2 bag info needs one)";
  for (const auto& w : warnings) o << "\nWarning:           " << w;
  o << "\n";
  return o.str();
}

}  // namespace alphanav::bag
