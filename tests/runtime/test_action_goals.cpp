// An action server's goal bookkeeping against rcl_action's rules: the state
// machine's arrows (and the lack of others), CancelGoal's four request forms
// and return codes, and the expiry of finished goals only.
#include <catch2/catch.hpp>

#include "alphanav/runtime/action_goals.hpp"

using namespace alphanav::runtime;

namespace {
GoalId id_of(std::uint8_t n) {
  GoalId id{};
  id[15] = n;
  return id;
}
const auto accept_all = [](const ActionGoals::Goal&) { return true; };
}  // namespace

TEST_CASE("goals move along rcl_action's arrows and nowhere else") {
  ActionGoals goals;
  REQUIRE(goals.accept(id_of(1), 100));
  CHECK_FALSE(goals.accept(id_of(1), 200));  // a duplicate id is refused
  CHECK(goals.goals().size() == 1);
  CHECK(goals.state(id_of(1)) == GoalState::kAccepted);
  CHECK(goals.state(id_of(9)) == GoalState::kUnknown);
  // ACCEPTED cannot finish without executing first.
  CHECK_THROWS_AS(goals.apply(id_of(1), GoalEvent::kSucceed, 150), InvalidGoalTransition);
  CHECK_THROWS_WITH(goals.apply(id_of(1), GoalEvent::kAbort, 150),
                    Catch::Contains("abort") && Catch::Contains("ACCEPTED"));
  CHECK(goals.apply(id_of(1), GoalEvent::kExecute, 150) == GoalState::kExecuting);
  CHECK(goals.find(id_of(1))->finished_ns == 0);
  CHECK(goals.apply(id_of(1), GoalEvent::kSucceed, 300) == GoalState::kSucceeded);
  CHECK(goals.find(id_of(1))->finished_ns == 300);
  CHECK(goals.find(id_of(1))->accepted_ns == 100);
  for (const GoalEvent e :
       {GoalEvent::kExecute, GoalEvent::kCancel, GoalEvent::kSucceed, GoalEvent::kAbort, GoalEvent::kCanceled})
    CHECK_THROWS_AS(goals.apply(id_of(1), e, 400), InvalidGoalTransition);
  CHECK_THROWS_AS(goals.apply(id_of(7), GoalEvent::kExecute, 400), std::out_of_range);
  // CANCELING ends in CANCELED, or still succeeds or aborts.
  for (const auto& [end, state] :
       {std::pair{GoalEvent::kCanceled, GoalState::kCanceled}, std::pair{GoalEvent::kSucceed, GoalState::kSucceeded},
        std::pair{GoalEvent::kAbort, GoalState::kAborted}}) {
    ActionGoals g;
    g.accept(id_of(2), 0);
    g.apply(id_of(2), GoalEvent::kExecute, 0);
    CHECK(g.apply(id_of(2), GoalEvent::kCancel, 1) == GoalState::kCanceling);
    CHECK_THROWS_AS(g.apply(id_of(2), GoalEvent::kCancel, 1), InvalidGoalTransition);
    CHECK(is_active(GoalState::kCanceling));
    CHECK(g.apply(id_of(2), end, 2) == state);
    CHECK_FALSE(is_active(state));
  }
  CHECK(goal_id_text(id_of(0xab)) == "000000000000000000000000000000ab");
}

TEST_CASE("CancelGoal: one goal, all goals, all before a stamp, and the return codes") {
  ActionGoals goals;
  for (std::uint8_t n = 1; n <= 4; ++n) {
    goals.accept(id_of(n), n * 100);
    goals.apply(id_of(n), GoalEvent::kExecute, n * 100);
  }
  goals.apply(id_of(4), GoalEvent::kAbort, 450);  // finished

  SECTION("by id") {
    auto r = goals.cancel(id_of(2), 0, accept_all, 500);
    CHECK(r.code == CancelCode::kNone);
    REQUIRE(r.canceling.size() == 1);
    CHECK(r.canceling[0].id == id_of(2));
    CHECK(r.canceling[0].accepted_ns == 200);
    CHECK(goals.state(id_of(2)) == GoalState::kCanceling);
    CHECK(goals.state(id_of(1)) == GoalState::kExecuting);
    CHECK(goals.cancel(id_of(9), 0, accept_all, 500).code == CancelCode::kUnknownGoalId);
    CHECK(goals.cancel(id_of(4), 0, accept_all, 500).code == CancelCode::kGoalTerminated);
    // Already canceling: not cancelable again, so terminated in rcl's terms.
    CHECK(goals.cancel(id_of(2), 0, accept_all, 500).code == CancelCode::kGoalTerminated);
  }
  SECTION("all (zero id, zero stamp)") {
    auto r = goals.cancel(GoalId{}, 0, accept_all, 500);
    CHECK(r.code == CancelCode::kNone);
    CHECK(r.canceling.size() == 3);
    CHECK(goals.state(id_of(4)) == GoalState::kAborted);
  }
  SECTION("all accepted at or before a stamp, with or without an id") {
    auto r = goals.cancel(GoalId{}, 200, accept_all, 500);
    CHECK(r.canceling.size() == 2);
    CHECK(goals.state(id_of(3)) == GoalState::kExecuting);
    ActionGoals more = goals;
    auto r2 = more.cancel(id_of(3), 100, accept_all, 500);  // goal 3, and goal 1 (already canceling: skipped)
    CHECK(r2.code == CancelCode::kNone);
    REQUIRE(r2.canceling.size() == 1);
    CHECK(r2.canceling[0].id == id_of(3));
    // Nothing matches: still no error, as rcl.
    CHECK(goals.cancel(GoalId{}, 50, accept_all, 500).code == CancelCode::kNone);
  }
  SECTION("the server refuses: rejected, and nothing changes") {
    auto r = goals.cancel(
        GoalId{}, 0, [](const ActionGoals::Goal&) { return false; }, 500);
    CHECK(r.code == CancelCode::kRejected);
    CHECK(r.canceling.empty());
    CHECK(goals.state(id_of(1)) == GoalState::kExecuting);
  }
}

TEST_CASE("only finished goals expire, result_timeout after they finished") {
  ActionGoals goals;
  goals.accept(id_of(1), 0);
  goals.apply(id_of(1), GoalEvent::kExecute, 0);
  goals.accept(id_of(2), 10);
  goals.apply(id_of(2), GoalEvent::kExecute, 10);
  goals.apply(id_of(2), GoalEvent::kSucceed, 1000);
  CHECK(goals.expire(1500, 1000).empty());   // finished 500 ago
  CHECK(goals.expire(1000000, -1).empty());  // a negative timeout: never
  const auto gone = goals.expire(2000, 1000);
  REQUIRE(gone.size() == 1);
  CHECK(gone[0] == id_of(2));
  CHECK(goals.state(id_of(2)) == GoalState::kUnknown);
  CHECK(goals.expire(1000000000, 1).empty());  // the active goal never expires
  CHECK(goals.state(id_of(1)) == GoalState::kExecuting);
}
