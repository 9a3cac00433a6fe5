#include "alphanav/foxglove/send_queue.hpp"

namespace alphanav::foxglove {

bool SendQueue::push(Frame frame) {
  const std::size_t size = frame.bytes.size();
  if (frame.droppable) {
    if (size > limit_) {
      ++dropped_;
      return true;
    }
    for (auto it = frames_.begin(); bytes_ + size > limit_ && it != frames_.end();) {
      if (!it->droppable) {
        ++it;
        continue;
      }
      bytes_ -= it->bytes.size();
      it = frames_.erase(it);
      ++dropped_;
    }
    if (bytes_ + size > limit_) {  // control frames fill the budget
      ++dropped_;
      return true;
    }
  } else {
    fixed_bytes_ += size;
  }
  bytes_ += size;
  frames_.push_back(std::move(frame));
  return fixed_bytes_ <= hard_limit();
}

void SendQueue::drop_tagged(std::uint64_t tag) {
  if (tag == 0) return;
  for (auto it = frames_.begin(); it != frames_.end();) {
    if (it->tag != tag) {
      ++it;
      continue;
    }
    bytes_ -= it->bytes.size();
    if (!it->droppable) fixed_bytes_ -= it->bytes.size();
    it = frames_.erase(it);
  }
}

std::optional<Frame> SendQueue::pop() {
  if (frames_.empty()) return std::nullopt;
  Frame f = std::move(frames_.front());
  frames_.pop_front();
  bytes_ -= f.bytes.size();
  if (!f.droppable) fixed_bytes_ -= f.bytes.size();
  return f;
}

}  // namespace alphanav::foxglove
