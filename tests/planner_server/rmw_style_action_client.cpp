// A ComputePathToPose action client written the way rcl_action + rmw_fastrtps
// put one on the wire, with raw Fast DDS and none of alphanav's runtime: three
// request/reply pairs (rq/<action>/_action/send_goalRequest …), each request
// carrying related_sample_identity.writer_guid = its reply reader's GUID and
// each reply matched on {that GUID, the request's sequence number} (rmw_style_service.hpp); a
// transient-local status reader and a feedback reader, as rclcpp_action's
// client has. It runs a fixed script against `alphanav run
// params/nav2_planner.yaml` and exits 0 when every step got what Nav2 expects,
// else 1, printing each step.
// Usage: rmw_style_action_client ACTION (e.g. /compute_path_to_pose)
#include <action_msgs/msg/GoalStatusArrayPubSubTypes.h>
#include <action_msgs/srv/CancelGoalPubSubTypes.h>
#include <nav2_msgs/action/ComputePathToPosePubSubTypes.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>

#include "rmw_style_service.hpp"

using namespace eprosima::fastdds::dds;
namespace nav2 = nav2_msgs::action;
using Clock = std::chrono::steady_clock;

namespace {

int failures = 0;
void check(bool ok, const std::string& what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAIL", what.c_str());
  if (!ok) ++failures;
}

unique_identifier_msgs::msg::UUID uuid(std::uint8_t n) {
  unique_identifier_msgs::msg::UUID u;
  std::array<std::uint8_t, 16> b{};
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = static_cast<std::uint8_t>(0xa0 + i);
  b[15] = n;
  u.uuid(b);
  return u;
}

geometry_msgs::msg::PoseStamped pose(double x, double y) {
  geometry_msgs::msg::PoseStamped p;
  p.header().frame_id("map");
  p.pose().position().x(x);
  p.pose().position().y(y);
  p.pose().orientation().w(1.0);
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s ACTION\n", argv[0]);
    return 2;
  }
  const std::string action = std::string(argv[1]) + "/_action/";
  rmw_style::Participant dds;
  DomainParticipant* participant = dds.dds;
  Subscriber* subscriber = dds.subscriber;

  rmw_style::Service<nav2::ComputePathToPose_SendGoal_Request, nav2::ComputePathToPose_SendGoal_Response> send_goal(
      dds, action + "send_goal", new nav2::ComputePathToPose_SendGoal_RequestPubSubType(),
      new nav2::ComputePathToPose_SendGoal_ResponsePubSubType());
  rmw_style::Service<nav2::ComputePathToPose_GetResult_Request, nav2::ComputePathToPose_GetResult_Response> get_result(
      dds, action + "get_result", new nav2::ComputePathToPose_GetResult_RequestPubSubType(),
      new nav2::ComputePathToPose_GetResult_ResponsePubSubType());
  rmw_style::Service<action_msgs::srv::CancelGoal_Request, action_msgs::srv::CancelGoal_Response> cancel(
      dds, action + "cancel_goal", new action_msgs::srv::CancelGoal_RequestPubSubType(),
      new action_msgs::srv::CancelGoal_ResponsePubSubType());
  TypeSupport status_type(new action_msgs::msg::GoalStatusArrayPubSubType());
  TypeSupport feedback_type(new nav2::ComputePathToPose_FeedbackMessagePubSubType());
  status_type.register_type(participant);
  feedback_type.register_type(participant);
  DataReaderQos sq = subscriber->get_default_datareader_qos();  // rcl_action_qos_profile_status_default
  sq.reliability().kind = RELIABLE_RELIABILITY_QOS;
  sq.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
  sq.history().kind = KEEP_LAST_HISTORY_QOS;
  sq.history().depth = 1;
  DataReader* status = subscriber->create_datareader(
      participant->create_topic("rt" + action + "status", status_type.get_type_name(), TOPIC_QOS_DEFAULT), sq);
  DataReaderQos fq = subscriber->get_default_datareader_qos();
  fq.reliability().kind = RELIABLE_RELIABILITY_QOS;
  DataReader* feedback = subscriber->create_datareader(
      participant->create_topic("rt" + action + "feedback", feedback_type.get_type_name(), TOPIC_QOS_DEFAULT), fq);

