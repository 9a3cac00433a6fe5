// foxglove_server: the robot live in Foxglove, Lichtblick or a browser,
// without ROS 2 — the Foxglove WebSocket protocol (as foxglove_bridge speaks
// it) over the DDS graph, and a built-in page on the same port.
//
// - Offers every topic the graph has a writer of, whose type our IDL knows,
//   as a channel (cdr payloads, ros2msg schemas from msgs/type_schema.hpp);
//   withdraws it when its last writer goes. Each subscribed channel is one
//   serialized DDS reader, whatever the number of clients; messages go to
//   each client's bounded queue (websocket_server.hpp), never blocking DDS.
// - clientPublish: topics in client_topic_whitelist only (goal_pose,
//   initialpose, cmd_vel by default), for types we have; a message that is
//   not its type is refused with a status.
// - services: the graph's services of our types, called with the client's
//   request bytes; parameters: read through the nodes' get/list_parameters.
// - time: node time, when it is not wall time (a scaled simulation, use_sim_time).
//
// Its DDS endpoints live in a participant of their own: a bridge subscribes
// to everything, and the other nodes of its process should not pay for that
// in their participant's matching. All protocol state is on the node's
// strand; the WebSocket I/O runs on the node's worker.
#include <rcl_interfaces/srv/GetParameters.h>
#include <rcl_interfaces/srv/ListParameters.h>

#include <algorithm>
#include <map>
#include <memory>
#include <random>
#include <set>

#include "alphanav/foxglove/protocol.hpp"
#include "alphanav/msgs/type_schema.hpp"
#include "alphanav/runtime/component.hpp"
#include "alphanav/runtime/names.hpp"
#include "alphanav/runtime/ros_distro.hpp"
#include "foxglove_server_params.hpp"
#include "page.hpp"
#include "websocket_server.hpp"

namespace alphanav::components {
namespace {

namespace fg = alphanav::foxglove;
using foxglove_server::ClientId;
using foxglove_server::FoxgloveServerParams;

// "geometry_msgs/msg/PoseStamped", or ROS 1's "geometry_msgs/PoseStamped" that some panels send.
std::string full_type_name(const std::string& name) {
  const auto slash = name.find('/');
  if (slash != std::string::npos && name.find('/', slash + 1) == std::string::npos)
    return name.substr(0, slash) + "/msg" + name.substr(slash);
  return name;
}

fg::ParameterValue to_protocol_value(const rcl_interfaces::msg::ParameterValue& v) {
  switch (v.type()) {
    case 1:
      return v.bool_value();
    case 2:
      return static_cast<std::int64_t>(v.integer_value());
    case 3:
      return v.double_value();
    case 4:
      return v.string_value();
    case 5:
      return std::vector<std::uint8_t>(v.byte_array_value().begin(), v.byte_array_value().end());
    case 6:
      return std::vector<bool>(v.bool_array_value().begin(), v.bool_array_value().end());
    case 7:
      return std::vector<std::int64_t>(v.integer_array_value().begin(), v.integer_array_value().end());
    case 8:
      return v.double_array_value();
    case 9:
      return v.string_array_value();
    default:
      return std::monostate{};
  }
}

std::string session_id() {
  std::random_device rd;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%08x%08x", rd(), rd());
  return buf;
}

fg::Frame text(std::string s) {
  return {std::move(s), false, false};
}

}  // namespace

class FoxgloveServer : public runtime::Node {
 public:
  explicit FoxgloveServer(runtime::NodeOptions options)
      : Node(runtime::with_own_context(std::move(options))),
        params_(foxglove_server::declare_foxglove_server_params(parameters().scope())),
        topic_patterns_(
            foxglove_server::compile_patterns(parameters().scope(), "topic_whitelist", params_.topic_whitelist)),
        service_patterns_(
            foxglove_server::compile_patterns(parameters().scope(), "service_whitelist", params_.service_whitelist)),
        client_topic_patterns_(foxglove_server::compile_patterns(parameters().scope(), "client_topic_whitelist",
                                                                 params_.client_topic_whitelist)),
        session_id_(session_id()) {
    foxglove_server::WebSocketOptions o;
    o.address = params_.address;
    o.port = static_cast<std::uint16_t>(params_.port);
    o.subprotocols = {fg::kSubprotocolV1, fg::kSubprotocolSdk};
    o.send_buffer_limit = static_cast<std::size_t>(params_.send_buffer_limit);
    o.max_message_size = static_cast<std::size_t>(params_.max_message_size);
    ws_ = std::make_unique<foxglove_server::WebSocketServer>(std::move(o), handlers());
    try {
      ws_->listen();
    } catch (const foxglove_server::BadAddress& e) {
      throw parameters().invalid("address", e.what());
    } catch (const std::exception& e) {
      throw parameters().invalid("port", e.what());
    }
    logger().info("Foxglove WebSocket server on ws://" + params_.address + ":" + std::to_string(ws_->port()) +
                  " (the page: http://" + params_.address + ":" + std::to_string(ws_->port()) + "/)");
    create_worker("websocket", [this](runtime::StopToken& stop) {
      while (!stop.stop_requested()) ws_->run_for(std::chrono::milliseconds(100));
      ws_->shutdown(std::chrono::milliseconds(500));
    });
    graph_timer_ =
        create_wall_timer(std::chrono::duration<double>(params_.graph_update_period), [this] { refresh_graph(); });
    if (has(fg::capability::kTime))
      time_timer_ = create_wall_timer(std::chrono::duration<double>(params_.time_period), [this] { send_time(); });
  }

