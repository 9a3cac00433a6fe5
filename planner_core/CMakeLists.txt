# Planning: the costmap grid, the cost model, the planners (A*, Dijkstra, D* Lite)
# and the replanning policy. Pure C++17 on the STL alone: no DDS, no Eigen, no file
# formats. Everything else of ours depends on it, it on nothing of ours.
add_library(alphanav_planner_core STATIC
  src/grid_geometry.cpp
  src/costmap.cpp
  src/planner.cpp
  src/astar.cpp
  src/dstar_lite.cpp
  src/dstar_lite_exact_costs.cpp
  src/dstar_lite_field.cpp
  src/dstar_lite_deferred_changes.cpp
  src/dstar_lite_field_path.cpp
  src/dstar_lite_guided.cpp
  src/replanning_policy.cpp
  src/snapshot_history.cpp
)
target_include_directories(alphanav_planner_core PUBLIC include)
target_compile_features(alphanav_planner_core PUBLIC cxx_std_17)
set_target_properties(alphanav_planner_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(alphanav_planner_core PRIVATE alphanav_warnings)
# D* Lite relies on one double per exact cost (equal costs, equal bits); a
# fused multiply-add at some call sites and not others would break that on
# targets with FMA (aarch64).
target_compile_options(alphanav_planner_core PRIVATE -ffp-contract=off)
