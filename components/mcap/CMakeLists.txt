# MCAP files (mcap.dev/spec): the container of ROS 2 bags. Pure: no DDS; zstd
# and lz4 from Debian (libzstd-dev, liblz4-dev).
find_path(ZSTD_INCLUDE_DIR zstd.h REQUIRED)
find_library(ZSTD_LIBRARY zstd REQUIRED)
find_path(LZ4_INCLUDE_DIR lz4frame.h REQUIRED)
find_library(LZ4_LIBRARY lz4 REQUIRED)

add_library(alphanav_mcap STATIC
  src/compression.cpp
  src/crc32.cpp
  src/reader.cpp
  src/writer.cpp
)
target_include_directories(alphanav_mcap PUBLIC include PRIVATE ${ZSTD_INCLUDE_DIR} ${LZ4_INCLUDE_DIR})
target_link_libraries(alphanav_mcap PRIVATE ${ZSTD_LIBRARY} ${LZ4_LIBRARY} alphanav_warnings)