  ~FoxgloveServer() override { stop(); }

 private:
  struct TopicChannel {
    fg::Channel channel;
    std::string dds_type;
    runtime::QoS qos;
    std::shared_ptr<runtime::SerializedSubscription> reader;  // while someone subscribes
    std::map<ClientId, std::uint32_t> subscribers;            // client → its subscription id
  };
  struct ServiceEntry {
    fg::Service service;
    std::string request_dds, response_dds;
    std::shared_ptr<runtime::SerializedClient> client;  // made at the first call
  };
  struct ClientPublication {
    std::string topic, type;
    std::shared_ptr<runtime::SerializedPublisher> publisher;
  };
  struct ClientState {
    std::map<std::uint32_t, std::uint32_t> subscriptions;     // subscription id → channel id
    std::map<std::uint32_t, ClientPublication> publications;  // client channel id → writer
    bool time = false;  // its serverInfo said "time": only then may it get Time messages
  };
  struct ParameterNode {
    std::shared_ptr<runtime::Client<rcl_interfaces::srv::ListParameters>> list;
    std::shared_ptr<runtime::Client<rcl_interfaces::srv::GetParameters>> get;
  };

  bool has(const std::string& capability) const {
    return std::find(params_.capabilities.begin(), params_.capabilities.end(), capability) !=
           params_.capabilities.end();
  }

  // ------------------------------------------------------------ transport (I/O thread)

  foxglove_server::WebSocketHandlers handlers() {
    foxglove_server::WebSocketHandlers h;
    h.on_open = [this](ClientId id, const std::string& remote) { post([this, id, remote] { opened(id, remote); }); };
    h.on_close = [this](ClientId id) {
      forget_backlog(id);
      post([this, id] { closed(id); });
    };
    h.on_text = [this](ClientId id, std::string&& text_message) {
      if (!admit(id)) return;
      try {
        auto msg = std::make_shared<fg::ClientText>(fg::parse_client_text(text_message));
        post([this, id, msg] {
          std::visit([&](auto& m) { handle(id, m); }, *msg);
          done(id);
        });
      } catch (const fg::ProtocolError& e) {
        done(id);
        refuse(id, e.what());
      }
    };
    h.on_binary = [this](ClientId id, std::string&& bytes) {
      if (!admit(id)) return;
      try {
        auto frame = std::make_shared<std::string>(std::move(bytes));
        auto msg = fg::parse_client_binary(*frame);  // views into *frame, which the task keeps
        post([this, id, frame, msg] {
          std::visit([&](const auto& m) { handle(id, m); }, msg);
          done(id);
        });
      } catch (const fg::ProtocolError& e) {
        done(id);
        refuse(id, e.what());
      }
    };
    h.on_http = [](const std::string& path) -> std::optional<foxglove_server::HttpResponse> {
      if (path == "/" || path == "/index.html")
        return foxglove_server::HttpResponse{200, "text/html; charset=utf-8",
                                             std::string(foxglove_server::page_html())};
      return std::nullopt;
    };
    h.on_warning = [this](const std::string& w) { logger().warn(w); };
    return h;
  }

