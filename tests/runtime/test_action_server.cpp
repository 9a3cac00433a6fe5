// ActionServer over DDS against a client built from the runtime's own service
// clients and a transient-local status reader (the wire as rclcpp_action's
// client uses it), with the goals ended when the test says: get_result held
// until the goal ends, the status array on each change, cancel, and the
// result forgotten result_timeout after the goal finished.
#include <catch2/catch.hpp>

#include <action_msgs/msg/GoalStatusArray.h>
#include <action_msgs/srv/CancelGoal.h>
#include <nav2_msgs/action/ComputePathToPose.h>

#include <atomic>
#include <future>
#include <mutex>
#include <vector>

#include "../support/wait_until.hpp"
#include "alphanav/runtime/node.hpp"

using namespace alphanav::runtime;
using namespace std::chrono_literals;
using alphanav::test::wait_until;
using Action = nav2_msgs::action::ComputePathToPose;

namespace {

GoalId id_of(std::uint8_t n) {
  GoalId id{};
  id[0] = 0x42;
  id[15] = n;
  return id;
}

// The server's node: goals accepted and left EXECUTING until the test ends them.
struct ServerNode {
  Node node{{"action_test_server", "/", {}, {}, nullptr}};
  std::mutex m;
  std::vector<GoalId> executing;
  std::unique_ptr<ActionServer<Action>> server;
  bool refuse_cancel = false;
  explicit ServerNode(double result_timeout) {
    server = node.create_action_server<Action>(
        "ast/compute_path_to_pose",
        {[](const GoalId&, const Action::Goal& g) { return g.planner_id() != "refuse"; },
         [this](const GoalId& id, const Action::Goal&) {
           std::lock_guard<std::mutex> lock(m);
           executing.push_back(id);
         },
         [this](const GoalId&) { return !refuse_cancel; }},
        result_timeout);
    node.start();
  }
  ~ServerNode() { node.stop(); }
  // Runs `f` on the server's strand (where the server's methods must run) and waits for it.
  void on_strand(std::function<void()> f) {
    std::promise<void> done;
    node.post([&] {
      f();
      done.set_value();
    });
    done.get_future().wait();
  }
  bool executed(const GoalId& id) {
    return wait_until(
        [&] {
          std::lock_guard<std::mutex> lock(m);
          return std::find(executing.begin(), executing.end(), id) != executing.end();
        },
        60s);
  }
};

struct ClientNode {
  std::shared_ptr<Context> peer = std::make_shared<Context>();
  Node node{{"action_test_client", "/", {}, {}, peer}};
  std::shared_ptr<Client<Action::SendGoal>> send_goal =
      node.create_client<Action::SendGoal>("/ast/compute_path_to_pose/_action/send_goal");
  std::shared_ptr<Client<Action::GetResult>> get_result =
      node.create_client<Action::GetResult>("/ast/compute_path_to_pose/_action/get_result");
  std::shared_ptr<Client<action_msgs::srv::CancelGoal>> cancel =
      node.create_client<action_msgs::srv::CancelGoal>("/ast/compute_path_to_pose/_action/cancel_goal");
  std::mutex m;
  std::vector<action_msgs::msg::GoalStatusArray> statuses;
  std::shared_ptr<Subscription<action_msgs::msg::GoalStatusArray>> status =
      node.create_subscription<action_msgs::msg::GoalStatusArray>("/ast/compute_path_to_pose/_action/status",
                                                                  QoS().keep_last(1).transient_local(),
                                                                  [this](const action_msgs::msg::GoalStatusArray& a) {
                                                                    std::lock_guard<std::mutex> lock(m);
                                                                    statuses.push_back(a);
                                                                  });
  ClientNode() {
    node.start();
    REQUIRE(send_goal->wait_for_service(60000ms));
    REQUIRE(get_result->wait_for_service(60000ms));
    REQUIRE(cancel->wait_for_service(60000ms));
  }
  ~ClientNode() { node.stop(); }
  Action::SendGoal::Response send(const GoalId& id, const std::string& planner_id = "") {
    Action::SendGoal::Request r;
    r.goal_id(to_uuid(id));
    r.goal().planner_id(planner_id);
    return send_goal->call(r, 60000ms);
  }
  std::future<Action::GetResult::Response> result(const GoalId& id) {
    Action::GetResult::Request r;
    r.goal_id(to_uuid(id));
    return get_result->async_send_request(r, std::chrono::seconds(120));
  }
  // Whether some status array received says goal `id` is in `state`.
  bool saw(const GoalId& id, GoalState state) {
    return wait_until(
        [&] {
          std::lock_guard<std::mutex> lock(m);
          for (const auto& a : statuses)
            for (const auto& s : a.status_list())
              if (to_goal_id(s.goal_info().goal_id()) == id && s.status() == static_cast<std::int8_t>(state))
                return true;
          return false;
        },
        60s);
  }
};

}  // namespace

