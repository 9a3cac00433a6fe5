# The foxglove_server component's transport (websocketpp on standalone asio,
# header-only, as foxglove_bridge) and its built-in page, compiled in.
find_path(WEBSOCKETPP_INCLUDE_DIR websocketpp/server.hpp REQUIRED)
find_path(ASIO_INCLUDE_DIR asio.hpp REQUIRED)

set(page_cpp "${CMAKE_CURRENT_BINARY_DIR}/page_data.cpp")
add_custom_command(
  OUTPUT "${page_cpp}"
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/page/index.html -DOUT=${page_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  DEPENDS page/index.html embed_page.cmake
  COMMENT "Embedding the live-view page"
  VERBATIM)

add_library(alphanav_foxglove_transport STATIC websocket_server.cpp "${page_cpp}")
target_include_directories(alphanav_foxglove_transport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(alphanav_foxglove_transport SYSTEM PRIVATE ${WEBSOCKETPP_INCLUDE_DIR} ${ASIO_INCLUDE_DIR})
target_compile_definitions(alphanav_foxglove_transport PRIVATE ASIO_STANDALONE _WEBSOCKETPP_CPP11_STL_)
target_link_libraries(alphanav_foxglove_transport PUBLIC alphanav_foxglove Threads::Threads PRIVATE alphanav_warnings)
