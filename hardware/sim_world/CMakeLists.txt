# The simulated world and its D435 twin: a 2.5D height map on planning's grid,
# exact depth rendering through costmap_2d's camera model, and the accuracy of a
# costmap against the true world. What the simulator and the tests see instead of
# a room and a RealSense.
add_library(alphanav_sim_world STATIC
  src/height_map.cpp
  src/map_accuracy.cpp
)
target_include_directories(alphanav_sim_world PUBLIC include)
target_link_libraries(alphanav_sim_world PUBLIC alphanav_costmap_2d PRIVATE alphanav_warnings)
set_target_properties(alphanav_sim_world PROPERTIES POSITION_INDEPENDENT_CODE ON)
