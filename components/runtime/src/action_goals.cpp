#include "alphanav/runtime/action_goals.hpp"

#include <algorithm>

namespace alphanav::runtime {

std::string goal_id_text(const GoalId& id) {
  static const char* kHex = "0123456789abcdef";
  std::string s;
  s.reserve(32);
  for (const std::uint8_t b : id) {
    s.push_back(kHex[b >> 4]);
    s.push_back(kHex[b & 15]);
  }
  return s;
}

const char* goal_state_name(GoalState s) {
  switch (s) {
    case GoalState::kUnknown:
      return "UNKNOWN";
    case GoalState::kAccepted:
      return "ACCEPTED";
    case GoalState::kExecuting:
      return "EXECUTING";
    case GoalState::kCanceling:
      return "CANCELING";
    case GoalState::kSucceeded:
      return "SUCCEEDED";
    case GoalState::kCanceled:
      return "CANCELED";
    case GoalState::kAborted:
      return "ABORTED";
  }
  return "INVALID";
}

bool is_active(GoalState s) {
  return s == GoalState::kAccepted || s == GoalState::kExecuting || s == GoalState::kCanceling;
}

bool is_cancelable(GoalState s) {
  return s == GoalState::kAccepted || s == GoalState::kExecuting;
}

namespace {
const char* event_name(GoalEvent e) {
  switch (e) {
    case GoalEvent::kExecute:
      return "execute";
    case GoalEvent::kCancel:
      return "cancel";
    case GoalEvent::kSucceed:
      return "succeed";
    case GoalEvent::kAbort:
      return "abort";
    case GoalEvent::kCanceled:
      return "canceled";
  }
  return "?";
}

// rcl_action's goal_state_machine.c; kUnknown: no arrow.
GoalState next_state(GoalState s, GoalEvent e) {
  switch (e) {
    case GoalEvent::kExecute:
      return s == GoalState::kAccepted ? GoalState::kExecuting : GoalState::kUnknown;
    case GoalEvent::kCancel:
      return is_cancelable(s) ? GoalState::kCanceling : GoalState::kUnknown;
    case GoalEvent::kSucceed:
      return s == GoalState::kExecuting || s == GoalState::kCanceling ? GoalState::kSucceeded : GoalState::kUnknown;
    case GoalEvent::kAbort:
      return s == GoalState::kExecuting || s == GoalState::kCanceling ? GoalState::kAborted : GoalState::kUnknown;
    case GoalEvent::kCanceled:
      return s == GoalState::kCanceling ? GoalState::kCanceled : GoalState::kUnknown;
  }
  return GoalState::kUnknown;
}
}  // namespace

bool ActionGoals::accept(const GoalId& id, std::int64_t now_ns) {
  if (find(id) != nullptr) return false;
  goals_.push_back({id, now_ns, GoalState::kAccepted, 0});
  return true;
}

ActionGoals::Goal* ActionGoals::find_mutable(const GoalId& id) {
  for (Goal& g : goals_)
    if (g.id == id) return &g;
  return nullptr;
}

const ActionGoals::Goal* ActionGoals::find(const GoalId& id) const {
  for (const Goal& g : goals_)
    if (g.id == id) return &g;
  return nullptr;
}

GoalState ActionGoals::state(const GoalId& id) const {
  const Goal* g = find(id);
  return g != nullptr ? g->state : GoalState::kUnknown;
}

GoalState ActionGoals::apply(const GoalId& id, GoalEvent event, std::int64_t now_ns) {
  Goal* g = find_mutable(id);
  if (g == nullptr) throw std::out_of_range("goal " + goal_id_text(id) + " is not held");
  const GoalState next = next_state(g->state, event);
  if (next == GoalState::kUnknown)
    throw InvalidGoalTransition(std::string("goal ") + goal_id_text(id) + ": no transition '" + event_name(event) +
                                "' from " + goal_state_name(g->state));
  g->state = next;
  if (!is_active(next)) g->finished_ns = now_ns;
  return next;
}

ActionGoals::CancelOutcome ActionGoals::cancel(const GoalId& id, std::int64_t stamp_ns,
                                               const std::function<bool(const Goal&)>& accept_cancel,
                                               std::int64_t now_ns) {
  CancelOutcome out;
  const bool by_id = std::any_of(id.begin(), id.end(), [](std::uint8_t b) { return b != 0; });
  std::vector<Goal*> candidates;
  if (by_id) {
    Goal* g = find_mutable(id);
    if (g == nullptr && stamp_ns == 0) {
      out.code = CancelCode::kUnknownGoalId;
      return out;
    }
    if (g != nullptr && !is_cancelable(g->state) && stamp_ns == 0) {
      out.code = CancelCode::kGoalTerminated;
      return out;
    }
    if (g != nullptr && is_cancelable(g->state)) candidates.push_back(g);
  }
  if (!by_id || stamp_ns != 0)
    for (Goal& g : goals_)
      if (is_cancelable(g.state) && (!by_id || g.id != id) && (stamp_ns == 0 ? !by_id : g.accepted_ns <= stamp_ns))
        candidates.push_back(&g);
  for (Goal* g : candidates)
    if (accept_cancel(*g)) {
      apply(g->id, GoalEvent::kCancel, now_ns);
      out.canceling.push_back(*g);
    }
  if (!candidates.empty() && out.canceling.empty()) out.code = CancelCode::kRejected;
  return out;
}

std::vector<GoalId> ActionGoals::expire(std::int64_t now_ns, std::int64_t timeout_ns) {
  std::vector<GoalId> gone;
  if (timeout_ns < 0) return gone;
  goals_.erase(std::remove_if(goals_.begin(), goals_.end(),
                              [&](const Goal& g) {
                                const bool old = !is_active(g.state) && g.finished_ns <= now_ns - timeout_ns;
                                if (old) gone.push_back(g.id);
                                return old;
                              }),
               goals_.end());
  return gone;
}

}  // namespace alphanav::runtime
