// run_recorder: watches a run and writes, at shutdown, `run_report.json` and
// `run.png` into output_dir (created if missing; `alphanav run --output DIR`
// sets it). A report that cannot be written fails the shutdown, so the run
// exits non-zero. The report: reached (from navigator/result), duration,
// distance driven (ground truth), plan requests by reason with planning time
// total and max and every request's stats (planner/stats), the costmap
// builder's update time (costmap/stats), this process' CPU time and peak RSS,
// and the map accuracy: the costmap's lethal cells against the true world's
// obstacles (walls and dropped boxes, from sim/world) inside the area the
// camera saw along the true trajectory. The picture (run_picture.hpp, OpenCV):
// the true world, the costmap as seen, every planned path, the driven
// trajectory, start, goal, the dropped obstacles and the replans, with a
// title, the summary, a legend and a scale bar.
#include <alphanav_msgs/msg/CostmapStats.h>
#include <alphanav_msgs/msg/NavigationResult.h>
#include <alphanav_msgs/msg/PlannerStats.h>
#include <nav_msgs/msg/OccupancyGrid.h>
#include <nav_msgs/msg/Odometry.h>
#include <nav_msgs/msg/Path.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>

#include "alphanav/json/json_writer.hpp"
#include "alphanav/map_io/map_io.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/ros_conversions/planner_stats.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/sim_world/map_accuracy.hpp"
#include "run_picture.hpp"

namespace alphanav::components {

namespace {

struct RunRecorderParams {
  std::string world_yaml;  ///< the true world, map_server .yaml (required)
  std::string output_dir = ".";
  double camera_hfov = 1.52;  ///< [rad] D435 depth: 87 deg
  double camera_range = 3.0;  ///< [m] the costmap's obstacle_layer.max_range
};

RunRecorderParams declare_run_recorder_params(const runtime::ParameterScope& p) {
  using runtime::describe;
  RunRecorderParams out;
  out.world_yaml = p.declare("world_yaml", out.world_yaml, describe("the true world (map_server .yaml)").input_file());
  out.output_dir =
      p.declare("output_dir", out.output_dir,
                describe("where run_report.json and run.png go (created if missing; alphanav run --output)"));
  out.camera_hfov = p.declare("camera_hfov", out.camera_hfov,
                              describe("[rad] horizontal field of view (D435 depth: 87 deg)").range(0.1, 6.28));
  out.camera_range =
      p.declare("camera_range", out.camera_range,
                describe("[m] range that counts as observed (the costmap's max_range)").range(0.1, 50.0));
  if (out.world_yaml.empty()) throw p.invalid("world_yaml", "is required");
  if (out.output_dir.empty()) throw p.invalid("output_dir", "is empty");
  return out;
}

}  // namespace

class RunRecorder : public runtime::Node {
 public:
  explicit RunRecorder(runtime::NodeOptions options) : Node(std::move(options)) {
    const RunRecorderParams params = declare_run_recorder_params(parameters().scope());
    output_dir_ = params.output_dir;
    world_yaml_ = params.world_yaml;
    camera_hfov_ = params.camera_hfov;
    camera_range_ = params.camera_range;
    // Now, not at shutdown: a run whose report could not be written is a run lost.
    if (const auto problem = prepare_output_dir(output_dir_))
      throw runtime::ConfigError("node " + fqn() + ": output_dir '" + output_dir_ + "': " + *problem);
    try {
      truth_ = map_io::to_costmap(map_io::load_occupancy_map(params.world_yaml));
    } catch (const map_io::MapFileError& e) {
      throw runtime::ConfigError("node " + fqn() + ": parameter 'world_yaml': " + e.what());
    }
    static_truth_ = truth_;
    start_ = ros_conversions::to_seconds(ros_conversions::now());
    costmap_sub_ = create_subscription<nav_msgs::msg::OccupancyGrid>("costmap", runtime::QoS::latched(),
                                                                     [this](const nav_msgs::msg::OccupancyGrid& g) {
                                                                       std::lock_guard<std::mutex> lock(m_);
                                                                       costmap_ = g;
                                                                     });
    path_sub_ = create_subscription<nav_msgs::msg::Path>("plan", runtime::QoS::default_profile(),
                                                         [this](const nav_msgs::msg::Path& p) {
                                                           std::lock_guard<std::mutex> lock(m_);
                                                           if (!p.poses().empty()) paths_.push_back(p);
                                                         });
    truth_sub_ = create_subscription<nav_msgs::msg::Odometry>(
        "sim/ground_truth", runtime::QoS::default_profile(), [this](const nav_msgs::msg::Odometry& o) {
          std::lock_guard<std::mutex> lock(m_);
          const double x = o.pose().pose().position().x(), y = o.pose().pose().position().y();
          const double yaw = ros_conversions::yaw_from_quaternion(o.pose().pose().orientation());
          if (!track_.empty()) distance_ += std::hypot(x - track_.back().x, y - track_.back().y);
          track_.push_back({x, y, yaw});
        });
    world_sub_ = create_subscription<nav_msgs::msg::OccupancyGrid>("sim/world", runtime::QoS::latched(),
                                                                   [this](const nav_msgs::msg::OccupancyGrid& g) {
                                                                     std::lock_guard<std::mutex> lock(m_);
                                                                     truth_ = ros_conversions::to_costmap(g);
                                                                   });
    stats_sub_ = create_subscription<alphanav_msgs::msg::PlannerStats>(
        "planner/stats", runtime::QoS::default_profile().keep_last(100),
        [this](const alphanav_msgs::msg::PlannerStats& s) {
          std::lock_guard<std::mutex> lock(m_);
          plans_.push_back(s);
        });
    costmap_stats_sub_ = create_subscription<alphanav_msgs::msg::CostmapStats>(
        "costmap/stats", runtime::QoS::default_profile(), [this](const alphanav_msgs::msg::CostmapStats& s) {
          std::lock_guard<std::mutex> lock(m_);
          costmap_stats_ = s;
        });
    result_sub_ = create_subscription<alphanav_msgs::msg::NavigationResult>(
        "navigator/result", runtime::QoS::latched(), [this](const alphanav_msgs::msg::NavigationResult& r) {
          std::lock_guard<std::mutex> lock(m_);
          result_ = r;
          cv_.notify_all();
        });
  }

