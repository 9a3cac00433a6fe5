// planner_server: the paper's planning service. Serves `plan` as
// nav_msgs/srv/GetPlan and `compute_path_to_pose` as Nav2's
// nav2_msgs/action/ComputePathToPose on the latest `costmap` (latched
// OccupancyGrid) with planner_core's ReplanningPolicy (D* Lite repair / reuse
// / new plan), and publishes the path on `plan` (nav_msgs/Path) and one
// alphanav_msgs/PlannerStats per request on `planner/stats`.
//
// The action as Nav2's planner_server answers it: accepted at once, planned
// on the strand after the reply; a cancel ends the goal CANCELED, and a newer
// goal of the same action preempts it (ABORTED, UNKNOWN, "preempted"; Nav2's
// SimpleActionServer keeps the newest waiting goal), both before its plan or
// during it: the plan's cancel check, asked once per 1024 expansions, serves
// the send_goal and cancel_goal requests that arrived meanwhile and stops the
// search (Jazzy's planners take a cancel_checker too). Errors ABORT with
// Nav2's error_code and error_msg.
//
// GetPlan has no error field: an error returns an empty path, the stats
// message carries the typed error, and the log says it once per cause.
// Requests and costmaps are handled one at a time on the node's strand, so a
// costmap arriving mid-plan waits and the plan runs on a consistent snapshot;
// the runtime serves one request per strand task, so a costmap waits for one
// request at most, however many are queued.
//
// Parameters: planner_server_params.hpp.
#include <alphanav_msgs/msg/PlannerStats.h>
#include <map_msgs/msg/OccupancyGridUpdate.h>
#include <nav2_msgs/action/ComputePathThroughPoses.h>
#include <nav2_msgs/action/ComputePathToPose.h>
#include <nav2_msgs/msg/Costmap.h>
#include <nav2_msgs/msg/CostmapUpdate.h>
#include <nav_msgs/msg/OccupancyGrid.h>
#include <nav_msgs/msg/Path.h>
#include <nav_msgs/srv/GetPlan.h>
#include <tf2_msgs/msg/TFMessage.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <set>

#include "alphanav/planner_core/replanning_policy.hpp"
#include "alphanav/ros_conversions/conversions.hpp"
#include "alphanav/ros_conversions/costmap_messages.hpp"
#include "alphanav/ros_conversions/message_checks.hpp"
#include "alphanav/ros_conversions/planner_stats.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/errors.hpp"
#include "alphanav/tf_buffer/transform_buffer.hpp"
#include "planner_server_params.hpp"
#include "shared/tf_intake.hpp"

