// The replanning policy after a failed request: whatever the error, the next
// valid request must be answered as a fresh policy would answer it (the same
// path, cost and, for a plan from scratch, the same expansions), and a repair
// after that as a fresh policy's repair.
#include <catch2/catch.hpp>

#include "alphanav/planner_core/astar.hpp"
#include "alphanav/planner_core/replanning_policy.hpp"

using namespace alphanav::planner_core;

namespace {

// 100×100, a wall at x = 50 with its only gap in the top row (y = 99).
Costmap walled_map() {
  Costmap m(100, 100, 0.05);
  for (int y = 0; y < 99; ++y) m.at({50, y}) = cost::kLethal;
  return m;
}

// The five cells around (96, 0) that close it in (it is on the bottom edge).
void box_in(Costmap& m, std::uint8_t value) {
  for (const Cell c : {Cell{95, 0}, Cell{97, 0}, Cell{95, 1}, Cell{96, 1}, Cell{97, 1}}) m.at(c) = value;
}

PolicyConfig config(Algorithm a) {
  PolicyConfig c;
  c.algorithm = a;
  return c;
}

void check_same(const PolicyResult& got, const PolicyResult& want) {
  CHECK(got.stats.error == ErrorCode::kNone);
  CHECK(got.stats.error_message == want.stats.error_message);
  CHECK(got.stats.reason == want.stats.reason);
  CHECK(got.stats.guided == want.stats.guided);
  CHECK(got.stats.fallback == want.stats.fallback);
  CHECK(got.path.cells == want.path.cells);
  CHECK(got.path.cost == want.path.cost);
  CHECK(got.stats.expanded == want.stats.expanded);
  CHECK(got.stats.updated == want.stats.updated);
}

// `policy` (after its error) and a fresh one, given the same requests: a plan
// from scratch on `map`, then a change that only raises costs (a guided repair
// for D* Lite), then one that lowers them again (D* Lite's own repair).
void check_recovers(ReplanningPolicy& policy, Costmap map, Cell start, Cell goal) {
  ReplanningPolicy fresh(policy.config());
  const PolicyResult want = fresh.request(map, start, goal);
  REQUIRE(want.stats.error == ErrorCode::kNone);
  REQUIRE(want.stats.reason == Reason::kInitial);
  {
    INFO("the plan from scratch after the error");
    check_same(policy.request(map, start, goal), want);
  }
  for (int y = 20; y < 80; ++y) map.at({70, y}) = cost::kLethal;
  {
    INFO("a repair of raised costs after the error");
    const PolicyResult w = fresh.request(map, start, goal);
    REQUIRE(w.stats.reason == Reason::kReplan);
    check_same(policy.request(map, start, goal), w);
  }
  for (int y = 20; y < 80; ++y) map.at({70, y}) = cost::kFree;
  {
    INFO("a repair of lowered costs after the error");
    const PolicyResult w = fresh.request(map, start, goal);
    REQUIRE(w.stats.reason == Reason::kReplan);
    check_same(policy.request(map, start, goal), w);
  }
}

}  // namespace

TEMPLATE_TEST_CASE_SIG("the policy recovers after no path", "", ((Algorithm A), A), Algorithm::kDStarLite,
                       Algorithm::kAStar, Algorithm::kDijkstra) {
  // The reproduction: a robot boxed in once must drive again after.
  const Cell goal{99, 0};
  for (const bool guided : {true, false}) {
    PolicyConfig c = config(A);
    c.guided_repair = guided;
    ReplanningPolicy policy(c);
    INFO("guided repair " << guided);
    Costmap m = walled_map();
    REQUIRE(policy.request(m, {96, 0}, goal).stats.error == ErrorCode::kNone);
    box_in(m, cost::kLethal);
    const PolicyResult boxed = policy.request(m, {96, 0}, goal);
    REQUIRE(boxed.stats.reason == Reason::kError);
    REQUIRE(boxed.stats.error == ErrorCode::kNoPath);
    CHECK(boxed.path.cells.empty());
    box_in(m, cost::kFree);
    check_recovers(policy, m, {0, 0}, goal);
  }
}

TEST_CASE("the policy recovers after a timeout") {
  // A search cap the first plan fits in and the detour after the change does
  // not: the guided search runs out of its budget, the new plan out of the cap.
  PolicyConfig c = config(Algorithm::kDStarLite);
  c.limits.max_expansions = 3000;
  ReplanningPolicy policy(c);
  Costmap m = walled_map();
  const Cell goal{99, 0};
  REQUIRE(policy.request(m, {0, 0}, {40, 0}).stats.error == ErrorCode::kNone);
  for (int y = 0; y < 99; ++y) m.at({20, y}) = cost::kLethal;  // the way round: by the top row and back
  const PolicyResult over = policy.request(m, {0, 0}, {40, 0});
  REQUIRE(over.stats.reason == Reason::kError);
  REQUIRE(over.stats.error == ErrorCode::kTimeout);
  // From the other side of the wall: within the cap for a fresh policy.
  check_recovers(policy, walled_map(), {96, 0}, goal);
}

TEMPLATE_TEST_CASE_SIG("a request's cancel check stops its search, and the policy recovers", "", ((Algorithm A), A),
                       Algorithm::kDStarLite, Algorithm::kAStar) {
  ReplanningPolicy policy(config(A));
  Costmap m = walled_map();
  REQUIRE(policy.request(m, {0, 0}, {40, 0}).stats.error == ErrorCode::kNone);
  for (int y = 0; y < 99; ++y) m.at({20, y}) = cost::kLethal;  // a repair that must search
  const CancelCheck cancel = [] { return true; };
  const PolicyResult stopped = policy.request(m, {0, 0}, {40, 0}, 0.0, nullptr, &cancel);
  REQUIRE(stopped.stats.reason == Reason::kError);
  CHECK(stopped.stats.error == ErrorCode::kCancelled);
  CHECK(stopped.path.cells.empty());
  // The check is this request's alone: the next ones plan as a fresh policy's.
  check_recovers(policy, walled_map(), {96, 0}, {99, 0});
}

TEMPLATE_TEST_CASE_SIG("the policy recovers after the goal became occupied", "", ((Algorithm A), A),
                       Algorithm::kDStarLite, Algorithm::kAStar) {
  ReplanningPolicy policy(config(A));
  Costmap m = walled_map();
  const Cell goal{99, 0};
  REQUIRE(policy.request(m, {0, 0}, goal).stats.error == ErrorCode::kNone);
  m.at(goal) = cost::kLethal;
  const PolicyResult occupied = policy.request(m, {0, 0}, goal);
  REQUIRE(occupied.stats.reason == Reason::kError);
  REQUIRE(occupied.stats.error == ErrorCode::kGoalOccupied);
  m.at(goal) = cost::kFree;
  check_recovers(policy, m, {0, 0}, goal);
}

TEST_CASE("after reset() the policy plans as a fresh one") {
  ReplanningPolicy policy(config(Algorithm::kDStarLite));
  Costmap m = walled_map();
  const Cell goal{99, 0};
  REQUIRE(policy.request(m, {96, 0}, goal).stats.error == ErrorCode::kNone);
  box_in(m, 200);  // a repair leaves the field changed
  REQUIRE(policy.request(m, {96, 0}, goal).stats.reason == Reason::kReplan);
  policy.reset();
  box_in(m, cost::kFree);
  check_recovers(policy, m, {0, 0}, goal);
}