  void on_shutdown() override {
    std::unique_lock<std::mutex> lock(m_);
    // The navigator publishes its result just before it asks for the shutdown:
    // give the message a moment to arrive (a run stopped by a signal has none).
    cv_.wait_for(lock, std::chrono::milliseconds(500), [&] { return result_.has_value(); });
    // A failure propagates: the container logs it and the run exits non-zero.
    try {
      write_report();
      write_image();
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("cannot write the run report: ") + e.what());
    }
    logger().info("wrote " + report_path() + " and " + image_path());
  }

 private:
  std::string report_path() const { return output_dir_ + "/run_report.json"; }
  std::string image_path() const { return output_dir_ + "/run.png"; }

  /// Creates `dir` (and its parents) if missing; why it is not a writable folder, or nothing.
  static std::optional<std::string> prepare_output_dir(const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return "cannot create it: " + ec.message();
    if (!std::filesystem::is_directory(dir, ec)) return std::string("is not a folder");
    if (::access(dir.c_str(), W_OK | X_OK) != 0) return std::string("cannot write into it: ") + std::strerror(errno);
    return std::nullopt;
  }

  // [s] the navigator's time to its goal, else (a run stopped by a signal) since this node started.
  double duration_s() const {
    return result_ ? result_->duration_s() : ros_conversions::to_seconds(ros_conversions::now()) - start_;
  }

  sim_world::MapAccuracy accuracy() const {
    if (!costmap_) return {};
    const auto seen = ros_conversions::to_costmap(*costmap_, ros_conversions::OccupancyEncoding::kNav2Costmap);
    std::vector<sim_world::ViewPose> poses;
    for (const auto& p : track_)
      if (poses.empty() || std::hypot(p.x - poses.back().x, p.y - poses.back().y) > 0.05 ||
          std::abs(std::remainder(p.yaw - poses.back().yaw, 2 * M_PI)) > 0.1)
        poses.push_back(p);
    return sim_world::map_accuracy(truth_, seen, sim_world::observed_cells(truth_, poses, camera_hfov_, camera_range_));
  }