namespace alphanav::components {

using namespace planner_core;

namespace {
namespace codes = ros_conversions::stats_codes;

std::uint8_t wire_reason(Reason r) {
  switch (r) {
    case Reason::kInitial:
      return codes::REASON_INITIAL;
    case Reason::kReplan:
      return codes::REASON_REPLAN;
    case Reason::kReuse:
      return codes::REASON_REUSE;
    case Reason::kDeviation:
      return codes::REASON_DEVIATION;
    case Reason::kError:
      return codes::REASON_ERROR;
  }
  return codes::REASON_UNKNOWN;
}

std::uint8_t wire_algorithm(Algorithm a) {
  switch (a) {
    case Algorithm::kDStarLite:
      return codes::ALGORITHM_DSTAR_LITE;
    case Algorithm::kAStar:
      return codes::ALGORITHM_ASTAR;
    case Algorithm::kDijkstra:
      return codes::ALGORITHM_DIJKSTRA;
  }
  return codes::ALGORITHM_UNKNOWN;
}

// The server's own error codes.
constexpr std::uint8_t kNoCostmap = codes::ERROR_NO_COSTMAP;
constexpr std::uint8_t kStaleCostmap = codes::ERROR_STALE_COSTMAP;
constexpr std::uint8_t kBadRequest = codes::ERROR_BAD_REQUEST;
constexpr std::uint8_t kMapTooLarge = codes::ERROR_MAP_TOO_LARGE;

struct RequestError {
  std::uint8_t code;
  std::string cause;  // for "log once per cause"
  std::string message;
};

using ComputePathToPose = nav2_msgs::action::ComputePathToPose;
using ComputePathThroughPoses = nav2_msgs::action::ComputePathThroughPoses;
namespace nav2_codes = nav2_msgs::action::ComputePathToPose_Result_Constants;
namespace through_codes = nav2_msgs::action::ComputePathThroughPoses_Result_Constants;
// ComputePathThroughPoses' codes are ComputePathToPose's + 100 (UNKNOWN 300 … NO_VALID_PATH 308).
static_assert(through_codes::UNKNOWN == nav2_codes::UNKNOWN + 100 &&
              through_codes::NO_VALID_PATH == nav2_codes::NO_VALID_PATH + 100);

// A PlannerStats error as Nav2's ComputePathToPose error_code.
std::uint16_t nav2_error(std::uint8_t stats_error) {
  switch (stats_error) {
    case codes::ERROR_START_OUTSIDE_MAP:
      return nav2_codes::START_OUTSIDE_MAP;
    case codes::ERROR_GOAL_OUTSIDE_MAP:
      return nav2_codes::GOAL_OUTSIDE_MAP;
    case codes::ERROR_START_OCCUPIED:
      return nav2_codes::START_OCCUPIED;
    case codes::ERROR_GOAL_OCCUPIED:
      return nav2_codes::GOAL_OCCUPIED;
    case codes::ERROR_NO_PATH:
      return nav2_codes::NO_VALID_PATH;
    case codes::ERROR_TIMEOUT:
      return nav2_codes::TIMEOUT;
    default:  // no costmap (yet), stale, invalid or too large, a bad request
      return nav2_codes::UNKNOWN;
  }
}
}  // namespace

class PlannerServer : public runtime::Node {
 public:
  explicit PlannerServer(runtime::NodeOptions options) : Node(std::move(options)) {
    const PlannerServerParams p = declare_planner_server_params(parameters().scope());
    stop_check_ = [this] { return stop_requested().load(); };
    std::string described;
    for (const PlannerPlugin& plugin : p.planners) {
      PolicyConfig config = plugin.policy;
      config.limits.cancel = &stop_check_;  // stopping ends a search in progress
      Planner planner{plugin.id, std::make_unique<ReplanningPolicy>(config), {}};
      described += (described.empty() ? "" : ", ") + plugin.id + ": " + algorithm_name(plugin.policy.algorithm);
      planners_.push_back(std::move(planner));
    }
    on_set_ = on_set_parameters([this](const std::vector<runtime::ParameterChange>& changes) {
      for (const auto& c : changes)
        if (c.name == "diff_threshold") set_diff_threshold(static_cast<int>(std::get<std::int64_t>(c.value)));
      return std::string();
    });
    max_cells_ = p.max_map_cells;
    costmap_timeout_ = p.costmap_timeout;
    encoding_ = p.costmap_encoding == "map" ? ros_conversions::OccupancyEncoding::kMap
                                            : ros_conversions::OccupancyEncoding::kNav2Costmap;

    path_pub_ = create_publisher<nav_msgs::msg::Path>(p.path_topic, runtime::QoS::default_profile());
    stats_pub_ = create_publisher<alphanav_msgs::msg::PlannerStats>(p.stats_topic, runtime::QoS::default_profile());
    // Nav2's QoS for both the full map and its updates: reliable, transient local, keep last 1.
    // The updates' topic follows the full map's resolved (remapped) name, as RViz takes it.
    if (p.costmap_type == "costmap_raw") {
      raw_sub_ = create_subscription<nav2_msgs::msg::Costmap>(
          p.costmap_topic, runtime::QoS::latched(),
          [this](const nav2_msgs::msg::Costmap& m, const runtime::MessageInfo& i) { on_costmap_raw(m, i); });
      raw_updates_sub_ = create_subscription<nav2_msgs::msg::CostmapUpdate>(
          raw_sub_->topic() + "_updates", runtime::QoS::latched(),
          [this](const nav2_msgs::msg::CostmapUpdate& u, const runtime::MessageInfo& i) {
            on_update(raw_updates_sub_->topic(), u.header(), i,
                      [&](Costmap& map) { return ros_conversions::apply_update(map, u); });
          });
      costmap_topic_ = raw_sub_->topic();
    } else {
      costmap_sub_ = create_subscription<nav_msgs::msg::OccupancyGrid>(
          p.costmap_topic, runtime::QoS::latched(),
          [this](const nav_msgs::msg::OccupancyGrid& g, const runtime::MessageInfo& i) { on_costmap(g, i); });
      costmap_topic_ = costmap_sub_->topic();
      if (p.costmap_type == "occupancy_grid_updates")
        grid_updates_sub_ = create_subscription<map_msgs::msg::OccupancyGridUpdate>(
            costmap_sub_->topic() + "_updates", runtime::QoS::latched(),
            [this](const map_msgs::msg::OccupancyGridUpdate& u, const runtime::MessageInfo& i) {
              on_update(grid_updates_sub_->topic(), u.header(), i,
                        [&](Costmap& map) { return ros_conversions::apply_update(map, u, encoding_); });
            });
    }
    service_ = create_service<nav_msgs::srv::GetPlan>(
        p.service_name,
        [this](const nav_msgs::srv::GetPlan::Request& req, nav_msgs::srv::GetPlan::Response& res) { serve(req, res); });
    tolerance_ = p.action.tolerance;
    base_frame_ = p.action.robot_base_frame;
    transform_tolerance_ = p.action.transform_tolerance;
    tf_intake_.subscribe();
    action_ = create_action_server<ComputePathToPose>(
        p.action.action_name,
        {[](const runtime::GoalId&, const ComputePathToPose::Goal&) { return true; },
         [this](const runtime::GoalId& id, const ComputePathToPose::Goal& g) { execute(id, g); },
         [this](const runtime::GoalId& id) { return runtime::is_active(action_->state(id)); }},
        p.action.result_timeout);
    max_through_poses_ = p.action.max_through_poses;
    through_action_ = create_action_server<ComputePathThroughPoses>(
        p.action.through_poses_action_name,
        {[](const runtime::GoalId&, const ComputePathThroughPoses::Goal&) { return true; },
         [this](const runtime::GoalId& id, const ComputePathThroughPoses::Goal& g) { execute_through(id, g); },
         [this](const runtime::GoalId& id) { return runtime::is_active(through_action_->state(id)); }},
        p.action.result_timeout);
    logger().info("serving " + service_->name() + ", " + action_->name() + " and " + through_action_->name() + " (" +
                  described + "; policy " + (p.policy.always_plan ? "always" : "diff") + ") on costmaps from " +
                  costmap_topic_ + (p.costmap_type == "occupancy_grid" ? "" : " and its updates"));
  }

