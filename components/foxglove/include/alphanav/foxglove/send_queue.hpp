// One client's outgoing frames, bounded in bytes: a slow client (a phone on
// Wi-Fi, a client that never reads) loses its oldest message data, never
// the server's memory; control messages (advertise, status) are not
// dropped, and a client whose control messages alone pass the hard limit is
// to be closed. Not synchronized: the transport guards it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

namespace alphanav::foxglove {

struct Frame {
  std::string bytes;
  bool binary = false;
  bool droppable = false;  ///< message data: may give way to newer frames
  std::uint64_t tag = 0;   ///< who it is for (a subscription): drop_tagged() withdraws them; 0: none
};

class SendQueue {
 public:
  /// `limit` [bytes] for the queued frames (the send_buffer_limit parameter).
  explicit SendQueue(std::size_t limit) : limit_(limit) {}

  /// Queues `frame`. A droppable frame makes room by dropping the oldest
  /// droppable ones; one larger than the limit alone is dropped itself.
  /// False when the frames that cannot be dropped pass hard_limit(): the
  /// client does not read and must be closed.
  bool push(Frame frame);
  std::optional<Frame> pop();
  /// Withdraws every queued frame tagged `tag` (a subscription that ended). Not counted as dropped.
  void drop_tagged(std::uint64_t tag);
  bool empty() const { return frames_.empty(); }
  std::size_t bytes() const { return bytes_; }
  /// Message data frames dropped so far.
  std::size_t dropped() const { return dropped_; }
  std::size_t hard_limit() const { return 4 * limit_ + (1u << 20); }

 private:
  std::size_t limit_;
  std::deque<Frame> frames_;
  std::size_t bytes_ = 0;
  std::size_t fixed_bytes_ = 0;  // of frames not droppable
  std::size_t dropped_ = 0;
};

}  // namespace alphanav::foxglove
