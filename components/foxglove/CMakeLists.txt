# The Foxglove WebSocket protocol as values and bytes, and a client's bounded
# send queue: no socket, no DDS (the foxglove_server component adapts them).
add_library(alphanav_foxglove STATIC
  src/client_messages.cpp
  src/send_queue.cpp
  src/server_messages.cpp
)
target_include_directories(alphanav_foxglove PUBLIC include)
target_link_libraries(alphanav_foxglove PUBLIC alphanav_json PRIVATE alphanav_warnings)