 private:
  // A costmap that cannot be used is dropped and the last good one kept (it
  // goes stale after costmap_timeout, and the stale error then says why).
  void on_costmap(const nav_msgs::msg::OccupancyGrid& g, const runtime::MessageInfo& info) {
    on_full(costmap_topic_, g.header(), info, static_cast<std::uint64_t>(g.info().width()) * g.info().height(),
            [&] { return ros_conversions::to_costmap(g, encoding_); });
  }
  void on_costmap_raw(const nav2_msgs::msg::Costmap& m, const runtime::MessageInfo& info) {
    on_full(costmap_topic_, m.header(), info, static_cast<std::uint64_t>(m.metadata().size_x()) * m.metadata().size_y(),
            [&] { return ros_conversions::to_costmap(m); });
  }

  // A full costmap refused: the last good one stays, and no update patches
  // it until a full one is used again (the publisher's updates are for the
  // map it refused).
  void reject_costmap(const std::string& topic, const runtime::MessageInfo& info, std::uint8_t code,
                      const std::string& cause, const std::string& message) {
    warn_dropped(topic, info, message);
    costmap_error_ = RequestError{code, cause, message};
    updates_refused_ = message;
  }

  // A whole costmap: `convert` makes it (throwing ConversionError).
  template <class Convert>
  void on_full(const std::string& topic, const std_msgs::msg::Header& header, const runtime::MessageInfo& info,
               std::uint64_t cells, Convert&& convert) {
    if (cells > max_cells_)
      return reject_costmap(
          topic, info, kMapTooLarge, "map_too_large",
          "costmap of " + std::to_string(cells) + " cells exceeds max_map_cells " + std::to_string(max_cells_));
    try {
      Costmap next = convert();
      // Where this snapshot differs from the last, found here as it arrives,
      // so a request's diff reads only that (SnapshotHistory).
      if (costmap_ && costmap_->same_geometry(next)) {
        snapshots_.add(++revision_, differing_box(*costmap_, next));
      } else {
        snapshots_.clear();
        snapshots_.add(++revision_, {});
      }
      costmap_ = std::move(next);
      frame_ = header.frame_id();
      stamp_ = ros_conversions::to_seconds(header.stamp());
      full_stamp_ = stamp_;
      costmap_error_.reset();
      updates_refused_.reset();
    } catch (const ros_conversions::ConversionError& e) {
      reject_costmap(topic, info, kNoCostmap, "bad_costmap", std::string("unusable costmap: ") + e.what());
    }
  }

