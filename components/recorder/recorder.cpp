// recorder: `ros2 bag record` as a component — the topics of the DDS graph
// (all, or those named) into a bag folder in rosbag2's MCAP layout
// (alphanav/bag/bag.hpp), so a launch file records its own run (the sim demo
// does, into its --output folder) and `alphanav record` is this alone.
//
// Each message is recorded as its CDR arrived (a serialized reader in a
// participant of the recorder's own: no decode, no re-encode), log time =
// receive time, publish time = the DDS source timestamp. Topics that appear
// later are picked up (graph_update_period). Chunks are written as they fill
// (crash-safe up to the last chunk); the bag is closed when the node is
// destroyed (SIGINT/SIGTERM end the run that way) or after `duration`.
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "alphanav/bag/bag.hpp"
#include "alphanav/msgs/type_hash.hpp"
#include "alphanav/msgs/type_schema.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/ros_distro.hpp"

namespace alphanav::components {
namespace {

struct RecorderParams {
  std::string output_dir = ".";     ///< the bag folder goes in here (created if missing)
  std::string bag_name;             ///< "": rosbag2's rosbag2_YYYY_MM_DD-HH_MM_SS
  std::vector<std::string> topics;  ///< to record (absolute names) …
  bool all_topics = false;          ///< … or every topic
  bool include_hidden = false;      ///< with all_topics: also /_… ones
  std::string compression = "zstd";
  std::int64_t chunk_size = 1 << 20;  ///< [bytes]
  double graph_update_period = 0.5;   ///< [s] wall: how often new topics are looked for
  double duration = 0.0;              ///< [s] node time: record this long, then end the run (0: until it ends)
};

RecorderParams declare_recorder_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  RecorderParams out;
  out.output_dir = p.declare("output_dir", out.output_dir, describe("folder the bag folder goes in"));
  out.bag_name = p.declare("bag_name", out.bag_name, describe("bag folder name (\"\": rosbag2_YYYY_MM_DD-HH_MM_SS)"));
  out.topics = p.declare("topics", out.topics, describe("topics to record (absolute names)"));
  out.all_topics = p.declare("all_topics", out.all_topics, describe("record every topic of the graph"));
  out.include_hidden = p.declare("include_hidden", out.include_hidden, describe("with all_topics: /_... topics too"));
  out.compression = p.declare<std::string>("compression", out.compression,
                                           describe("MCAP chunk compression").choices({"none", "zstd", "lz4"}));
  out.chunk_size = p.declare("chunk_size", out.chunk_size, describe("[bytes] per chunk").range(4096, 1 << 30));
  out.graph_update_period = p.declare("graph_update_period", out.graph_update_period,
                                      describe("[s] wall: how often new topics are looked for").range(0.01, 60.0));
  out.duration = p.declare("duration", out.duration,
                           describe("[s] record this long, then end the run (0: until it ends)").range(0.0, 1e7));
  if (out.topics.empty() && !out.all_topics)
    throw p.invalid("topics", "name the topics to record, or set all_topics: true");
  for (const auto& t : out.topics)
    if (t.empty() || t[0] != '/') throw p.invalid("topics", "'" + t + "' is not an absolute topic name");
  return out;
}

std::string default_bag_name() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "rosbag2_%Y_%m_%d-%H_%M_%S", &tm);
  return buf;
}

mcap::Compression compression_of(const std::string& name) {
  return name == "none" ? mcap::Compression::kNone : name == "lz4" ? mcap::Compression::kLz4 : mcap::Compression::kZstd;
}

}  // namespace

