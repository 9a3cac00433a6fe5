// The Foxglove server's transport: a websocketpp server on asio (as
// foxglove_bridge), one I/O thread, and the built-in page over plain HTTP on
// the same port. It knows frames and connections, not the protocol's
// meaning: the component gets each client's messages through Handlers (on
// the I/O thread) and queues frames with send() from any thread. Each
// client's frames wait in a bounded SendQueue and go out as the socket takes
// them, so a slow client loses old message data instead of growing memory
// or blocking the caller.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "alphanav/foxglove/send_queue.hpp"

namespace alphanav::components::foxglove_server {

using ClientId = std::uint64_t;

/// listen(): `address` is not an IP address (the port may still be fine).
class BadAddress : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct HttpResponse {
  int status = 200;
  std::string content_type;
  std::string body;
};

struct WebSocketOptions {
  std::string address = "127.0.0.1";
  std::uint16_t port = 8765;                  ///< 0: any free port (see port())
  std::vector<std::string> subprotocols;      ///< accepted names, preferred first
  std::size_t send_buffer_limit = 10u << 20;  ///< [bytes] queued per client
  std::size_t max_message_size = 16u << 20;   ///< [bytes] a client's message
  std::chrono::milliseconds idle_check{100};  ///< how often run_for() checks its deadline
};

struct WebSocketHandlers {
  std::function<void(ClientId, const std::string& remote)> on_open;
  std::function<void(ClientId)> on_close;
  std::function<void(ClientId, std::string&& text)> on_text;
  std::function<void(ClientId, std::string&& bytes)> on_binary;
  /// GET requests that are not WebSocket upgrades; nullopt: 404.
  std::function<std::optional<HttpResponse>(const std::string& path)> on_http;
  /// Transport events worth a log line (a refused handshake, a closed slow client).
  std::function<void(const std::string&)> on_warning;
};

class WebSocketServer {
 public:
  WebSocketServer(WebSocketOptions options, WebSocketHandlers handlers);
  ~WebSocketServer();
  WebSocketServer(const WebSocketServer&) = delete;
  WebSocketServer& operator=(const WebSocketServer&) = delete;

  /// Binds and listens. Throws std::runtime_error naming address and port.
  void listen();
  /// The bound port (the chosen one when options.port was 0).
  std::uint16_t port() const;
  /// Runs the I/O loop for about `span` (call it in a loop from one thread).
  void run_for(std::chrono::milliseconds span);
  /// Stops listening, closes every client and lets the closes go out
  /// (bounded by `grace`); from the I/O thread's owner after its last run_for.
  void shutdown(std::chrono::milliseconds grace);

  /// Queues `frame` for `client` (any thread). A client that has stopped
  /// reading while its control frames pile up is closed.
  void send(ClientId client, foxglove::Frame frame);
  /// Withdraws `client`'s queued frames tagged `tag` (any thread).
  void drop_queued(ClientId client, std::uint64_t tag);
  /// Closes `client` with a reason (any thread).
  void close(ClientId client, const std::string& reason);
  std::size_t client_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace alphanav::components::foxglove_server