  // A client's messages waiting for the strand, bounded as its send queue is:
  // one that sends faster than they are handled is closed, not queued without end.
  bool admit(ClientId id) {
    std::lock_guard<std::mutex> lock(backlog_mutex_);
    if (++backlog_[id] <= kMaxBacklog) return true;
    --backlog_[id];
    ws_->close(id, "too many messages waiting to be handled");
    return false;
  }
  void done(ClientId id) {
    std::lock_guard<std::mutex> lock(backlog_mutex_);
    if (auto it = backlog_.find(id); it != backlog_.end() && it->second > 0) --it->second;
  }
  void forget_backlog(ClientId id) {
    std::lock_guard<std::mutex> lock(backlog_mutex_);
    backlog_.erase(id);
  }

  // A client's message the protocol does not allow: it is told why (and the
  // log says so, throttled); the connection stays.
  void refuse(ClientId id, const std::string& why, fg::StatusLevel level = fg::StatusLevel::kError) {
    ws_->send(id, text(fg::status_json(level, why)));
    refused_log_.log(logger(), runtime::LogLevel::Warn, std::to_string(id),
                     "client " + std::to_string(id) + ": " + why);
  }

  // ------------------------------------------------------------ clients (strand)

  void opened(ClientId id, const std::string& remote) {
    clients_[id];
    logger().info("client " + std::to_string(id) + " connected from " + remote + " (" +
                  std::to_string(clients_.size()) + " now)");
    fg::ServerInfo info;
    info.name = "alphanav " + fqn();
    info.capabilities = params_.capabilities;
    if (!time_differs())
      info.capabilities.erase(std::remove(info.capabilities.begin(), info.capabilities.end(), fg::capability::kTime),
                              info.capabilities.end());
    info.supported_encodings = {"cdr"};
    info.metadata = {{"ROS_DISTRO", runtime::ros_distro().name}};
    info.session_id = session_id_;
    ws_->send(id, text(fg::server_info_json(info)));
    clients_[id].time =
        std::find(info.capabilities.begin(), info.capabilities.end(), fg::capability::kTime) != info.capabilities.end();
    // The spec: at least one advertise, even with no channel yet.
    std::vector<fg::Channel> channels;
    for (const auto& [cid, c] : channels_) channels.push_back(c.channel);
    ws_->send(id, text(fg::advertise_json(channels)));
    if (has(fg::capability::kServices)) {
      std::vector<fg::Service> services;
      for (const auto& [sid, s] : services_) services.push_back(s.service);
      if (!services.empty()) ws_->send(id, text(fg::advertise_services_json(services)));
    }
  }

  void closed(ClientId id) {
    auto it = clients_.find(id);
    if (it == clients_.end()) return;
    for (const auto& [sub, channel] : it->second.subscriptions) drop_subscriber(channel, id);
    clients_.erase(it);
    logger().info("client " + std::to_string(id) + " disconnected (" + std::to_string(clients_.size()) + " left)");
  }

