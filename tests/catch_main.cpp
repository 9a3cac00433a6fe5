// Catch2's main, with one safety net: a test run by hand (not through
// scripts/test.sh) still keeps DDS on loopback.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <cstdlib>

int main(int argc, char* argv[]) {
  setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST", 0);
  return Catch::Session().run(argc, argv);
}
