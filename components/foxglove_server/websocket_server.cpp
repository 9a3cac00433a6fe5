#include "websocket_server.hpp"

#include <websocketpp/config/asio_no_tls.hpp>  // standalone asio: ASIO_STANDALONE comes from CMakeLists.txt
#include <websocketpp/server.hpp>

#include <map>
#include <mutex>
#include <stdexcept>

namespace alphanav::components::foxglove_server {
namespace {

using Server = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;

// What one client may have in websocketpp's own buffer at a time; the rest
// waits in its SendQueue, where old message data can still be dropped.
constexpr std::size_t kInFlightBytes = 1u << 20;
constexpr std::chrono::milliseconds kRetryMin{2}, kRetryMax{100};

}  // namespace

struct WebSocketServer::Impl {
  struct Session {
    Hdl hdl;
    foxglove::SendQueue queue;
    bool flush_scheduled = false;
    bool closing = false;  // over its hard limit: a close is on its way, nothing more is queued
    std::chrono::milliseconds retry = kRetryMin;
    std::unique_ptr<asio::steady_timer> timer;
  };

  WebSocketOptions options;
  WebSocketHandlers handlers;
  asio::io_context io;
  Server server;
  mutable std::mutex mutex;  // guards sessions, ids, next_id
  std::map<ClientId, Session> sessions;
  std::map<Hdl, ClientId, std::owner_less<Hdl>> ids;
  ClientId next_id = 1;

  void warn(const std::string& text) const {
    if (handlers.on_warning) handlers.on_warning(text);
  }

  // A handler's exception must not unwind through asio (it would end the I/O thread).
  template <class F>
  void guarded(const char* what, F&& f) {
    try {
      f();
    } catch (const std::exception& e) {
      warn(std::string(what) + ": " + e.what());
    }
  }

  bool validate(Hdl hdl) {
    auto con = server.get_con_from_hdl(hdl);
    const auto& offered = con->get_requested_subprotocols();
    for (const auto& name : options.subprotocols)
      for (const auto& o : offered)
        if (o == name) {
          con->select_subprotocol(name);
          return true;
        }
    std::string list;
    for (const auto& o : offered) list += (list.empty() ? "" : ", ") + o;
    warn("refused a WebSocket client from " + con->get_remote_endpoint() + ": it offers subprotocols [" + list +
         "], this server speaks " + options.subprotocols.front());
    con->set_status(websocketpp::http::status_code::bad_request);
    return false;
  }

  void opened(Hdl hdl) {
    ClientId id;
    {
      std::lock_guard<std::mutex> lock(mutex);
      id = next_id++;
      sessions.emplace(id, Session{hdl, foxglove::SendQueue(options.send_buffer_limit), false, false, kRetryMin,
                                   std::make_unique<asio::steady_timer>(io)});
      ids[hdl] = id;
    }
    const std::string remote = server.get_con_from_hdl(hdl)->get_remote_endpoint();
    guarded("open", [&] {
      if (handlers.on_open) handlers.on_open(id, remote);
    });
  }

  void closed(Hdl hdl) {
    ClientId id = 0;
    {
      std::lock_guard<std::mutex> lock(mutex);
      auto it = ids.find(hdl);
      if (it == ids.end()) return;  // a handshake that failed: never opened
      id = it->second;
      ids.erase(it);
      sessions.erase(id);
    }
    guarded("close", [&] {
      if (handlers.on_close) handlers.on_close(id);
    });
  }

  void message(Hdl hdl, Server::message_ptr msg) {
    ClientId id = 0;
    {
      std::lock_guard<std::mutex> lock(mutex);
      auto it = ids.find(hdl);
      if (it == ids.end()) return;
      id = it->second;
    }
    std::string payload;
    payload.swap(msg->get_raw_payload());
    if (msg->get_opcode() == websocketpp::frame::opcode::text) {
      guarded("text message", [&] {
        if (handlers.on_text) handlers.on_text(id, std::move(payload));
      });
    } else {
      guarded("binary message", [&] {
        if (handlers.on_binary) handlers.on_binary(id, std::move(payload));
      });
    }
  }

  void http(Hdl hdl) {
    auto con = server.get_con_from_hdl(hdl);
    std::string path = con->get_resource();
    if (const auto q = path.find('?'); q != std::string::npos) path.resize(q);
    std::optional<HttpResponse> r;
    guarded("http", [&] {
      if (handlers.on_http) r = handlers.on_http(path);
    });
    if (!r) r = HttpResponse{404, "text/plain; charset=utf-8", "not found: " + path + "\n"};
    con->set_status(static_cast<websocketpp::http::status_code::value>(r->status));
    con->replace_header("Content-Type", r->content_type);
    con->replace_header("Cache-Control", "no-cache");
    // websocketpp ends the connection after one response: say so, or a
    // keep-alive client sends its next request into the closing socket.
    con->replace_header("Connection", "close");
    con->set_body(r->body);
  }

