cmake_minimum_required(VERSION 3.22)
project(alphanav VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ALPHANAV_BUILD_TESTS "Build the Catch2 test suite" ON)
option(ALPHANAV_TSAN "Build with ThreadSanitizer" OFF)
option(ALPHANAV_FUZZ "Build the libFuzzer targets in fuzz/ (clang; scripts/fuzz.sh)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(ALPHANAV_TSAN)
  add_compile_options(-fsanitize=thread -g)
  add_link_options(-fsanitize=thread)
endif()

find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

# Warnings for our own code; generated code gets none (see idl/).
add_library(alphanav_warnings INTERFACE)
target_compile_options(alphanav_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "aarch64|arm64")
  # GCC's note that the pair-passing ABI changed in GCC 10: about other compilers' objects, not ours.
  target_compile_options(alphanav_warnings INTERFACE -Wno-psabi)
endif()

add_subdirectory(idl)
add_subdirectory(planner_core)
add_subdirectory(hardware)
add_subdirectory(components)
add_subdirectory(fuzz)

if(ALPHANAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The dependency arrows point one way: planning depends on nothing of ours, costmap
# building on planning's grid, the simulated world on both; checked here so that a
# stray target_link_libraries fails the configure step instead of eroding the layers.
function(alphanav_allow_deps target)
  get_target_property(libs ${target} LINK_LIBRARIES)
  foreach(lib IN LISTS libs)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" lib "${lib}")
    if(lib MATCHES "^alphanav_" AND NOT lib STREQUAL "alphanav_warnings" AND NOT lib IN_LIST ARGN)
      message(FATAL_ERROR "${target} must not depend on ${lib} (allowed: ${ARGN})")
    endif()
  endforeach()
endfunction()
alphanav_allow_deps(alphanav_planner_core)
alphanav_allow_deps(alphanav_costmap_2d alphanav_planner_core)
alphanav_allow_deps(alphanav_sim_world alphanav_costmap_2d alphanav_planner_core)
alphanav_allow_deps(alphanav_map_io alphanav_planner_core)
