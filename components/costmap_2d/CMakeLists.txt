# Costmap building: depth images back-projected through a pinhole camera, the
# obstacle layer, static + obstacle layers combined as Nav2's, and Nav2's
# inflation. Pure C++17 + Eigen on planning's grid (no DDS, no file formats);
# the costmap_builder component adapts it to topics.
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(alphanav_costmap_2d STATIC
  src/camera_model.cpp
  src/depth_image.cpp
  src/obstacle_layer.cpp
  src/costmap_layers.cpp
  src/inflation.cpp
)
target_include_directories(alphanav_costmap_2d PUBLIC include)
target_link_libraries(alphanav_costmap_2d PUBLIC alphanav_planner_core Eigen3::Eigen PRIVATE alphanav_warnings)
set_target_properties(alphanav_costmap_2d PROPERTIES POSITION_INDEPENDENT_CODE ON)
