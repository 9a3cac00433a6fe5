# Depth post-processing (librealsense's filters, on OpenCV's core) and
# compressedDepth images (their PNG through map_io's libpng: Debian's
# imgcodecs would bring GDAL into the robot's image).
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(m core imgproc)
  find_library(OPENCV_${m}_LIBRARY opencv_${m} REQUIRED)
endforeach()
add_library(alphanav_depth_filters STATIC src/compressed_depth.cpp src/depth_filters.cpp)
target_include_directories(alphanav_depth_filters PUBLIC include)
target_include_directories(alphanav_depth_filters SYSTEM PRIVATE ${OPENCV_INCLUDE_DIR})
# The filters' per-pixel selects only vectorize when comparisons may not trap;
# nothing here reads floating-point exception flags.
target_compile_options(alphanav_depth_filters PRIVATE -fno-trapping-math)
target_link_libraries(alphanav_depth_filters
  PUBLIC alphanav_costmap_2d
  PRIVATE alphanav_map_io ${OPENCV_core_LIBRARY} ${OPENCV_imgproc_LIBRARY} alphanav_warnings)
