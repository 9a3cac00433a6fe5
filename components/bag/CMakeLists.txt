# ROS 2 bags in rosbag2's MCAP layout (a folder, its .mcap and metadata.yaml). No DDS.
add_library(alphanav_bag STATIC src/bag.cpp)
target_include_directories(alphanav_bag PUBLIC include)
target_link_libraries(alphanav_bag PUBLIC alphanav_mcap PRIVATE yaml-cpp alphanav_warnings)