  void handle(ClientId id, const fg::Subscribe& m) {
    auto found = clients_.find(id);
    if (found == clients_.end()) return;  // closed while this waited
    auto& client = found->second;
    for (const auto& item : m.subscriptions) {
      auto ch = channels_.find(item.channel_id);
      if (ch == channels_.end()) {
        refuse(id, "subscribe: no channel " + std::to_string(item.channel_id) + " (unadvertised, or never advertised)",
               fg::StatusLevel::kWarning);
        continue;
      }
      if (client.subscriptions.count(item.id) != 0) {
        refuse(id, "subscribe: subscription id " + std::to_string(item.id) + " is in use");
        continue;
      }
      if (ch->second.subscribers.count(id) != 0) {
        refuse(id, "subscribe: already subscribed to channel " + std::to_string(item.channel_id) + " (" +
                       ch->second.channel.topic + ")");
        continue;
      }
      client.subscriptions[item.id] = item.channel_id;
      ch->second.subscribers[id] = item.id;
      if (!ch->second.reader) open_reader(ch->second);
    }
  }

  void handle(ClientId id, const fg::Unsubscribe& m) {
    auto found = clients_.find(id);
    if (found == clients_.end()) return;  // closed while this waited
    auto& client = found->second;
    for (const auto sub : m.subscription_ids) {
      auto it = client.subscriptions.find(sub);
      if (it == client.subscriptions.end()) {
        refuse(id, "unsubscribe: no subscription " + std::to_string(sub), fg::StatusLevel::kWarning);
        continue;
      }
      drop_subscriber(it->second, id);
      client.subscriptions.erase(it);
    }
  }

  void handle(ClientId id, const fg::ClientAdvertise& m) {
    if (!has(fg::capability::kClientPublish)) return refuse(id, "advertise: this server does not offer clientPublish");
    auto found = clients_.find(id);
    if (found == clients_.end()) return;  // closed while this waited
    auto& client = found->second;
    for (const auto& c : m.channels) {
      const std::string topic = c.topic.empty() || c.topic[0] == '/' ? c.topic : "/" + c.topic;
      const std::string type = full_type_name(c.schema_name);
      std::string why;
      if (client.publications.count(c.id) != 0)
        why = "client channel id " + std::to_string(c.id) + " is in use";
      else if (!foxglove_server::matches_any(client_topic_patterns_, topic))
        why = "clients may not publish on " + topic + " (client_topic_whitelist)";
      else if (c.encoding != "cdr")
        why = "encoding '" + c.encoding + "' for " + topic + ": this server takes cdr";
      else if (msgs::type_schema(type) == nullptr)
        why = "type '" + c.schema_name + "' for " + topic + " is not one this server knows";
      if (!why.empty()) {
        refuse(id, "advertise: " + why);
        continue;
      }
      try {
        auto pub = create_serialized_publisher(topic, runtime::dds_type_name(type), runtime::QoS::default_profile());
        client.publications[c.id] = {topic, type, std::move(pub)};
        logger().info("client " + std::to_string(id) + " publishes on " + topic + " (" + type + ")");
      } catch (const std::exception& e) {
        refuse(id, "advertise: " + topic + ": " + e.what());
      }
    }
  }

  void handle(ClientId id, const fg::ClientUnadvertise& m) {
    auto found = clients_.find(id);
    if (found == clients_.end()) return;  // closed while this waited
    auto& client = found->second;
    for (const auto cid : m.channel_ids)
      if (client.publications.erase(cid) == 0)
        refuse(id, "unadvertise: no client channel " + std::to_string(cid), fg::StatusLevel::kWarning);
  }

  void handle(ClientId id, const fg::ClientMessageData& m) {
    auto found = clients_.find(id);
    if (found == clients_.end()) return;  // closed while this waited
    auto& client = found->second;
    auto it = client.publications.find(m.channel_id);
    if (it == client.publications.end())
      return refuse(id, "message data on client channel " + std::to_string(m.channel_id) + ", never advertised");
    runtime::SerializedMessage msg;
    msg.data.assign(m.payload.begin(), m.payload.end());
    if (!it->second.publisher->publish(msg))
      refuse(id, "message data on " + it->second.topic + " (" + std::to_string(m.payload.size()) + " bytes) is not a " +
                     it->second.type + " in CDR; not published");
  }