class Recorder : public runtime::Node {
 public:
  explicit Recorder(runtime::NodeOptions options)
      : Node(runtime::with_own_context(std::move(options))), params_(declare_recorder_params(parameters().scope())) {
    const std::string folder =
        (std::filesystem::path(params_.output_dir) / (params_.bag_name.empty() ? default_bag_name() : params_.bag_name))
            .string();
    try {
      bag::WriterOptions o;
      o.compression = compression_of(params_.compression);
      o.chunk_size = static_cast<std::size_t>(params_.chunk_size);
      o.ros_distro = runtime::ros_distro().name;
      writer_ = std::make_unique<bag::Writer>(folder, o);
    } catch (const std::exception& e) {
      throw parameters().invalid(params_.bag_name.empty() ? "output_dir" : "bag_name", e.what());
    }
    wanted_.insert(params_.topics.begin(), params_.topics.end());
    logger().info("recording " +
                  (params_.all_topics ? std::string("every topic") : std::to_string(wanted_.size()) + " topic(s)") +
                  " into " + folder + " (" + params_.compression + " chunks)");
    graph_timer_ = create_wall_timer(std::chrono::duration<double>(params_.graph_update_period), [this] { refresh(); });
    if (params_.duration > 0)
      end_timer_ = create_timer(std::chrono::duration<double>(params_.duration), [this] {
        end_timer_->cancel();
        runtime::request_shutdown("recorder: recorded " + std::to_string(params_.duration) + " s");
      });
  }

  // The bag is closed once nothing can write to it any more.
  ~Recorder() override {
    stop();
    try {
      const auto st = writer_->statistics();
      writer_->close();
      logger().info("bag " + writer_->folder() + " closed: " + std::to_string(st.message_count) + " messages on " +
                    std::to_string(channels_.size()) + " topics");
    } catch (const std::exception& e) {
      logger().error("bag " + writer_->folder() + " not closed properly: " + e.what());
    }
  }

 private:
  struct Topic {
    std::uint16_t channel;
    std::shared_ptr<runtime::SerializedSubscription> reader;
  };

  void refresh() {
    const auto& graph = context().topic_graph();
    if (graph.version() == graph_version_) return;
    const auto snap = graph.snapshot();
    graph_version_ = snap.version;
    for (const auto& [name, offer] : runtime::topic_offers(snap, params_.include_hidden || !params_.all_topics)) {
      if (channels_.count(name) != 0 || (!params_.all_topics && wanted_.count(name) == 0)) continue;
      if (!offer.types_agree) {
        warn_once(name, name + " has writers of several types; not recorded");
        continue;
      }
      bag::TopicInfo t;
      t.name = name;
      t.type = offer.ros_type;
      const char* schema = msgs::type_schema(offer.ros_type);
      if (schema == nullptr)
        warn_once(name, name + ": type " + offer.ros_type + " is not in our IDL: recorded without a schema");
      t.schema = schema != nullptr ? schema : "";
      if (const char* hash = msgs::type_hash(offer.ros_type)) t.type_hash = hash;
      for (std::size_t i = 0; i < offer.reliable.size(); ++i)
        t.qos.push_back({offer.reliable[i], offer.transient_local[i]});
      try {
        const std::uint16_t channel = writer_->add_topic(t);
        auto reader = create_serialized_subscription(
            name, offer.dds_type, runtime::QoS::matching(offer.all_reliable(), offer.all_transient_local()),
            [this, channel, name](const runtime::SerializedMessage& m, const runtime::MessageInfo& info,
                                  std::int64_t ns) {
              try {
                writer_->write(channel, static_cast<std::uint64_t>(ns),
                               static_cast<std::uint64_t>(info.source_ns > 0 ? info.source_ns : ns), m.data.data(),
                               m.data.size());
              } catch (const std::exception& e) {  // a full disk: say so, keep the run going
                write_errors_.log(logger(), runtime::LogLevel::Error, name, "not recorded: " + std::string(e.what()));
              }
            });
        channels_[name] = {channel, std::move(reader)};
        logger().info("recording " + name + " (" + offer.ros_type + ")");
      } catch (const std::exception& e) {
        logger().error("cannot record " + name + ": " + e.what());
      }
    }
  }

  void warn_once(const std::string& key, const std::string& text) {
    if (warned_.insert(key).second) logger().warn(text);
  }

  RecorderParams params_;
  std::unique_ptr<bag::Writer> writer_;
  std::set<std::string> wanted_, warned_;
  std::map<std::string, Topic> channels_;
  std::uint64_t graph_version_ = ~std::uint64_t{0};
  std::unique_ptr<runtime::Timer> graph_timer_, end_timer_;
  runtime::ThrottledLog write_errors_{std::chrono::seconds(10)};
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::Recorder, "recorder")
