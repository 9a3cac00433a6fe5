# Depth post-processing (librealsense's filters) and compressedDepth images:
# where the stack uses OpenCV (core, imgproc, imgcodecs; not planner_core).
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(m core imgproc imgcodecs)
  find_library(OPENCV_${m}_LIBRARY opencv_${m} REQUIRED)
endforeach()
add_library(alphanav_depth_filters STATIC src/compressed_depth.cpp src/depth_filters.cpp)
target_include_directories(alphanav_depth_filters PUBLIC include)
target_include_directories(alphanav_depth_filters SYSTEM PRIVATE ${OPENCV_INCLUDE_DIR})
target_link_libraries(alphanav_depth_filters
  PUBLIC alphanav_costmap_2d
  PRIVATE ${OPENCV_core_LIBRARY} ${OPENCV_imgproc_LIBRARY} ${OPENCV_imgcodecs_LIBRARY} alphanav_warnings)
