// A fixed-capacity FIFO of CAN frames: what an app step produces, drained by the loop.
#pragma once
#include <array>
#include <cstddef>

#include "skinwbc/proto/assemble.hpp"

namespace skinwbc::fw {

template <std::size_t N>
class FrameQueue {
 public:
  bool push(const proto::CanFrame& f) {
    if (n_ == N) {
      ++dropped_;
      return false;
    }
    q_[(head_ + n_) % N] = f;
    ++n_;
    return true;
  }
  // Encodes and queues; false when the message is invalid or the queue is full.
  template <class M>
  bool emit(const M& m, std::uint8_t src, std::uint8_t dst = proto::kBroadcastAddress) {
    const auto f = proto::encode(m, src, dst);
    if (!f) {
      ++invalid_;
      return false;
    }
    return push(*f);
  }
  bool pop(proto::CanFrame& f) {
    if (n_ == 0) return false;
    f = q_[head_];
    head_ = (head_ + 1) % N;
    --n_;
    return true;
  }
  const proto::CanFrame& front() const { return q_[head_]; }
  std::size_t size() const { return n_; }
  bool empty() const { return n_ == 0; }
  std::uint32_t dropped() const { return dropped_; }
  std::uint32_t invalid() const { return invalid_; }
  void clear() { n_ = 0; }

 private:
  std::array<proto::CanFrame, N> q_{};
  std::size_t head_ = 0, n_ = 0;
  std::uint32_t dropped_ = 0, invalid_ = 0;
};

}  // namespace skinwbc::fw