  void handle(ClientId id, const fg::ServiceCallRequest& m) {
    auto fail = [&](const std::string& why) {
      ws_->send(id, text(fg::service_call_failure_json(m.service_id, m.call_id, why)));
    };
    if (!has(fg::capability::kServices)) return fail("this server does not offer services");
    auto it = services_.find(m.service_id);
    if (it == services_.end()) return fail("no service " + std::to_string(m.service_id));
    if (m.encoding != "cdr") return fail("encoding '" + std::string(m.encoding) + "': this server takes cdr");
    ServiceEntry& s = it->second;
    try {
      if (!s.client) s.client = create_serialized_client(s.service.name, s.request_dds, s.response_dds);
    } catch (const std::exception& e) {
      return fail(s.service.name + ": " + e.what());
    }
    runtime::SerializedMessage request;
    request.data.assign(m.payload.begin(), m.payload.end());
    const std::uint32_t service_id = m.service_id, call_id = m.call_id;
    try {
      s.client->async_send_request(
          request, std::chrono::duration<double>(params_.service_timeout),
          [this, id, service_id, call_id](runtime::SerializedClient::Result&& r) {
            if (r.ok() && r.response.data.empty()) r.message = "the reply could not be serialized";
            if (!r.ok() || r.response.data.empty()) {
              ws_->send(id, text(fg::service_call_failure_json(service_id, call_id, r.message)));
              return;
            }
            const std::string_view payload(reinterpret_cast<const char*>(r.response.data.data()),
                                           r.response.data.size());
            ws_->send(id, {fg::service_call_response_frame(service_id, call_id, "cdr", payload), true, false});
          });
    } catch (const std::invalid_argument& e) {
      fail(s.service.name + ": " + e.what());
    }
  }

  void handle(ClientId id, const fg::GetParameters& m) {
    if (!has(fg::capability::kParameters)) return refuse(id, "getParameters: this server does not offer parameters");
    read_parameters(id, m.names, m.id);
  }

  // Not taken (set them with ros2 param set, or a node's set_parameters
  // service here); the reply is what they are, so a panel shows the truth.
  void handle(ClientId id, const fg::SetParameters& m) {
    refuse(id, "setParameters: not taken by this server (use ros2 param set, or the node's set_parameters service)",
           fg::StatusLevel::kWarning);
    if (has(fg::capability::kParameters)) read_parameters(id, m.names, m.id);
  }

  void handle(ClientId id, const fg::Unsupported& m) {
    refuse(id, m.op + ": not offered by this server", fg::StatusLevel::kWarning);
  }

  // ------------------------------------------------------------ channels (strand)

  void open_reader(TopicChannel& c) {
    const std::uint32_t channel_id = c.channel.id;
    try {
      c.reader = create_serialized_subscription(
          c.channel.topic, c.dds_type, c.qos,
          [this, channel_id](const runtime::SerializedMessage& m, const runtime::MessageInfo&, std::int64_t ns) {
            deliver(channel_id, m, ns);
          });
    } catch (const std::exception& e) {
      logger().error("cannot read " + c.channel.topic + ": " + e.what());
    }
  }

  void deliver(std::uint32_t channel_id, const runtime::SerializedMessage& m, std::int64_t receive_ns) {
    auto it = channels_.find(channel_id);
    if (it == channels_.end()) return;
    const std::string_view payload(reinterpret_cast<const char*>(m.data.data()), m.data.size());
    for (const auto& [client, sub] : it->second.subscribers)
      ws_->send(client, {fg::message_data_frame(sub, static_cast<std::uint64_t>(std::max<std::int64_t>(0, receive_ns)),
                                                payload),
                         true, true, subscription_tag(sub)});
  }

  // Frames of a subscription carry its tag, so that none still queued goes
  // out after it ended (the client may reuse the id for another channel).
  static std::uint64_t subscription_tag(std::uint32_t sub) { return std::uint64_t{sub} + 1; }

  void drop_subscriber(std::uint32_t channel_id, ClientId id) {
    auto it = channels_.find(channel_id);
    if (it == channels_.end()) return;
    if (auto sub = it->second.subscribers.find(id); sub != it->second.subscribers.end())
      ws_->drop_queued(id, subscription_tag(sub->second));
    it->second.subscribers.erase(id);
    if (it->second.subscribers.empty()) it->second.reader.reset();
  }

