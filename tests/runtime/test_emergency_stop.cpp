#include <catch2/catch.hpp>
#include <memory>
#include <stdexcept>
#include <vector>

#include "alphanav/runtime/emergency_stop.hpp"

using namespace alphanav::runtime;

TEST_CASE("emergency stops: every registered stop runs, in registration order, while its handle lives") {
  std::vector<int> ran;
  auto a = std::make_unique<EmergencyStop>("a", [&] { ran.push_back(1); });
  EmergencyStop failing("b", [] { throw std::runtime_error("line busy"); });
  auto c = std::make_unique<EmergencyStop>("c", [&] { ran.push_back(3); });
  CHECK(run_emergency_stops("test") == 2);  // b threw: logged, the others still ran
  CHECK(ran == std::vector<int>{1, 3});
  a.reset();
  ran.clear();
  CHECK(run_emergency_stops("test") == 1);
  CHECK(ran == std::vector<int>{3});
  c.reset();
  ran.clear();
  CHECK(run_emergency_stops("test") == 0);
  CHECK(ran.empty());
}