  // rcl_action_server_is_available: every service pair, the feedback and the
  // status writer matched (deadline 60 s, for a loaded machine).
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  bool available = false;
  while (!available && Clock::now() < deadline) {
    SubscriptionMatchedStatus st, fb;
    status->get_subscription_matched_status(st);
    feedback->get_subscription_matched_status(fb);
    available =
        send_goal.matched() && get_result.matched() && cancel.matched() && st.current_count > 0 && fb.current_count > 0;
    if (!available) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  check(available, "the action server is available (3 services, feedback and status writers)");
  if (!available) return 1;

  // Sends goal n and waits for its result; returns the status (-1: no reply).
  auto run_goal = [&](std::uint8_t n, const nav2::ComputePathToPose_Goal& goal,
                      nav2::ComputePathToPose_Result& result) -> int {
    nav2::ComputePathToPose_SendGoal_Request req;
    req.goal_id(uuid(n));
    req.goal(goal);
    nav2::ComputePathToPose_SendGoal_Response rep;
    if (!send_goal.call(req, rep) || !rep.accepted()) return -1;
    // As rclcpp_action's client: get_result right away; the reply waits for the end.
    nav2::ComputePathToPose_GetResult_Request rr;
    rr.goal_id(uuid(n));
    nav2::ComputePathToPose_GetResult_Response res;
    if (!get_result.call(rr, res)) return -1;
    result = res.result();
    return res.status();
  };
  nav2::ComputePathToPose_Goal g;
  g.start(pose(-1.5, 0.0));
  g.goal(pose(1.5, 1.0));
  g.use_start(true);
  g.planner_id("GridBased");  // nav2_planner.yaml has two: an empty planner_id names neither
  nav2::ComputePathToPose_Result r;
  int s = run_goal(1, g, r);
  check(s == 4 && r.error_code() == 0 && r.path().poses().size() > 10, "a goal SUCCEEDED with a path");
  if (!r.path().poses().empty()) {
    const auto& first = r.path().poses().front().pose().position();
    const auto& last = r.path().poses().back().pose().position();
    check(std::hypot(first.x() + 1.5, first.y()) < 1e-6 && std::hypot(last.x() - 1.5, last.y() - 1.0) < 1e-6,
          "the path runs from the goal's start to its goal");
    check(r.path().header().frame_id() == "map", "the path is in the costmap's frame");
  }
  // The transient-local status holds the finished goal (depth 1: the newest array).
  bool seen = false;
  for (const auto end = Clock::now() + std::chrono::seconds(30); !seen && Clock::now() < end;) {
    action_msgs::msg::GoalStatusArray a;
    SampleInfo info;
    while (status->take_next_sample(&a, &info) == ReturnCode_t::RETCODE_OK)
      for (const auto& st : a.status_list())
        if (st.goal_info().goal_id().uuid() == uuid(1).uuid() && st.status() == 4) seen = true;
    if (!seen) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  check(seen, "the status topic says SUCCEEDED for it");

  g.planner_id("NoSuchPlanner");
  s = run_goal(2, g, r);
  check(s == 6 && r.error_code() == 201, "an unknown planner_id is ABORTED with INVALID_PLANNER (201)");
  g.planner_id("");
  s = run_goal(7, g, r);
  check(s == 6 && r.error_code() == 201, "an empty planner_id with two planners: INVALID_PLANNER (201)");
  g.planner_id("AStar");
  s = run_goal(8, g, r);
  check(s == 4 && r.path().poses().size() > 10, "planner_id AStar (the second planner) SUCCEEDED with a path");
  g.planner_id("GridBased");
  g.goal(pose(50.0, 0.0));
  s = run_goal(3, g, r);
  check(s == 6 && r.error_code() == 204 && r.path().poses().empty(), "a goal outside the map: GOAL_OUTSIDE_MAP (204)");
  g.goal(pose(1.5, 1.0));
  g.start(pose(-50.0, 0.0));
  s = run_goal(4, g, r);
  check(s == 6 && r.error_code() == 203, "a start outside the map: START_OUTSIDE_MAP (203)");
  g.start(pose(-1.5, 0.0));
  g.goal(pose(-1.98, 0.0));  // inside the room's wall
  s = run_goal(5, g, r);
  check(s == 6 && r.error_code() == 206, "a goal in the wall: GOAL_OCCUPIED (206), error_msg '" + r.error_msg() + "'");
  g.goal(pose(1.5, 1.0));
  g.use_start(false);  // from tf: nothing publishes base_link here
  s = run_goal(6, g, r);
  check(s == 6 && r.error_code() == 202, "no robot pose on /tf: TF_ERROR (202), error_msg '" + r.error_msg() + "'");

  nav2::ComputePathToPose_GetResult_Request unknown;
  unknown.goal_id(uuid(99));
  nav2::ComputePathToPose_GetResult_Response ur;
  check(get_result.call(unknown, ur) && ur.status() == 0, "get_result of an unknown goal: STATUS_UNKNOWN at once");
  action_msgs::srv::CancelGoal_Request cr;
  cr.goal_info().goal_id(uuid(1));
  action_msgs::srv::CancelGoal_Response crep;
  check(cancel.call(cr, crep) && crep.return_code() == 3, "canceling a finished goal: ERROR_GOAL_TERMINATED");
  cr.goal_info().goal_id(uuid(98));
  check(cancel.call(cr, crep) && crep.return_code() == 2, "canceling an unknown goal: ERROR_UNKNOWN_GOAL_ID");
  // A duplicate goal id is refused.
  nav2::ComputePathToPose_SendGoal_Request dup;
  dup.goal_id(uuid(1));
  dup.goal(g);
  nav2::ComputePathToPose_SendGoal_Response drep;
  check(send_goal.call(dup, drep) && !drep.accepted(), "a goal id already held is not accepted");

  // Two goals sent at once, as bt_navigator's next tick does while a plan
  // may still run: the newer is planned; the older either ended first
  // (SUCCEEDED) or was preempted (ABORTED, UNKNOWN 200, "preempted"), never
  // left running. Which one depends on timing here, so either is accepted;
  // test_planner_server orders them on the server's strand and checks each.
  g.use_start(true);
  g.goal(pose(1.5, 1.0));
  {
    nav2::ComputePathToPose_SendGoal_Request older, newer;
    older.goal_id(uuid(10));
    older.goal(g);
    newer.goal_id(uuid(11));
    newer.goal(g);
    const auto s_older = send_goal.send(older), s_newer = send_goal.send(newer);
    nav2::ComputePathToPose_SendGoal_Response a, b;
    check(s_older && s_newer && send_goal.wait_reply(*s_older, a) && send_goal.wait_reply(*s_newer, b) &&
              a.accepted() && b.accepted(),
          "two goals sent at once are both accepted");
    nav2::ComputePathToPose_GetResult_Request rr;
    nav2::ComputePathToPose_GetResult_Response ra, rb;
    rr.goal_id(uuid(10));
    const bool got_a = get_result.call(rr, ra);
    rr.goal_id(uuid(11));
    const bool got_b = get_result.call(rr, rb);
    check(got_b && rb.status() == 4 && !rb.result().path().poses().empty(), "the newer goal SUCCEEDED");
    const bool preempted = ra.status() == 6 && ra.result().error_code() == 200 &&
                           ra.result().error_msg().find("preempted") != std::string::npos;
    check(got_a && (ra.status() == 4 || preempted),
          std::string("the older goal ") +
              (preempted ? "was preempted (ABORTED, 200)" : "SUCCEEDED before the newer came"));
  }
  // A cancel sent right after its goal: CANCELED when it came before the
  // goal's plan ended (return code 0, the goal in goals_canceling); else the
  // goal SUCCEEDED and the cancel says ERROR_GOAL_TERMINATED (3).
  {
    nav2::ComputePathToPose_SendGoal_Request req;
    req.goal_id(uuid(12));
    req.goal(g);
    action_msgs::srv::CancelGoal_Request creq;
    creq.goal_info().goal_id(uuid(12));
    const auto s_goal = send_goal.send(req);
    nav2::ComputePathToPose_SendGoal_Response rep;
    const bool accepted = s_goal && send_goal.wait_reply(*s_goal, rep) && rep.accepted();
    action_msgs::srv::CancelGoal_Response crep2;
    const bool canceled_reply = cancel.call(creq, crep2);
    nav2::ComputePathToPose_GetResult_Request rr;
    rr.goal_id(uuid(12));
    nav2::ComputePathToPose_GetResult_Response res;
    const bool got = get_result.call(rr, res);
    const bool canceled = crep2.return_code() == 0 && crep2.goals_canceling().size() == 1 &&
                          crep2.goals_canceling()[0].goal_id().uuid() == uuid(12).uuid() && res.status() == 5;
    const bool finished_first = crep2.return_code() == 3 && res.status() == 4;
    check(accepted && canceled_reply && got && (canceled || finished_first),
          std::string("a goal canceled right after it was sent: ") + (canceled ? "CANCELED"
                                                                      : finished_first
                                                                          ? "it had SUCCEEDED (ERROR_GOAL_TERMINATED)"
                                                                          : "inconsistent"));
  }

  std::printf("rmw_style_action_client: %d failure(s)\n", failures);
  return failures == 0 ? 0 : 1;
}
