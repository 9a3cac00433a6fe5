# tf2-style transform buffer (latest transform per frame, chained lookups).
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(alphanav_tf_buffer STATIC src/transform_buffer.cpp)
target_include_directories(alphanav_tf_buffer PUBLIC include)
target_link_libraries(alphanav_tf_buffer PUBLIC alphanav_msgs Eigen3::Eigen PRIVATE alphanav_warnings)
