// The goals of one action server, as rcl_action keeps them (goal_state_machine.c,
// action_server.c): each goal's state, the cancel policy of
// action_msgs/srv/CancelGoal, and the expiry of finished goals. Plain data, no
// DDS: ActionServer (action_server.hpp) puts it on the wire.
//
//   ACCEPTED ─execute→ EXECUTING ─succeed→ SUCCEEDED
//      │                 │  └────abort──→ ABORTED
//      └──cancel──→ CANCELING ─canceled→ CANCELED   (also succeed/abort)
//
// ACCEPTED and EXECUTING can be canceled; a goal is active until one of the
// three terminal states. Only finished goals expire, result_timeout after
// they finished (Jazzy's rule; Humble counted from acceptance).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace alphanav::runtime {

/// unique_identifier_msgs/UUID's 16 bytes.
using GoalId = std::array<std::uint8_t, 16>;
/// "0123…" (32 hex digits), for messages.
std::string goal_id_text(const GoalId& id);

/// action_msgs/GoalStatus' values.
enum class GoalState : std::int8_t {
  kUnknown = 0,
  kAccepted = 1,
  kExecuting = 2,
  kCanceling = 3,
  kSucceeded = 4,
  kCanceled = 5,
  kAborted = 6,
};
const char* goal_state_name(GoalState s);
bool is_active(GoalState s);
bool is_cancelable(GoalState s);

enum class GoalEvent { kExecute, kCancel, kSucceed, kAbort, kCanceled };

/// A transition the state machine has no arrow for (aborting a goal that
/// already succeeded): a bug in the server, named with both states.
class InvalidGoalTransition : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// CancelGoal_Response's return codes.
enum class CancelCode : std::int8_t { kNone = 0, kRejected = 1, kUnknownGoalId = 2, kGoalTerminated = 3 };

class ActionGoals {
 public:
  struct Goal {
    GoalId id;
    std::int64_t accepted_ns;  ///< [ns] node time the server accepted it (GoalInfo.stamp)
    GoalState state;
    std::int64_t finished_ns;  ///< [ns] node time it reached a terminal state (0 while active)
  };
  struct CancelOutcome {
    CancelCode code = CancelCode::kNone;
    std::vector<Goal> canceling;  ///< the goals that went to CANCELING (GoalInfo of each)
  };

  /// Holds a new goal in ACCEPTED, stamped `now_ns`. False, holding nothing
  /// new, when a goal with this id is held already (rcl refuses the duplicate).
  bool accept(const GoalId& id, std::int64_t now_ns);
  /// Moves goal `id` by `event` at `now_ns`. Throws InvalidGoalTransition
  /// for an arrow the state machine lacks, std::out_of_range for an id not held.
  GoalState apply(const GoalId& id, GoalEvent event, std::int64_t now_ns);
  /// The goal's state; kUnknown when not held (never accepted, or expired).
  GoalState state(const GoalId& id) const;
  const Goal* find(const GoalId& id) const;

  /// A CancelGoal request: `id` (all zero: none) and `stamp_ns` (0: none), as
  /// the request's goal_info. Each cancelable candidate is offered to
  /// `accept_cancel`; those it accepts go to CANCELING. The code is rcl's:
  /// unknown id / id of a finished goal (with no stamp) → kUnknownGoalId /
  /// kGoalTerminated; candidates all refused → kRejected; else kNone.
  CancelOutcome cancel(const GoalId& id, std::int64_t stamp_ns, const std::function<bool(const Goal&)>& accept_cancel,
                       std::int64_t now_ns);
  /// Forgets the finished goals that finished at or before now_ns −
  /// timeout_ns (timeout_ns < 0: never); returns their ids.
  std::vector<GoalId> expire(std::int64_t now_ns, std::int64_t timeout_ns);
  /// Every held goal, oldest accepted first: the status array's content.
  const std::vector<Goal>& goals() const { return goals_; }

 private:
  Goal* find_mutable(const GoalId& id);
  std::vector<Goal> goals_;  // few at a time: a vector, scanned
};

}  // namespace alphanav::runtime