  // An update window of the last full costmap: `apply` patches it (throwing
  // ConversionError, the costmap untouched) and returns the window, which is
  // all a request's diff then reads. One that cannot belong to that map (none
  // yet, another frame, older than it, a window outside it) is dropped and
  // the map kept as it was.
  template <class Apply>
  void on_update(const std::string& topic, const std_msgs::msg::Header& header, const runtime::MessageInfo& info,
                 Apply&& apply) {
    const double stamp = ros_conversions::to_seconds(header.stamp());
    if (!costmap_) return warn_dropped(topic, info, "an update before any full costmap on " + costmap_topic_);
    if (updates_refused_)
      return warn_dropped(topic, info,
                          "an update of the full costmap that was refused (" + *updates_refused_ +
                              "): updates wait for a full costmap that is used");
    if (header.frame_id() != frame_)
      return warn_dropped(topic, info,
                          "an update in frame '" + header.frame_id() + "', the costmap is in '" + frame_ + "'");
    if (stamp <= full_stamp_)  // a publisher sends the whole map or an update in one cycle, never both
      return warn_dropped(topic, info,
                          "an update stamped " + std::to_string(stamp) +
                              " s, not after the full costmap it would patch (" + std::to_string(full_stamp_) +
                              " s): out of order");
    try {
      const CellBox box = apply(*costmap_);
      snapshots_.add(++revision_, box);
      stamp_ = std::max(stamp_, stamp);
    } catch (const ros_conversions::ConversionError& e) {
      warn_dropped(topic, info, std::string("unusable update: ") + e.what());
    }
  }

  std::optional<RequestError> check(const geometry_msgs::msg::PoseStamped& start_pose,
                                    const geometry_msgs::msg::PoseStamped& goal_pose, double tolerance, Cell& start,
                                    Cell& goal) const {
    if (!costmap_) {
      if (costmap_error_) return costmap_error_;
      return RequestError{kNoCostmap, "no_costmap", "no costmap received yet on " + costmap_topic_};
    }
    const double age = ros_conversions::to_seconds(ros_conversions::now()) - stamp_;
    if (costmap_timeout_ > 0 && age > costmap_timeout_)
      return RequestError{kStaleCostmap, "stale_costmap",
                          "costmap is " + std::to_string(age) + " s old (costmap_timeout " +
                              std::to_string(costmap_timeout_) + " s)" +
                              (costmap_error_ ? "; the newer ones were dropped: " + costmap_error_->message : "")};
    for (const auto* p : {&start_pose, &goal_pose}) {
      const char* which = p == &start_pose ? "start" : "goal";
      if (const std::string bad = ros_conversions::non_finite_field(p->pose()); !bad.empty())
        return RequestError{kBadRequest, "bad_request", std::string(which) + " " + bad + " is not finite"};
      const auto& f = p->header().frame_id();
      if (!f.empty() && f != frame_ && !(f[0] == '/' && f.substr(1) == frame_))
        return RequestError{kBadRequest, "bad_frame",
                            std::string(which) + " is in frame '" + f + "', the costmap in '" + frame_ + "'"};
    }
    if (!std::isfinite(tolerance) || tolerance < 0)
      return RequestError{kBadRequest, "bad_request", "tolerance must be a finite number >= 0"};
    const auto& sp = start_pose.pose().position();
    const auto& gp = goal_pose.pose().position();
    const auto s = costmap_->world_to_cell(sp.x(), sp.y());
    const auto g = costmap_->world_to_cell(gp.x(), gp.y());
    // %g: a coordinate of 1e300 is one short word in the log, not 300 digits.
    const auto point = [](double x, double y) {
      char text[64];
      std::snprintf(text, sizeof text, "(%g, %g)", x, y);
      return std::string(text);
    };
    if (!s)
      return RequestError{codes::ERROR_START_OUTSIDE_MAP, "start_outside_map",
                          "start " + point(sp.x(), sp.y()) + " is outside the costmap"};
    if (!g)
      return RequestError{codes::ERROR_GOAL_OUTSIDE_MAP, "goal_outside_map",
                          "goal " + point(gp.x(), gp.y()) + " is outside the costmap"};
    start = *s;
    goal = *g;
    return std::nullopt;
  }

