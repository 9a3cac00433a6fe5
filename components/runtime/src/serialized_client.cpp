#include "alphanav/runtime/serialized_client.hpp"

#include <stdexcept>

namespace alphanav::runtime {

SerializedClient::SerializedClient(EndpointOwner owner, std::string service_fqn, const std::string& request_dds_type,
                                   const std::string& response_dds_type)
    : SerializedClient(std::move(owner), std::move(service_fqn),
                       SerializedCodec(request_dds_type, SerializedCodec::Use::kTyped, nullptr),
                       SerializedCodec(response_dds_type, SerializedCodec::Use::kTyped, nullptr)) {}

SerializedClient::SerializedClient(EndpointOwner owner, std::string service_fqn, SerializedCodec request,
                                   SerializedCodec response)
    : ClientBase(std::move(owner), std::move(service_fqn), request.type(), response.type()),
      request_codec_(std::move(request)),
      response_codec_(std::move(response)) {}

ClientBase::RequestId SerializedClient::async_send_request(const SerializedMessage& request,
                                                           std::chrono::duration<double> timeout, Callback callback) {
  auto sample = request_codec_.make_sample();
  if (!request_codec_.from_bytes(request, sample.get()))
    throw std::invalid_argument("the request (" + std::to_string(request.data.size()) + " bytes) is not a " +
                                request_codec_.type().get_type_name() + " in CDR");
  return send_async(
      std::move(sample), timeout,
      [cb = std::move(callback)](CallStatus status, const std::string& message, std::shared_ptr<void> reply) {
        Result r;
        r.status = status;
        r.message = message;
        if (reply) r.response = std::move(*std::static_pointer_cast<SerializedMessage>(reply));
        cb(std::move(r));
      });
}

std::shared_ptr<void> SerializedClient::take_reply(eprosima::fastdds::dds::SampleInfo& info) {
  auto sample = response_codec_.make_sample();
  if (reply_reader()->take_next_sample(sample.get(), &info) != ReturnCode_t::RETCODE_OK) return nullptr;
  auto bytes = std::make_shared<SerializedMessage>();
  if (info.valid_data && !response_codec_.to_bytes(sample.get(), *bytes)) bytes->data.clear();
  return bytes;
}

}  // namespace alphanav::runtime
