#include "alphanav/runtime/serialized_publisher.hpp"

namespace alphanav::runtime {

bool SerializedPublisher::publish(const SerializedMessage& message) {
  if (!codec_.from_bytes(message, sample_.get())) return false;
  return write_sample(sample_.get());
}

}  // namespace alphanav::runtime