  void serve(const nav_msgs::srv::GetPlan::Request& req, nav_msgs::srv::GetPlan::Response& res) {
    plan(*planners_.front().policy, req.start(), req.goal(), req.tolerance(), res.plan());  // the first planner
  }

  // One planning request, GetPlan's or the action's: `path` is the answer
  // (empty on an error), and the stats published say how it went.
  // `policy`: GetPlan's and ComputePathToPose's one, or a leg's of a
  // ComputePathThroughPoses goal; `publish_path` false for a leg (the whole
  // path is published once); `cancel` an action goal's (else stop_check_).
  alphanav_msgs::msg::PlannerStats plan(ReplanningPolicy& policy, const geometry_msgs::msg::PoseStamped& start_pose,
                                        const geometry_msgs::msg::PoseStamped& goal_pose, double tolerance,
                                        nav_msgs::msg::Path& path, bool publish_path = true,
                                        const CancelCheck* cancel = nullptr) {
    alphanav_msgs::msg::PlannerStats stats;
    stats.header().stamp(ros_conversions::now());
    stats.header().frame_id(frame_);
    stats.request_id(++requests_);
    const std::uint8_t algorithm_code = wire_algorithm(policy.config().algorithm);
    ros_conversions::set_algorithm(stats, algorithm_code);
    path.header().frame_id(frame_);
    path.header().stamp(stats.header().stamp());
    Cell start, goal;
    if (auto error = check(start_pose, goal_pose, tolerance, start, goal)) {
      fail(stats, *error);
    } else {
      const SnapshotChange change = snapshots_.since(policy.exact_revision());
      const PolicyResult r = policy.request(*costmap_, start, goal, tolerance, &change, cancel);
      ros_conversions::set_reason(stats, wire_reason(r.stats.reason));
      stats.changed_cells(static_cast<std::uint32_t>(r.stats.changed_cells));
      stats.compared_cells(static_cast<std::uint32_t>(r.stats.compared_cells));
      stats.expanded(r.stats.expanded);
      stats.updated(r.stats.updated);
      stats.diff_us(r.stats.diff_us);
      stats.update_us(r.stats.update_us);
      stats.search_us(r.stats.search_us);
      stats.extract_us(r.stats.extract_us);
      if (r.stats.reason == Reason::kReplan)
        ros_conversions::set_repair(stats, r.stats.fallback                                ? codes::REPAIR_NEW_PLAN
                                           : r.stats.guided                                ? codes::REPAIR_GUIDED
                                           : algorithm_code == codes::ALGORITHM_DSTAR_LITE ? codes::REPAIR_DSTAR_LITE
                                                                                           : codes::REPAIR_SEARCH);
      if (r.stats.reason == Reason::kError) {
        fail(stats,
             {ros_conversions::wire_error(r.stats.error), error_code_name(r.stats.error), r.stats.error_message});
      } else {
        fill_path(start_pose, goal_pose, r.path, path);
        stats.path_cost(r.stats.path_cost);
        stats.path_length(path_length(path));
        logged_causes_.clear();  // a success: the next failure is news again
      }
    }
    stats_pub_->publish(stats);
    if (publish_path) path_pub_->publish(path);
    return stats;
  }

  struct Planner {
    std::string id;
    std::unique_ptr<ReplanningPolicy> policy;             // GetPlan's (the first planner's) and ComputePathToPose's
    std::vector<std::unique_ptr<ReplanningPolicy>> legs;  // ComputePathThroughPoses': one per leg
  };

  // The planner a goal's planner_id names: as Nav2, an empty one names the
  // only planner there is; nullptr, with `why`, when none.
  Planner* find_planner(const std::string& id, std::string& why) {
    std::string ids;
    for (Planner& p : planners_) {
      if (p.id == id || (id.empty() && planners_.size() == 1)) return &p;
      ids += (ids.empty() ? "" : ", ") + p.id;
    }
    why = id.empty()
              ? "planner_id is empty and " + std::to_string(planners_.size()) + " planners are configured (" + ids + ")"
              : "planner_id '" + id + "' is not configured (planner_plugins: " + ids + ")";
    return nullptr;
  }

