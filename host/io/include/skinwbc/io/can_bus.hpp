// One CAN bus for the host: SocketCAN CAN_RAW, non-blocking, raised receive buffer, kernel drop
// counting (SO_RXQ_OVFL), error frames, CAN FD when the interface has the MTU, batched reads.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "skinwbc/proto/can_frame.hpp"

namespace skinwbc::io {

struct CanBusStats {
  std::uint64_t rx = 0, tx = 0, tx_full = 0, error_frames = 0;
  std::uint32_t kernel_drops = 0;  // SO_RXQ_OVFL: frames the socket buffer lost
  bool bus_off = false;
};

class CanBus {
 public:
  // Throws std::runtime_error naming the interface when it cannot be opened.
  explicit CanBus(const std::string& ifname, int rcvbuf_bytes = 8 << 20);
  ~CanBus();
  CanBus(const CanBus&) = delete;
  CanBus& operator=(const CanBus&) = delete;

  bool receive(proto::CanFrame& f);  // non-blocking
  bool send(const proto::CanFrame& f);
  // Up to 64 frames in one system call (sendmmsg; UML pays per call). Returns how many went.
  int send_batch(const proto::CanFrame* f, int n);
  bool wait(int timeout_us);  // true when readable
  // Kernel acceptance filter: frames whose id matches (id & mask) == (f.id & mask) for any entry.
  bool set_filters(const std::uint32_t* ids, const std::uint32_t* masks, int n);
  const CanBusStats& stats() const { return stats_; }
  const std::string& name() const { return name_; }
  bool fd() const { return fd_; }
  int fd_handle() const { return sock_; }

 private:
  struct Batch;
  std::string name_;
  int sock_ = -1;
  bool fd_ = false;
  CanBusStats stats_;
  std::unique_ptr<Batch> batch_;
};

}  // namespace skinwbc::io
