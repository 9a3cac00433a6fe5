// Where the shared benchmark data lives; tests that need it skip (with a
// message) when it is absent.
#pragma once

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

inline std::string shared_path(const std::string& rel) {
  return std::string(ALPHANAV_SHARED_DIR) + "/" + rel;
}

#define REQUIRE_SHARED(rel)                                              \
  do {                                                                   \
    if (!std::filesystem::exists(shared_path(rel))) {                    \
      WARN("skipped: shared data " << shared_path(rel) << " is absent"); \
      return;                                                            \
    }                                                                    \
  } while (0)