  // What both actions do first with a goal: ends it if a cancel or a newer
  // goal came before its plan (served by their own strand tasks, before this
  // one), ABORTED for a planner_id not configured or a start that /tf cannot
  // give; else the planner, with `start` set. `code0` is the action's UNKNOWN
  // code (200 or 300: the others are offsets from it).
  template <class A>
  Planner* begin_goal(runtime::ActionServer<A>& server, const runtime::GoalId& id, const typename A::Goal& g,
                      std::uint16_t code0, geometry_msgs::msg::PoseStamped& start) {
    if (end_if_stopped(server, id, code0)) return nullptr;
    std::string why;
    Planner* planner = find_planner(g.planner_id(), why);
    if (planner == nullptr) {
      abort_goal(server, id, code0 + 1, why);
      return nullptr;
    }
    start = g.start();
    if (g.use_start()) return planner;
    try {
      start = robot_pose();
      return planner;
    } catch (const tf_buffer::TransformError& e) {
      abort_goal(server, id, code0 + 2, std::string("no robot pose for the start: ") + e.what());
      return nullptr;
    }
  }

  // A plan's cancel check: serves the send_goal and cancel_goal requests
  // that arrived while the strand was busy with it; true when the goal must
  // stop (canceled, preempted, or the node stopping).
  template <class A>
  bool must_stop(runtime::ActionServer<A>& server, const runtime::GoalId& id) {
    server.serve_arrived();
    return is_stopped(server, id);
  }
  template <class A>
  bool is_stopped(const runtime::ActionServer<A>& server, const runtime::GoalId& id) const {
    return stop_requested() || server.state(id) == runtime::GoalState::kCanceling || server.newer_goal_than(id);
  }

  // Ends the goal if it is stopped (before its plan, between legs, or after
  // a plan its cancel check stopped): CANCELED for a cancel, else ABORTED,
  // preempted or the node stopping. True when it ended it.
  template <class A>
  bool end_if_stopped(runtime::ActionServer<A>& server, const runtime::GoalId& id, std::uint16_t code0) {
    if (!is_stopped(server, id)) return false;
    if (server.state(id) == runtime::GoalState::kCanceling) {
      server.canceled(id, {});
    } else if (server.newer_goal_than(id)) {
      abort_goal(server, id, code0, "preempted by a newer goal", /*logged=*/true);  // routine: not a warning
    } else {
      abort_goal(server, id, code0, "planner_server is stopping");
    }
    return true;
  }

  // ABORTED with Nav2's error_code and error_msg (and no path). plan() logs
  // its own errors once per cause (`logged`); the action's are logged here the same way.
  template <class A>
  void abort_goal(runtime::ActionServer<A>& server, const runtime::GoalId& id, int code, const std::string& message,
                  bool logged = false) {
    typename A::Result result;
    result.error_code(static_cast<std::uint16_t>(code));
    result.error_msg(message);
    if (!logged && logged_causes_.insert(server.name() + std::to_string(code)).second)
      logger().warn(server.name() + " goal " + runtime::goal_id_text(id) + " aborted: " + message);
    server.abort(id, result);
  }

  // Nav2's planning_time: the planner's own time (ros_conversions::planning_us) [µs].
  static builtin_interfaces::msg::Duration to_duration(double us) {
    const auto ns = static_cast<std::int64_t>(std::llround(us * 1e3));
    builtin_interfaces::msg::Duration out;
    out.sec(static_cast<std::int32_t>(ns / 1000000000));
    out.nanosec(static_cast<std::uint32_t>(ns % 1000000000));
    return out;
  }

  void execute(const runtime::GoalId& id, const ComputePathToPose::Goal& g) {
    geometry_msgs::msg::PoseStamped start;
    Planner* planner = begin_goal(*action_, id, g, nav2_codes::UNKNOWN, start);
    if (planner == nullptr) return;
    ComputePathToPose::Result result;
    const CancelCheck cancel = [&] { return must_stop(*action_, id); };
    const alphanav_msgs::msg::PlannerStats stats =
        plan(*planner->policy, start, g.goal(), tolerance_, result.path(), true, &cancel);
    if (stats.error_code() == codes::ERROR_CANCELLED && end_if_stopped(*action_, id, nav2_codes::UNKNOWN)) return;
    if (stats.reason_code() == codes::REASON_ERROR)
      return abort_goal(*action_, id, nav2_error(stats.error_code()), stats.error_message(), /*logged=*/true);
    result.planning_time(to_duration(ros_conversions::planning_us(stats)));
    action_->succeed(id, result);
  }