  void write_report() const {
    const auto acc = accuracy();
    namespace codes = ros_conversions::stats_codes;
    // Counted by code; the report names each by its text, as the wire does.
    std::map<std::string, std::size_t> count;
    for (const auto code : {codes::REASON_INITIAL, codes::REASON_REPLAN, codes::REASON_REUSE, codes::REASON_DEVIATION,
                            codes::REASON_ERROR})
      count[ros_conversions::reason_text(code)] = 0;
    std::map<std::string, std::pair<double, double>> time_by_reason;  // total, max [us]
    double total = 0, max = 0;
    std::size_t no_search = 0;
    for (const auto& s : plans_) {
      const std::string reason = ros_conversions::reason_text(s.reason_code());
      ++count[reason];
      // A repair that expanded nothing: D* Lite proved the change irrelevant to the path.
      no_search += s.reason_code() == codes::REASON_REPLAN && s.expanded() == 0;
      const double us = ros_conversions::planning_us(s);
      total += us;
      max = std::max(max, us);
      auto& t = time_by_reason[reason];
      t.first += us;
      t.second = std::max(t.second, us);
    }
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    const double cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                         static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-6;
    // Recreated if it went away during the run.
    if (const auto problem = prepare_output_dir(output_dir_)) throw std::runtime_error(output_dir_ + ": " + *problem);
    std::ofstream out(report_path());
    if (!out) throw std::runtime_error("cannot open " + report_path() + ": " + std::strerror(errno));
    json::JsonWriter j(out);
    j.begin_object();
    j.field("reached", result_ && result_->reached());
    j.key("outcome");
    if (result_)
      j.value(result_->outcome());
    else
      j.null();
    j.field("duration_s", duration_s());
    j.field("distance_m", distance_);
    j.key("remaining_m");
    if (result_)
      j.value(result_->remaining_m());
    else
      j.null();
    j.key("requests").begin_object();
    for (const auto& [reason, n] : count) j.field(reason, n);
    j.end_object();
    j.field("replans_without_search", no_search);
    if (result_) j.field("navigator_failed_requests", static_cast<std::size_t>(result_->plans_error()));
    j.field("planning_ms_total", total / 1000);
    j.field("planning_ms_max", max / 1000);
    j.key("planning_ms_by_reason").begin_object();
    for (const auto& [reason, t] : time_by_reason) {
      j.key(reason).begin_object();
      j.field("total", t.first / 1000).field("max", t.second / 1000);
      j.end_object();
    }
    j.end_object();
    j.key("costmap").begin_object();
    if (costmap_stats_) {
      j.field("frames_used", static_cast<std::size_t>(costmap_stats_->frames_used()));
      j.field("frames_dropped", static_cast<std::size_t>(costmap_stats_->frames_dropped()));
      j.field("update_ms_mean", costmap_stats_->update_ms_mean());
      j.field("update_ms_max", costmap_stats_->update_ms_max());
    }
    j.end_object();
    j.field("cpu_s", cpu_s);
    j.field("peak_rss_mb", static_cast<double>(ru.ru_maxrss) / 1024.0);  // ru_maxrss is in KiB on Linux
    j.key("map_accuracy").begin_object();
    j.field("precision", acc.precision).field("recall", acc.recall);
    j.field("observed_cells", acc.observed).field("true_obstacle_cells", acc.true_obstacles);
    j.field("lethal_cells", acc.lethal);
    j.end_object();
    j.field("plans_published", paths_.size());
    j.key("plans").begin_array();
    for (const auto& s : plans_) {
      j.begin_object();
      j.field("t", ros_conversions::to_seconds(s.header().stamp()) - start_);
      j.field("request_id", static_cast<std::size_t>(s.request_id()));
      j.field("reason", ros_conversions::reason_text(s.reason_code()))
          .field("algorithm", ros_conversions::algorithm_text(s.algorithm_code()));
      if (s.repair_code() != codes::REPAIR_NONE) j.field("repair", ros_conversions::repair_text(s.repair_code()));
      j.field("changed_cells", static_cast<std::size_t>(s.changed_cells()));
      j.field("compared_cells", static_cast<std::size_t>(s.compared_cells()));
      j.field("expanded", static_cast<std::size_t>(s.expanded()));
      j.field("updated", static_cast<std::size_t>(s.updated()));
      j.field("diff_us", s.diff_us()).field("update_us", s.update_us());
      j.field("search_us", s.search_us()).field("extract_us", s.extract_us());
      j.field("total_us", ros_conversions::planning_us(s));
      j.field("path_cost", s.path_cost()).field("path_length_m", s.path_length());
      if (s.error_code() != codes::ERROR_NONE) {
        j.field("error", s.error_message());
        j.field("error_code", static_cast<std::size_t>(s.error_code()));
      }
      j.end_object();
    }
    j.end_array();
    j.end_object();
    out << "\n";
    out.close();
    if (!out) throw std::runtime_error("cannot write " + report_path() + ": the write failed");
    summary(count, no_search, total, max, acc);
  }