TEST_CASE("ActionServer: get_result waits for the goal to end, and the status says each state") {
  ServerNode server(900.0);
  ClientNode client;
  const auto accepted = client.send(id_of(1));
  REQUIRE(accepted.accepted());
  CHECK(accepted.stamp().sec() > 0);              // stamped with the server's clock
  CHECK_FALSE(client.send(id_of(1)).accepted());  // a duplicate id
  CHECK_FALSE(client.send(id_of(2), "refuse").accepted());
  REQUIRE(server.executed(id_of(1)));
  CHECK(client.saw(id_of(1), GoalState::kExecuting));
  auto pending = client.result(id_of(1));
  // Not answered while the goal runs: the server holds the reply.
  CHECK(pending.wait_for(300ms) == std::future_status::timeout);
  Action::Result r;
  r.error_msg("done");
  server.on_strand([&] { server.server->succeed(id_of(1), r); });
  REQUIRE(pending.wait_for(60s) == std::future_status::ready);
  const auto got = pending.get();
  CHECK(got.status() == static_cast<std::int8_t>(GoalState::kSucceeded));
  CHECK(got.result().error_msg() == "done");
  CHECK(client.saw(id_of(1), GoalState::kSucceeded));
  // Asked again after the end: answered at once from the kept result.
  auto again = client.result(id_of(1));
  REQUIRE(again.wait_for(60s) == std::future_status::ready);
  CHECK(again.get().status() == static_cast<std::int8_t>(GoalState::kSucceeded));
  // A goal the server never accepted: UNKNOWN at once.
  auto unknown = client.result(id_of(2));
  REQUIRE(unknown.wait_for(60s) == std::future_status::ready);
  CHECK(unknown.get().status() == static_cast<std::int8_t>(GoalState::kUnknown));
}

TEST_CASE("ActionServer: a cancel goes through CANCELING to CANCELED, or is rejected") {
  ServerNode server(900.0);
  ClientNode client;
  REQUIRE(client.send(id_of(3)).accepted());
  REQUIRE(client.send(id_of(4)).accepted());
  REQUIRE(server.executed(id_of(4)));
  server.on_strand([&] { server.refuse_cancel = true; });
  action_msgs::srv::CancelGoal::Request all;                    // zero id, zero stamp: every goal
  CHECK(client.cancel->call(all, 60000ms).return_code() == 1);  // ERROR_REJECTED
  server.on_strand([&] { server.refuse_cancel = false; });
  action_msgs::srv::CancelGoal::Request one;
  one.goal_info().goal_id(to_uuid(id_of(3)));
  const auto res = client.cancel->call(one, 60000ms);
  CHECK(res.return_code() == 0);
  REQUIRE(res.goals_canceling().size() == 1);
  CHECK(to_goal_id(res.goals_canceling()[0].goal_id()) == id_of(3));
  CHECK(client.saw(id_of(3), GoalState::kCanceling));
  auto pending = client.result(id_of(3));
  server.on_strand([&] {
    CHECK(server.server->state(id_of(3)) == GoalState::kCanceling);
    server.server->canceled(id_of(3), {});
    server.server->abort(id_of(4), {});
  });
  REQUIRE(pending.wait_for(60s) == std::future_status::ready);
  CHECK(pending.get().status() == static_cast<std::int8_t>(GoalState::kCanceled));
  CHECK(client.saw(id_of(4), GoalState::kAborted));
  CHECK(client.cancel->call(one, 60000ms).return_code() == 3);  // ERROR_GOAL_TERMINATED
}

TEST_CASE("ActionServer: a finished goal's result is forgotten result_timeout after it finished") {
  ServerNode server(0.2);  // [s]
  ClientNode client;
  REQUIRE(client.send(id_of(5)).accepted());
  REQUIRE(server.executed(id_of(5)));
  // Running far longer than the timeout: an active goal never expires.
  std::this_thread::sleep_for(500ms);  // the condition is the absence of expiry: time must pass
  server.on_strand([&] { CHECK(server.server->state(id_of(5)) == GoalState::kExecuting); });
  server.on_strand([&] { server.server->succeed(id_of(5), {}); });
  CHECK(wait_until(
      [&] {
        GoalState s = GoalState::kSucceeded;
        server.on_strand([&] { s = server.server->state(id_of(5)); });
        return s == GoalState::kUnknown;
      },
      60s));
  auto gone = client.result(id_of(5));
  REQUIRE(gone.wait_for(60s) == std::future_status::ready);
  CHECK(gone.get().status() == static_cast<std::int8_t>(GoalState::kUnknown));
}