  // One path through the goal's poses in order: leg k from pose k − 1 (the
  // first from the start) to pose k, each leg with a policy of its own, so a
  // goal sent again (bt_navigator replans at planner_frequency) repairs or
  // reuses each leg's D* Lite field as a repeated ComputePathToPose would.
  void execute_through(const runtime::GoalId& id, const ComputePathThroughPoses::Goal& g) {
    geometry_msgs::msg::PoseStamped start;
    Planner* planner = begin_goal(*through_action_, id, g, through_codes::UNKNOWN, start);
    if (planner == nullptr) return;
    if (g.goals().empty())
      return abort_goal(*through_action_, id, through_codes::NO_VIAPOINTS_GIVEN, "no poses to plan through");
    if (g.goals().size() > max_through_poses_)
      return abort_goal(*through_action_, id, through_codes::UNKNOWN,
                        std::to_string(g.goals().size()) + " poses, more than max_through_poses " +
                            std::to_string(max_through_poses_));
    ComputePathThroughPoses::Result result;
    while (planner->legs.size() < g.goals().size())
      planner->legs.push_back(std::make_unique<ReplanningPolicy>(planner->policy->config()));
    double planning_us = 0;  // [µs] the legs' planning times
    auto& poses = result.path().poses();
    const CancelCheck cancel = [&] { return must_stop(*through_action_, id); };
    for (std::size_t k = 0; k < g.goals().size(); ++k) {
      if (k > 0 && end_if_stopped(*through_action_, id, through_codes::UNKNOWN)) return;
      nav_msgs::msg::Path leg;
      const auto stats =
          plan(*planner->legs[k], k == 0 ? start : g.goals()[k - 1], g.goals()[k], tolerance_, leg, false, &cancel);
      planning_us += ros_conversions::planning_us(stats);
      if (stats.error_code() == codes::ERROR_CANCELLED && end_if_stopped(*through_action_, id, through_codes::UNKNOWN))
        return;
      if (stats.reason_code() == codes::REASON_ERROR)
        return abort_goal(*through_action_, id, nav2_error(stats.error_code()) + 100,
                          "pose " + std::to_string(k) + ": " + stats.error_message(), /*logged=*/true);
      result.path().header() = leg.header();
      // Each leg after the first begins where the last ended: that pose once.
      poses.insert(poses.end(), leg.poses().begin() + (k == 0 ? 0 : 1), leg.poses().end());
    }
    result.planning_time(to_duration(planning_us));
    path_pub_->publish(result.path());
    through_action_->succeed(id, result);
  }

  // A new diff_threshold (set_parameters): every planner's policy anew with
  // it, so each one's next request plans from scratch on the new rule (a
  // field kept under the old threshold would answer by another rule).
  void set_diff_threshold(int threshold) {
    for (Planner& planner : planners_) {
      PolicyConfig config = planner.policy->config();
      config.diff_threshold = threshold;
      planner.policy = std::make_unique<ReplanningPolicy>(config);
      planner.legs.clear();
    }
    logger().info("diff_threshold is now " + std::to_string(threshold) + ": each planner's next request plans anew");
  }

  // The robot's pose in the costmap's frame, from /tf.
  geometry_msgs::msg::PoseStamped robot_pose() const {
    const double now = ros_conversions::to_seconds(ros_conversions::now());
    const Eigen::Isometry3d t = tf_.lookup(frame_, base_frame_, now, transform_tolerance_);
    geometry_msgs::msg::PoseStamped p;
    p.header().frame_id(frame_);
    p.header().stamp(ros_conversions::now());
    p.pose().position().x(t.translation().x());
    p.pose().position().y(t.translation().y());
    p.pose().position().z(t.translation().z());
    const Eigen::Quaterniond q(t.rotation());
    p.pose().orientation().x(q.x());
    p.pose().orientation().y(q.y());
    p.pose().orientation().z(q.z());
    p.pose().orientation().w(q.w());
    return p;
  }

  void fail(alphanav_msgs::msg::PlannerStats& stats, const RequestError& e) {
    ros_conversions::set_reason(stats, codes::REASON_ERROR);
    stats.error_code(e.code);
    stats.error_message(e.message);
    if (logged_causes_.insert(e.cause).second) logger().warn("plan request failed: " + e.message);
  }