  void broadcast(const std::string& json) {
    for (const auto& [id, c] : clients_) ws_->send(id, text(json));
  }

  // The graph's topics and services against what is offered: new ones
  // advertised, gone ones withdrawn (and their readers closed).
  void refresh_graph() {
    const auto& graph = context().topic_graph();
    if (graph.version() == graph_version_) return;
    const runtime::TopicGraphSnapshot snap = graph.snapshot();
    graph_version_ = snap.version;

    refresh_topics(runtime::topic_offers(snap, params_.include_hidden));
    const auto all_services = runtime::service_offers(snap, true);
    if (has(fg::capability::kServices)) refresh_services(runtime::service_offers(snap, params_.include_hidden));
    parameter_servers_.clear();
    for (const auto& [name, type] : all_services)
      if (type == "rcl_interfaces/srv/GetParameters" && runtime::has_suffix(name, "/get_parameters"))
        parameter_servers_.insert(name.substr(0, name.size() - std::string("/get_parameters").size()));
    // Clients of nodes gone, once no read waits on them; service clients of services gone, once their calls ended.
    for (auto it = parameter_nodes_.begin(); it != parameter_nodes_.end();) {
      const bool idle = it->second.list->pending_requests() == 0 && it->second.get->pending_requests() == 0;
      it = parameter_servers_.count(it->first) == 0 && idle ? parameter_nodes_.erase(it) : std::next(it);
    }
    retired_clients_.erase(std::remove_if(retired_clients_.begin(), retired_clients_.end(),
                                          [](const auto& c) { return c->pending_requests() == 0; }),
                           retired_clients_.end());
  }
  void refresh_topics(const std::map<std::string, runtime::TopicOffer>& topics) {
    std::vector<std::uint32_t> gone;
    for (auto it = channels_.begin(); it != channels_.end();) {
      const auto t = topics.find(it->second.channel.topic);
      if (t == topics.end() || !t->second.types_agree || t->second.dds_type != it->second.dds_type) {
        gone.push_back(it->first);
        for (const auto& [client, sub] : it->second.subscribers) {
          if (auto c = clients_.find(client); c != clients_.end()) c->second.subscriptions.erase(sub);
          ws_->drop_queued(client, subscription_tag(sub));
        }
        channel_by_topic_.erase(it->second.channel.topic);
        it = channels_.erase(it);
        continue;
      }
      // A writer of another durability or reliability: read as the writers now allow.
      const runtime::QoS qos = runtime::QoS::matching(t->second.all_reliable(), t->second.all_transient_local());
      if (qos.reliability != it->second.qos.reliability || qos.durability != it->second.qos.durability) {
        it->second.qos = qos;
        if (it->second.reader) {
          it->second.reader.reset();
          open_reader(it->second);
        }
      }
      ++it;
    }
    if (!gone.empty()) broadcast(fg::unadvertise_json(gone));
    std::vector<fg::Channel> fresh;
    for (const auto& [topic, o] : topics) {
      if (channel_by_topic_.count(topic) != 0) continue;
      if (!o.types_agree) {
        warn_once(topic, topic + " has writers of several types; not offered");
        continue;
      }
      if (!foxglove_server::matches_any(topic_patterns_, topic)) continue;
      const char* schema = msgs::type_schema(o.ros_type);
      if (schema == nullptr) {
        warn_once(topic, topic + ": no schema for type " + o.ros_type + " (not in our IDL); not offered");
        continue;
      }
      TopicChannel c;
      c.channel.id = next_channel_id_++;
      c.channel.topic = topic;
      c.channel.schema_name = o.ros_type;
      c.channel.schema = schema;
      c.dds_type = o.dds_type;
      c.qos = runtime::QoS::matching(o.all_reliable(), o.all_transient_local());
      fresh.push_back(c.channel);
      channel_by_topic_[topic] = c.channel.id;
      channels_.emplace(c.channel.id, std::move(c));
    }
    if (!fresh.empty()) broadcast(fg::advertise_json(fresh));
  }

