# Map files (map_server YAML + PGM, Moving AI) → planner_core costmaps. Outside
# planner_core, which stays free of file formats and yaml-cpp.
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
add_library(alphanav_map_io STATIC
  src/pgm.cpp
  src/map_yaml.cpp
  src/movingai.cpp
  src/scenarios.cpp
  src/png_writer.cpp
  src/png16.cpp
  src/camera_info_yaml.cpp
)
target_include_directories(alphanav_map_io PUBLIC include)
target_link_libraries(alphanav_map_io PUBLIC alphanav_planner_core PRIVATE yaml-cpp PNG::PNG alphanav_warnings)
