// player: `ros2 bag play` as a component — every message of a bag (ours or
// rosbag2's MCAP) on its topic, with the QoS it was recorded with, at the
// recorded timing scaled by `rate`, and /clock in bag time when asked (nodes
// with use_sim_time follow it). `alphanav play` is this alone;
// params/replay_costmap.yaml feeds the costmap and the planner with it.
//
// The playing runs on the node's worker (the runtime starts and stops it);
// a type our IDL has is checked as it is published (bytes that are not one
// are dropped with a warning), a type we do not have is published as the
// bytes it is, and a topic without a type name is skipped with one message.
#include <rosgraph_msgs/msg/Clock.h>

#include <map>
#include <memory>
#include <set>

#include "alphanav/bag/bag.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/names.hpp"

namespace alphanav::components {
namespace {

struct PlayerParams {
  std::string bag;                  ///< a bag folder or an .mcap
  double rate = 1.0;                ///< bag time ÷ node time
  double start_offset = 0.0;        ///< [s] of bag time skipped from its start
  bool loop = false;                ///< play again from the start when done
  std::vector<std::string> topics;  ///< to play ([]: all)
  std::vector<std::string> remap;   ///< "from:=to" per topic
  bool clock = false;               ///< publish /clock in bag time
  double clock_frequency = 40.0;    ///< [Hz] of /clock (rosbag2's default)
  bool exit_when_done = true;       ///< end the run when the bag has been played
};

PlayerParams declare_player_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  PlayerParams out;
  out.bag = p.declare("bag", out.bag, describe("the bag: a folder with metadata.yaml, or an .mcap file"));
  if (out.bag.empty()) throw p.invalid("bag", "name the bag to play");
  out.rate = p.declare("rate", out.rate, describe("bag time / node time").range(0.01, 100.0));
  out.start_offset = p.declare("start_offset", out.start_offset, describe("[s] of the bag skipped").range(0.0, 1e9));
  out.loop = p.declare("loop", out.loop, describe("play again from the start when done"));
  out.topics = p.declare("topics", out.topics, describe("topics to play (empty: all)"));
  out.remap = p.declare("remap", out.remap, describe("from:=to, per topic"));
  out.clock = p.declare("clock", out.clock, describe("publish /clock in bag time"));
  out.clock_frequency =
      p.declare("clock_frequency", out.clock_frequency, describe("[Hz] of /clock").range(1.0, 1000.0));
  out.exit_when_done = p.declare("exit_when_done", out.exit_when_done, describe("end the run once the bag is played"));
  for (const auto& r : out.remap)
    if (r.find(":=") == std::string::npos || r.find(":=") == 0) throw p.invalid("remap", "'" + r + "' is not from:=to");
  return out;
}

}  // namespace

class Player : public runtime::Node {
 public:
  explicit Player(runtime::NodeOptions options)
      : Node(std::move(options)), params_(declare_player_params(parameters().scope())) {
    try {
      reader_ = std::make_unique<bag::Reader>(params_.bag);
    } catch (const std::exception& e) {
      throw parameters().invalid("bag", e.what());
    }
    std::map<std::string, std::string> remap;
    for (const auto& r : params_.remap) remap[r.substr(0, r.find(":="))] = r.substr(r.find(":=") + 2);
    const std::set<std::string> wanted(params_.topics.begin(), params_.topics.end());
    for (const auto& t : reader_->topics()) {
      if (!wanted.empty() && wanted.count(t.name) == 0) continue;
      if (t.type.empty()) {
        logger().warn(t.name + ": the bag has no type for it; not played");
        continue;
      }
      bool reliable = true, transient_local = !t.qos.empty();
      for (const auto& q : t.qos) {
        reliable = reliable && q.reliable;
        transient_local = transient_local && q.transient_local;
      }
      const std::string to = remap.count(t.name) ? remap[t.name] : t.name;
      publishers_[t.name] = create_serialized_publisher(to, runtime::dds_type_name(t.type),
                                                        runtime::QoS::matching(reliable, transient_local));
    }
    if (publishers_.empty()) throw parameters().invalid("topics", "none of the bag's topics is to be played");
    if (params_.clock) clock_pub_ = create_publisher<rosgraph_msgs::msg::Clock>("/clock", runtime::QoS::clock());
    logger().info("playing " + params_.bag + ": " + std::to_string(publishers_.size()) + " topic(s) at rate " +
                  std::to_string(params_.rate) + (params_.clock ? ", /clock in bag time" : ""));
    create_worker("player", [this](runtime::StopToken& stop) {
      try {
        play(stop);
      } catch (const mcap::McapError& e) {  // a damaged bag: said plainly, and the run ends as failed
        logger().error("cannot play on: " + std::string(e.what()));
        runtime::request_shutdown("player: the bag is damaged", 1);
      }
    });
  }

  ~Player() override { stop(); }

 private:
  void play(runtime::StopToken& stop) {
    std::uint64_t start = 0;
    for (const auto& f : reader_->files())
      if (f->summary().statistics.message_count > 0)
        start = start == 0 ? f->summary().statistics.message_start_time
                           : std::min(start, f->summary().statistics.message_start_time);
    const auto offset_ns = static_cast<std::uint64_t>(params_.start_offset * 1e9);
    do {
      const runtime::Time t0 = now();
      std::uint64_t played = 0;
      runtime::Time next_clock = t0;
      reader_->for_each_message([&](const mcap::Message& m, const mcap::Channel& c) {
        if (stop.stop_requested()) return false;
        if (m.log_time < start + offset_ns) return true;
        const auto pub = publishers_.find(c.topic);
        if (pub == publishers_.end()) return true;
        // When this message is due in node time: its bag time after the offset, over the rate.
        const double bag_s = static_cast<double>(m.log_time - start - offset_ns) * 1e-9;
        const runtime::Time due = t0 + std::chrono::duration<double>(bag_s / params_.rate);
        while (clock_pub_ && next_clock < due) {
          if (!stop.sleep_until(next_clock)) return false;
          publish_clock(
              start + offset_ns +
              static_cast<std::uint64_t>(std::chrono::duration<double>(next_clock - t0).count() * params_.rate * 1e9));
          next_clock = next_clock + std::chrono::duration<double>(1.0 / params_.clock_frequency);
        }
        if (!stop.sleep_until(due)) return false;
        runtime::SerializedMessage bytes;
        bytes.data = m.data;
        if (!pub->second->publish(bytes))
          bad_.log(logger(), runtime::LogLevel::Warn, c.topic, c.topic + ": a message is not its type; not played");
        ++played;
        return true;
      });
      if (stop.stop_requested()) return;
      logger().info("played " + std::to_string(played) + " messages");
    } while (params_.loop);
    if (params_.exit_when_done) runtime::request_shutdown("player: the bag has been played");
  }

  void publish_clock(std::uint64_t bag_ns) {
    rosgraph_msgs::msg::Clock c;
    c.clock().sec(static_cast<std::int32_t>(bag_ns / 1000000000ull));
    c.clock().nanosec(static_cast<std::uint32_t>(bag_ns % 1000000000ull));
    clock_pub_->publish(c);
  }

  PlayerParams params_;
  std::unique_ptr<bag::Reader> reader_;
  std::map<std::string, std::shared_ptr<runtime::SerializedPublisher>> publishers_;
  std::shared_ptr<runtime::Publisher<rosgraph_msgs::msg::Clock>> clock_pub_;
  runtime::ThrottledLog bad_{std::chrono::seconds(10)};
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::Player, "player")
