// A service client by DDS type names that sends a request already serialized
// and hands back the reply's bytes: the Foxglove server's service calls, for
// services whose types it does not compile in. Correlated as every Client
// (service.hpp); the payloads carry their 4-byte encapsulation header and,
// for types of our IDL, go through the typed support (serialized_message.hpp).
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "alphanav/runtime/serialized_message.hpp"
#include "alphanav/runtime/service.hpp"

namespace alphanav::runtime {

class SerializedClient : public ClientBase {
 public:
  using Result = CallResult<SerializedMessage>;
  using Callback = std::function<void(Result&&)>;

  /// `request_dds_type`/`response_dds_type`: "nav_msgs::srv::dds_::GetPlan_Request_" and "…_Response_".
  SerializedClient(EndpointOwner owner, std::string service_fqn, const std::string& request_dds_type,
                   const std::string& response_dds_type);

  /// As Client::async_send_request: `callback` runs once on the node's
  /// strand. Throws std::invalid_argument, naming the type, when `request`
  /// is not a message of the request type.
  RequestId async_send_request(const SerializedMessage& request, std::chrono::duration<double> timeout,
                               Callback callback);

 protected:
  std::shared_ptr<void> take_reply(eprosima::fastdds::dds::SampleInfo& info) override;

 private:
  SerializedClient(EndpointOwner owner, std::string service_fqn, SerializedCodec request, SerializedCodec response);
  SerializedCodec request_codec_, response_codec_;
};

}  // namespace alphanav::runtime
