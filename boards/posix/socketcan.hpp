// SocketCAN port for posix boards and host tools: CAN_RAW, non-blocking, raised receive buffer,
// drop counting (SO_RXQ_OVFL), CAN FD when the interface has the MTU for it.
#pragma once
#include <cstdint>
#include <string>

#include "skinwbc/fw/hal.hpp"

namespace skinwbc::posix {

class SocketCan {
 public:
  // Throws std::runtime_error with the interface name and errno text on failure.
  explicit SocketCan(const std::string& ifname, int rcvbuf_bytes = 4 << 20);
  ~SocketCan();
  SocketCan(const SocketCan&) = delete;
  SocketCan& operator=(const SocketCan&) = delete;

  bool send(const proto::CanFrame& f);
  bool receive(proto::CanFrame& f);
  // Waits up to timeout_us for a frame to arrive; true when one is pending.
  bool wait_readable(int timeout_us);
  bool set_filter(std::size_t i, const fw::hal::CanFilter& f);
  fw::hal::BusState state() const { return state_; }
  std::uint8_t error_count() const { return errors_ > 255 ? 255 : static_cast<std::uint8_t>(errors_); }
  bool fd_capable() const { return fd_; }
  std::uint32_t kernel_drops() const { return drops_; }
  int fd() const { return sock_; }

 private:
  int sock_ = -1;
  bool fd_ = false;
  fw::hal::BusState state_ = fw::hal::BusState::active;
  std::uint32_t errors_ = 0, drops_ = 0;
  // Drop injection for tests: SKINWBC_CAN_RX_DROP=0.05 loses 5 % of received frames at random.
  double rx_drop_ = 0;
  std::uint64_t rng_ = 0;
  bool known_empty_ = false;  // the last poll timed out: skip one recvmsg (UML syscalls are slow)
  // Frames read ahead by one recvmmsg.
  static constexpr int kBatch = 32;
  struct Raw;
  Raw* batch_ = nullptr;
  int batch_n_ = 0, batch_i_ = 0;
  bool fill_batch();
  fw::hal::CanFilter filters_[16]{};
  std::size_t nfilters_ = 0;
};

}  // namespace skinwbc::posix