  void summary(const std::map<std::string, std::size_t>& count, std::size_t no_search, double total_us, double max_us,
               const sim_world::MapAccuracy& acc) const {
    std::string reasons;
    for (const auto& [r, n] : count) reasons += (reasons.empty() ? "" : ", ") + r + " " + std::to_string(n);
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "run summary: reached %s, %.1f s, %.2f m driven; plan requests: %s (%zu replans needed no "
                  "search); planning %.2f ms total, %.2f ms max; costmap update %.2f ms mean, %.2f ms max; map "
                  "precision %.3f, recall %.3f",
                  result_ && result_->reached() ? "yes" : "no", duration_s(), distance_, reasons.c_str(), no_search,
                  total_us / 1000, max_us / 1000, costmap_stats_ ? costmap_stats_->update_ms_mean() : 0.0,
                  costmap_stats_ ? costmap_stats_->update_ms_max() : 0.0, acc.precision, acc.recall);
    logger().info(buf);
  }

  // run_picture.hpp draws it; this gathers what it shows.
  void write_image() const {
    run_picture::RunPicture pic;
    pic.world = truth_;
    pic.static_world = static_truth_;
    if (costmap_) {
      const auto c = ros_conversions::to_costmap(*costmap_, ros_conversions::OccupancyEncoding::kNav2Costmap);
      for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x)
          if (c.at({x, y}) == planner_core::cost::kLethal) {
            double wx, wy;
            c.cell_to_world({x, y}, wx, wy);
            pic.lethal_seen.push_back({wx, wy});
          }
    }
    std::map<std::pair<std::int32_t, std::uint32_t>, const nav_msgs::msg::Path*> by_stamp;
    for (const auto& p : paths_) {
      std::vector<run_picture::Point> pts;
      for (const auto& q : p.poses()) pts.push_back({q.pose().position().x(), q.pose().position().y()});
      pic.plans.push_back(std::move(pts));
      by_stamp[{p.header().stamp().sec(), p.header().stamp().nanosec()}] = &p;
    }
    for (const auto& t : track_) pic.track.push_back({t.x, t.y});
    // A replan's path carries the stats' stamp; its first pose is where the robot was.
    namespace codes = ros_conversions::stats_codes;
    std::map<std::string, std::size_t> count;
    double total_us = 0;
    for (const auto& s : plans_) {
      ++count[ros_conversions::reason_text(s.reason_code())];
      total_us += ros_conversions::planning_us(s);
      if (s.reason_code() != codes::REASON_REPLAN) continue;
      const auto it = by_stamp.find({s.header().stamp().sec(), s.header().stamp().nanosec()});
      if (it != by_stamp.end() && !it->second->poses().empty())
        pic.replans.push_back(
            {it->second->poses().front().pose().position().x(), it->second->poses().front().pose().position().y()});
    }
    const auto acc = accuracy();
    char line[256];
    pic.title = "alphanav run: " + std::filesystem::path(world_yaml_).stem().string();
    std::snprintf(line, sizeof line, "goal %s in %.1f s, %.2f m driven; map precision %.2f, recall %.2f",
                  result_ && result_->reached() ? "reached" : "NOT reached", duration_s(), distance_, acc.precision,
                  acc.recall);
    pic.summary.push_back(line);
    std::string reasons;
    for (const auto& [r, n] : count)
      if (n > 0) reasons += (reasons.empty() ? "" : ", ") + std::to_string(n) + " " + r;
    std::snprintf(line, sizeof line, "%zu plan requests (%s), planning %.1f ms in all", plans_.size(), reasons.c_str(),
                  total_us / 1000);
    pic.summary.push_back(line);
    pic.summary.push_back(std::to_string(pic.replans.size()) + " replans marked");
    if (costmap_stats_) {
      std::snprintf(line, sizeof line, "costmap update %.2f ms mean", costmap_stats_->update_ms_mean());
      pic.summary.push_back(line);
    }
    run_picture::write_run_picture(pic, image_path());
  }

  planner_core::Costmap truth_, static_truth_;
  std::string output_dir_, world_yaml_;
  double camera_hfov_ = 1.52, camera_range_ = 3.0;
  double start_ = 0, distance_ = 0;
  mutable std::mutex m_;
  std::condition_variable cv_;
  std::optional<nav_msgs::msg::OccupancyGrid> costmap_;
  std::vector<nav_msgs::msg::Path> paths_;
  std::vector<sim_world::ViewPose> track_;  // ground truth
  std::vector<alphanav_msgs::msg::PlannerStats> plans_;
  std::optional<alphanav_msgs::msg::CostmapStats> costmap_stats_;
  std::optional<alphanav_msgs::msg::NavigationResult> result_;
  std::shared_ptr<runtime::Subscription<nav_msgs::msg::OccupancyGrid>> costmap_sub_, world_sub_;
  std::shared_ptr<runtime::Subscription<nav_msgs::msg::Path>> path_sub_;
  std::shared_ptr<runtime::Subscription<nav_msgs::msg::Odometry>> truth_sub_;
  std::shared_ptr<runtime::Subscription<alphanav_msgs::msg::PlannerStats>> stats_sub_;
  std::shared_ptr<runtime::Subscription<alphanav_msgs::msg::CostmapStats>> costmap_stats_sub_;
  std::shared_ptr<runtime::Subscription<alphanav_msgs::msg::NavigationResult>> result_sub_;
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::RunRecorder, "run_recorder")