  // On the I/O thread: hands queued frames to websocketpp while its buffer
  // has room; retries later (backing off) when the client is slow.
  void flush(ClientId id) {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = sessions.find(id);
    if (it == sessions.end()) return;
    Session& s = it->second;
    websocketpp::lib::error_code ec;
    auto con = server.get_con_from_hdl(s.hdl, ec);
    if (ec || con->get_state() != websocketpp::session::state::open) {
      s.flush_scheduled = false;
      return;
    }
    bool sent = false;
    while (!s.queue.empty() && con->get_buffered_amount() < kInFlightBytes) {
      foxglove::Frame f = *s.queue.pop();
      auto msg = con->get_message(f.binary ? websocketpp::frame::opcode::binary : websocketpp::frame::opcode::text, 0);
      msg->get_raw_payload().swap(f.bytes);
      if (const auto error = con->send(msg)) {
        if (error == websocketpp::error::make_error_code(websocketpp::error::invalid_state)) break;  // closing
        warn("a frame for client " + std::to_string(id) + " was not sent: " + error.message());
        continue;
      }
      sent = true;
    }
    if (s.queue.empty()) {
      s.flush_scheduled = false;
      s.retry = kRetryMin;
      return;
    }
    s.retry = sent ? kRetryMin : std::min(kRetryMax, s.retry * 2);
    s.timer->expires_after(s.retry);
    s.timer->async_wait([this, id](const asio::error_code& e) {
      if (!e) flush(id);
    });
  }
};

WebSocketServer::WebSocketServer(WebSocketOptions options, WebSocketHandlers handlers)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  impl_->handlers = std::move(handlers);
  if (impl_->options.subprotocols.empty()) throw std::invalid_argument("WebSocketServer: no subprotocol to accept");
  Server& s = impl_->server;
  s.clear_access_channels(websocketpp::log::alevel::all);
  s.clear_error_channels(websocketpp::log::elevel::all);
  s.init_asio(&impl_->io);
  s.set_reuse_addr(true);
  s.set_max_message_size(impl_->options.max_message_size);
  Impl* impl = impl_.get();
  s.set_validate_handler([impl](Hdl h) { return impl->validate(h); });
  s.set_open_handler([impl](Hdl h) { impl->opened(h); });
  s.set_close_handler([impl](Hdl h) { impl->closed(h); });
  s.set_fail_handler([impl](Hdl h) { impl->closed(h); });
  s.set_message_handler([impl](Hdl h, Server::message_ptr m) { impl->message(h, std::move(m)); });
  s.set_http_handler([impl](Hdl h) { impl->http(h); });
}

WebSocketServer::~WebSocketServer() {
  impl_->io.stop();
}

void WebSocketServer::listen() {
  asio::error_code ec;
  const auto address = asio::ip::make_address(impl_->options.address, ec);
  const std::string where = impl_->options.address + ":" + std::to_string(impl_->options.port);
  if (ec) throw BadAddress("'" + impl_->options.address + "' is not an IP address: " + ec.message());
  impl_->server.listen(asio::ip::tcp::endpoint(address, impl_->options.port), ec);
  if (ec) throw std::runtime_error("cannot listen on " + where + ": " + ec.message());
  impl_->server.start_accept(ec);
  if (ec) throw std::runtime_error("cannot accept on " + where + ": " + ec.message());
}

std::uint16_t WebSocketServer::port() const {
  asio::error_code ec;
  const auto ep = impl_->server.get_local_endpoint(ec);
  return ec ? 0 : ep.port();
}

void WebSocketServer::run_for(std::chrono::milliseconds span) {
  if (impl_->io.stopped()) impl_->io.restart();
  impl_->io.run_for(span);
}

void WebSocketServer::shutdown(std::chrono::milliseconds grace) {
  websocketpp::lib::error_code ec;
  if (impl_->server.is_listening()) impl_->server.stop_listening(ec);
  std::vector<Hdl> open;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    for (const auto& [id, s] : impl_->sessions) open.push_back(s.hdl);
  }
  for (const auto& h : open) impl_->server.close(h, websocketpp::close::status::going_away, "server stopping", ec);
  const auto until = std::chrono::steady_clock::now() + grace;
  while (client_count() > 0 && std::chrono::steady_clock::now() < until) run_for(std::chrono::milliseconds(10));
  impl_->io.stop();
}

void WebSocketServer::send(ClientId client, foxglove::Frame frame) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  auto it = impl_->sessions.find(client);
  if (it == impl_->sessions.end()) return;  // gone meanwhile
  Impl::Session& s = it->second;
  if (s.closing) return;
  if (!s.queue.push(std::move(frame))) {
    s.closing = true;
    const Hdl h = s.hdl;
    Impl* impl = impl_.get();
    asio::post(impl->io, [impl, h, client] {
      websocketpp::lib::error_code ec;
      impl->warn("closing client " + std::to_string(client) + ": it does not read (send queue over its limit)");
      impl->server.close(h, websocketpp::close::status::policy_violation, "not reading: send queue full", ec);
    });
    return;
  }
  if (s.flush_scheduled) return;
  s.flush_scheduled = true;
  Impl* impl = impl_.get();
  asio::post(impl->io, [impl, client] { impl->flush(client); });
}

void WebSocketServer::drop_queued(ClientId client, std::uint64_t tag) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (auto it = impl_->sessions.find(client); it != impl_->sessions.end()) it->second.queue.drop_tagged(tag);
}

void WebSocketServer::close(ClientId client, const std::string& reason) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  auto it = impl_->sessions.find(client);
  if (it == impl_->sessions.end()) return;
  const Hdl h = it->second.hdl;
  Impl* impl = impl_.get();
  asio::post(impl->io, [impl, h, reason] {
    websocketpp::lib::error_code ec;
    impl->server.close(h, websocketpp::close::status::policy_violation, reason, ec);
  });
}

std::size_t WebSocketServer::client_count() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->sessions.size();
}

}  // namespace alphanav::components::foxglove_server