  void refresh_services(const std::map<std::string, std::string>& services) {
    std::vector<std::uint32_t> gone;
    for (auto it = services_.begin(); it != services_.end();) {
      if (services.count(it->second.service.name) == 0) {
        gone.push_back(it->first);
        // Its calls still end (server gone, or the timeout) and their callers are told.
        if (it->second.client) retired_clients_.push_back(std::move(it->second.client));
        service_by_name_.erase(it->second.service.name);
        it = services_.erase(it);
      } else {
        ++it;
      }
    }
    if (!gone.empty()) broadcast(fg::unadvertise_services_json(gone));
    std::vector<fg::Service> fresh;
    for (const auto& [name, type] : services) {
      if (service_by_name_.count(name) != 0 || !foxglove_server::matches_any(service_patterns_, name)) continue;
      const char* req = msgs::type_schema(type + "_Request");
      const char* res = msgs::type_schema(type + "_Response");
      if (req == nullptr || res == nullptr) continue;
      ServiceEntry s;
      s.service.id = next_service_id_++;
      s.service.name = name;
      s.service.type = type;
      s.service.request = {"cdr", type + "_Request", "ros2msg", req};
      s.service.response = {"cdr", type + "_Response", "ros2msg", res};
      s.request_dds = runtime::dds_type_name(type + "_Request");
      s.response_dds = runtime::dds_type_name(type + "_Response");
      fresh.push_back(s.service);
      service_by_name_[name] = s.service.id;
      services_.emplace(s.service.id, std::move(s));
    }
    if (!fresh.empty()) broadcast(fg::advertise_services_json(fresh));
  }

  void warn_once(const std::string& key, const std::string& text) {
    if (warned_.insert(key).second) logger().warn(text);
  }

  // ------------------------------------------------------------ time, parameters (strand)

  static bool time_differs() { return runtime::node_clock::time_scale() != 1.0 || runtime::node_clock::following(); }

  void send_time() {
    if (clients_.empty() || !time_differs()) return;
    const std::string frame =
        fg::time_frame(static_cast<std::uint64_t>(std::max<std::int64_t>(0, now().nanoseconds())));
    for (const auto& [id, c] : clients_)
      if (c.time) ws_->send(id, {frame, true, true});
  }

  // One getParameters: the nodes asked of (all nodes with a get_parameters
  // service when no name is given), each read asynchronously; the reply goes
  // when the last has answered or failed.
  struct ParameterRead {
    ClientId client;
    std::string id;
    std::size_t waiting = 0;
    std::vector<fg::Parameter> values;
    std::vector<std::string> failures;
  };

  void read_parameters(ClientId client, const std::vector<std::string>& names, const std::string& id) {
    auto read = std::make_shared<ParameterRead>();
    read->client = client;
    read->id = id;
    std::map<std::string, std::vector<std::string>> by_node;  // node → parameter names (empty: all)
    if (names.empty()) {
      for (const auto& node : parameter_servers_) by_node[node];
    } else {
      for (const auto& n : names) {
        const auto dot = n.find('.');
        if (dot == std::string::npos || dot == 0 || n[0] != '/') {
          read->failures.push_back("'" + n + "' is not /node.parameter");
          continue;
        }
        // Only nodes the graph has: a name from a client never becomes an endpoint of its own.
        const std::string node = n.substr(0, dot);
        if (parameter_servers_.count(node) == 0) {
          read->failures.push_back(n + ": no node " + node + " with a get_parameters service in the graph");
          continue;
        }
        by_node[node].push_back(n.substr(dot + 1));
      }
    }
    read->waiting = by_node.size();
    if (read->waiting == 0) return finish_read(read);
    for (auto& [node, params] : by_node) read_node(read, node, std::move(params));
  }