  // Poses at cell centres between the exact start and goal, each facing the next.
  void fill_path(const geometry_msgs::msg::PoseStamped& start, const geometry_msgs::msg::PoseStamped& goal,
                 const GridPath& path, nav_msgs::msg::Path& out) const {
    std::vector<std::pair<double, double>> xy;
    xy.reserve(path.cells.size());
    for (const auto& c : path.cells) {
      double wx, wy;
      costmap_->cell_to_world(c, wx, wy);
      xy.emplace_back(wx, wy);
    }
    xy.front() = {start.pose().position().x(), start.pose().position().y()};
    if (path.cells.back() == *costmap_->world_to_cell(goal.pose().position().x(), goal.pose().position().y()))
      xy.back() = {goal.pose().position().x(), goal.pose().position().y()};
    auto& poses = out.poses();
    poses.resize(xy.size());
    for (std::size_t i = 0; i < xy.size(); ++i) {
      auto& p = poses[i];
      p.header() = out.header();
      p.pose().position().x(xy[i].first);
      p.pose().position().y(xy[i].second);
      double yaw;
      if (i + 1 < xy.size())
        yaw = std::atan2(xy[i + 1].second - xy[i].second, xy[i + 1].first - xy[i].first);
      else if (xy.size() > 1)
        yaw = std::atan2(xy[i].second - xy[i - 1].second, xy[i].first - xy[i - 1].first);
      else
        yaw = ros_conversions::yaw_from_quaternion(goal.pose().orientation());
      p.pose().orientation(ros_conversions::quaternion_from_yaw(yaw));
    }
  }

  static double path_length(const nav_msgs::msg::Path& p) {
    double len = 0;
    for (std::size_t i = 1; i < p.poses().size(); ++i)
      len += std::hypot(p.poses()[i].pose().position().x() - p.poses()[i - 1].pose().position().x(),
                        p.poses()[i].pose().position().y() - p.poses()[i - 1].pose().position().y());
    return len;
  }

  CancelCheck stop_check_;         // the searches' cancel check outside a goal: the node stopping
  std::vector<Planner> planners_;  // planner_plugins, in order
  std::size_t max_cells_ = 0;
  double costmap_timeout_ = 5.0;
  ros_conversions::OccupancyEncoding encoding_ = ros_conversions::OccupancyEncoding::kNav2Costmap;
  std::optional<Costmap> costmap_;
  SnapshotHistory snapshots_;  // of the costmaps received: where each differs from the last
  std::uint64_t revision_ = 0;
  std::optional<RequestError> costmap_error_;
  std::string frame_ = "map";
  double stamp_ = 0;
  std::uint64_t requests_ = 0;
  std::set<std::string> logged_causes_;
  std::shared_ptr<runtime::Publisher<nav_msgs::msg::Path>> path_pub_;
  std::shared_ptr<runtime::Publisher<alphanav_msgs::msg::PlannerStats>> stats_pub_;
  std::shared_ptr<runtime::Subscription<nav_msgs::msg::OccupancyGrid>> costmap_sub_;
  std::shared_ptr<runtime::Subscription<map_msgs::msg::OccupancyGridUpdate>> grid_updates_sub_;
  std::shared_ptr<runtime::Subscription<nav2_msgs::msg::Costmap>> raw_sub_;
  std::shared_ptr<runtime::Subscription<nav2_msgs::msg::CostmapUpdate>> raw_updates_sub_;
  std::string costmap_topic_;                   // the full costmap's (resolved)
  double full_stamp_ = 0;                       // [s] of the last full costmap: an older update is out of order
  std::optional<std::string> updates_refused_;  // why the last full costmap was refused (updates wait)
  std::shared_ptr<runtime::Service<nav_msgs::srv::GetPlan>> service_;
  double tolerance_ = 0.5;
  std::string base_frame_;
  double transform_tolerance_ = 0.5;
  tf_buffer::TransformBuffer tf_;
  TfIntake tf_intake_{*this, tf_};
  std::unique_ptr<runtime::ActionServer<ComputePathToPose>> action_;
  std::unique_ptr<runtime::ActionServer<ComputePathThroughPoses>> through_action_;
  std::size_t max_through_poses_ = 32;
  runtime::SetParametersHandle on_set_;  // last: no set reaches the members after they are gone
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::PlannerServer, "planner_server")
