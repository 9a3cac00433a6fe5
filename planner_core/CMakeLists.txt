# The planner core: pure C++17 (STL + Eigen), no DDS, no OpenCV. Everything hard and fast lives here and is tested without DDS.
add_library(alphanav_planner_core STATIC
  src/costmap.cpp
  src/inflation.cpp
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
  src/depth_image.cpp
  src/obstacle_layer.cpp
  src/costmap_layers.cpp
  src/height_map.cpp
  src/map_accuracy.cpp
)
find_package(Eigen3 REQUIRED NO_MODULE)
target_include_directories(alphanav_planner_core PUBLIC include)
target_link_libraries(alphanav_planner_core PUBLIC Eigen3::Eigen)
target_compile_features(alphanav_planner_core PUBLIC cxx_std_17)
set_target_properties(alphanav_planner_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(alphanav_planner_core PRIVATE alphanav_warnings)
# D* Lite relies on one double per exact cost (equal costs, equal bits); a
# fused multiply-add at some call sites and not others would break that on
# targets with FMA (aarch64).
target_compile_options(alphanav_planner_core PRIVATE -ffp-contract=off)