  // The clients of one node's parameter services, made at its first read
  // (only for nodes in the graph, and dropped with them: refresh_graph).
  ParameterNode& parameter_node(const std::string& node) {
    auto& n = parameter_nodes_[node];
    if (!n.get) {
      n.list = create_client<rcl_interfaces::srv::ListParameters>(node + "/list_parameters");
      n.get = create_client<rcl_interfaces::srv::GetParameters>(node + "/get_parameters");
    }
    return n;
  }

  void read_node(const std::shared_ptr<ParameterRead>& read, const std::string& node, std::vector<std::string> names,
                 bool listed = false) {
    const std::chrono::duration<double> timeout(params_.service_timeout);
    ParameterNode* clients = nullptr;
    try {
      clients = &parameter_node(node);
    } catch (const std::exception& e) {
      return node_failed(read, node, e.what());
    }
    if (names.empty()) {
      if (listed) return node_failed(read, node, "");  // it has none: answered
      rcl_interfaces::srv::ListParameters::Request req;
      req.depth(0);
      clients->list->async_send_request(req, timeout, [this, read, node](auto&& r) {
        if (!r.ok()) return node_failed(read, node, r.message);
        read_node(read, node, r.response.result().names(), true);
      });
      return;
    }
    rcl_interfaces::srv::GetParameters::Request req;
    req.names(names);
    clients->get->async_send_request(req, timeout, [this, read, node, names](auto&& r) {
      if (!r.ok()) return node_failed(read, node, r.message);
      const auto& values = r.response.values();
      for (std::size_t i = 0; i < names.size() && i < values.size(); ++i)
        if (values[i].type() != 0) read->values.push_back({node + "." + names[i], to_protocol_value(values[i])});
      if (--read->waiting == 0) finish_read(read);
    });
  }

  // One node done without values: `why` says what failed ("" when it has no parameters).
  void node_failed(const std::shared_ptr<ParameterRead>& read, const std::string& node, const std::string& why) {
    if (!why.empty()) read->failures.push_back(node + ": " + why);
    if (--read->waiting == 0) finish_read(read);
  }

  void finish_read(const std::shared_ptr<ParameterRead>& read) {
    std::sort(read->values.begin(), read->values.end(),
              [](const fg::Parameter& a, const fg::Parameter& b) { return a.name < b.name; });
    ws_->send(read->client, text(fg::parameter_values_json(read->values, read->id)));
    if (!read->failures.empty()) {
      std::string all;
      for (const auto& f : read->failures) all += (all.empty() ? "" : "; ") + f;
      ws_->send(read->client, text(fg::status_json(fg::StatusLevel::kWarning, "getParameters: " + all, read->id)));
    }
  }

  FoxgloveServerParams params_;
  std::vector<std::regex> topic_patterns_, service_patterns_, client_topic_patterns_;
  std::string session_id_;
  runtime::ThrottledLog refused_log_{std::chrono::seconds(5)};
  std::unique_ptr<foxglove_server::WebSocketServer> ws_;
  static constexpr std::size_t kMaxBacklog = 1000;  // client messages waiting for the strand
  std::mutex backlog_mutex_;                        // guards backlog_ (I/O thread and strand)
  std::map<ClientId, std::size_t> backlog_;
  // On the strand:
  std::map<std::uint32_t, TopicChannel> channels_;
  std::map<std::string, std::uint32_t> channel_by_topic_;
  std::map<std::uint32_t, ServiceEntry> services_;
  std::map<std::string, std::uint32_t> service_by_name_;
  std::map<ClientId, ClientState> clients_;
  std::map<std::string, ParameterNode> parameter_nodes_;
  std::set<std::string> parameter_servers_;  // nodes with a get_parameters service in the graph
  std::vector<std::shared_ptr<runtime::SerializedClient>> retired_clients_;  // of services gone, calls pending
  std::set<std::string> warned_;
  std::uint64_t graph_version_ = ~std::uint64_t{0};
  std::uint32_t next_channel_id_ = 1, next_service_id_ = 1;
  std::unique_ptr<runtime::Timer> graph_timer_, time_timer_;
};

}  // namespace alphanav::components

ALPHANAV_REGISTER_COMPONENT(alphanav::components::FoxgloveServer, "foxglove_server")
