// run_recorder: watches a run and writes, at shutdown, `run_report.json`
// (plan requests by reason with planning times, the costmap against the true
// world — walls and dropped boxes, from the simulator's `sim/world` — and the
// driven distance) and `run.png` (the true world, the
// costmap as seen, every planned path, the driven trajectory).
#include <alphanav_msgs/msg/PlannerStats.h>
#include <nav_msgs/msg/OccupancyGrid.h>
#include <nav_msgs/msg/Odometry.h>
#include <nav_msgs/msg/Path.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>

#include "alphanav/map_io/map_io.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/errors.hpp"

namespace alphanav::components {

class RunRecorder : public runtime::Node {
 public:
  explicit RunRecorder(runtime::NodeOptions options) : Node(std::move(options)) {
    const auto world = declare_parameter<std::string>("world_yaml", "", {"the true world (map_server .yaml)"});
    output_dir_ = declare_parameter<std::string>("output_dir", ".", {"where run_report.json and run.png go"});
    if (world.empty()) throw runtime::ParameterError("node " + fqn() + ": parameter 'world_yaml' is required");
    try {
      truth_ = map_io::to_costmap(map_io::load_occupancy_map(world));
    } catch (const map_io::MapFileError& e) {
      throw runtime::ConfigError("node " + fqn() + ": parameter 'world_yaml': " + e.what());
    }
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
          if (!track_.empty()) distance_ += std::hypot(x - track_.back().first, y - track_.back().second);
          track_.emplace_back(x, y);
        });
    world_sub_ = create_subscription<nav_msgs::msg::OccupancyGrid>("sim/world", runtime::QoS::latched(),
                                                                   [this](const nav_msgs::msg::OccupancyGrid& g) {
                                                                     std::lock_guard<std::mutex> lock(m_);
                                                                     truth_ = ros_conversions::to_costmap(g);
                                                                   });
    stats_sub_ = create_subscription<alphanav_msgs::msg::PlannerStats>(
        "planner/stats", runtime::QoS::default_profile(), [this](const alphanav_msgs::msg::PlannerStats& s) {
          std::lock_guard<std::mutex> lock(m_);
          auto& r = reasons_[s.reason()];
          ++r.count;
          const double us = s.diff_us() + s.update_us() + s.search_us() + s.extract_us();
          r.total_us += us;
          r.max_us = std::max(r.max_us, us);
        });
  }

  void on_shutdown() override {
    std::lock_guard<std::mutex> lock(m_);
    try {
      write_report();
      write_image();
      logger().info("wrote " + output_dir_ + "/run_report.json and " + output_dir_ + "/run.png");
    } catch (const std::exception& e) {
      logger().error(std::string("cannot write the run report: ") + e.what());
    }
  }

 private:
  struct ReasonStats {
    std::size_t count = 0;
    double total_us = 0, max_us = 0;
  };

  // The costmap against the truth: the share of true obstacle cells the
  // costmap has as lethal, and the share of the costmap's lethal cells that
  // are true obstacles (precision).
  void accuracy(std::size_t& observed, double& obstacle_recall, double& free_agreement) const {
    observed = 0;
    std::size_t obst = 0, obst_hit = 0, lethal = 0, lethal_true = 0;
    if (!costmap_) return;
    const auto c = ros_conversions::to_costmap(*costmap_, ros_conversions::OccupancyEncoding::kNav2Costmap);
    for (int y = 0; y < c.height; ++y)
      for (int x = 0; x < c.width; ++x) {
        double wx, wy;
        c.cell_to_world({x, y}, wx, wy);
        const auto t = truth_.world_to_cell(wx, wy);
        if (!t) continue;
        const auto seen = c.at({x, y});
        if (seen == planner_core::cost::kUnknown) continue;
        ++observed;
        const bool is_obstacle = truth_.at(*t) == planner_core::cost::kLethal;
        obst += is_obstacle;
        obst_hit += is_obstacle && seen == planner_core::cost::kLethal;
        if (seen == planner_core::cost::kLethal) {
          ++lethal;
          lethal_true += is_obstacle;
        }
      }
    obstacle_recall = obst ? static_cast<double>(obst_hit) / static_cast<double>(obst) : 1.0;
    free_agreement = lethal ? static_cast<double>(lethal_true) / static_cast<double>(lethal) : 1.0;
  }

  void write_report() const {
    std::size_t observed;
    double recall = 0, agree = 0;
    accuracy(observed, recall, agree);
    std::ofstream out(output_dir_ + "/run_report.json");
    if (!out) throw std::runtime_error("cannot write " + output_dir_ + "/run_report.json");
    out << "{\"duration_s\":" << ros_conversions::to_seconds(ros_conversions::now()) - start_
        << ",\"driven_m\":" << distance_ << ",\"plans_published\":" << paths_.size() << ",\"requests\":{";
    bool first = true;
    for (const auto& [reason, r] : reasons_) {
      out << (first ? "" : ",") << "\"" << reason << "\":{\"count\":" << r.count
          << ",\"mean_us\":" << (r.count ? r.total_us / static_cast<double>(r.count) : 0.0)
          << ",\"max_us\":" << r.max_us << "}";
      first = false;
    }
    out << "},\"map_accuracy\":{\"known_cells\":" << observed << ",\"true_obstacles_lethal\":" << recall
        << ",\"lethal_that_are_obstacles\":" << agree << "}}\n";
  }

  void write_image() const {
    // World in grey, the costmap's lethal cells in orange, paths in blue, the trajectory in red.
    map_io::RgbImage img = map_io::render_costmap(truth_, {});
    auto put = [&](double wx, double wy, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
      const auto c = truth_.world_to_cell(wx, wy);
      if (!c) return;
      const std::size_t i =
          (static_cast<std::size_t>(truth_.height - 1 - c->y) * static_cast<std::size_t>(truth_.width) +
           static_cast<std::size_t>(c->x)) *
          3;
      img.rgb[i] = r;
      img.rgb[i + 1] = g;
      img.rgb[i + 2] = b;
    };
    if (costmap_) {
      const auto c = ros_conversions::to_costmap(*costmap_, ros_conversions::OccupancyEncoding::kNav2Costmap);
      for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x)
          if (c.at({x, y}) == planner_core::cost::kLethal) {
            double wx, wy;
            c.cell_to_world({x, y}, wx, wy);
            put(wx, wy, 240, 140, 20);
          }
    }
    for (const auto& p : paths_)
      for (const auto& q : p.poses()) put(q.pose().position().x(), q.pose().position().y(), 40, 90, 230);
    for (const auto& [x, y] : track_) put(x, y, 220, 20, 20);
    // Small worlds are drawn bigger (nearest neighbour) so the picture is readable.
    const int f = std::max(1, 400 / std::max(img.width, img.height));
    map_io::RgbImage big{img.width * f, img.height * f,
                         std::vector<std::uint8_t>(img.rgb.size() * static_cast<std::size_t>(f * f))};
    for (int y = 0; y < big.height; ++y)
      for (int x = 0; x < big.width; ++x)
        for (int k = 0; k < 3; ++k)
          big.rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(big.width) + static_cast<std::size_t>(x)) *
                      3 +
                  static_cast<std::size_t>(k)] =
              img.rgb[(static_cast<std::size_t>(y / f) * static_cast<std::size_t>(img.width) +
                       static_cast<std::size_t>(x / f)) *
                          3 +
                      static_cast<std::size_t>(k)];
    map_io::write_png(output_dir_ + "/run.png", big);
  }

  planner_core::Costmap truth_;
  std::string output_dir_;
  double start_ = 0, distance_ = 0;
  mutable std::mutex m_;
  std::optional<nav_msgs::msg::OccupancyGrid> costmap_;
  std::vector<nav_msgs::msg::Path> paths_;
  std::vector<std::pair<double, double>> track_;
  std::map<std::string, ReasonStats> reasons_;
  std::shared_ptr<runtime::Subscription<nav_msgs::msg::OccupancyGrid>> costmap_sub_, world_sub_;
  std::shared_ptr<runtime::Subscription<nav_msgs::msg::Path>> path_sub_;
  std::shared_ptr<runtime::Subscription<nav_msgs::msg::Odometry>> truth_sub_;
  std::shared_ptr<runtime::Subscription<alphanav_msgs::msg::PlannerStats>> stats_sub_;
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::RunRecorder, "run_recorder")
