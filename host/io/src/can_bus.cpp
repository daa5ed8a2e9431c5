#include "skinwbc/io/can_bus.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace skinwbc::io {

struct CanBus::Batch {
  static constexpr int kN = 64;
  canfd_frame frame[kN];
  iovec iov[kN];
  alignas(cmsghdr) char ctrl[kN][CMSG_SPACE(sizeof(std::uint32_t))];
  mmsghdr msg[kN];
  int n = 0, i = 0;
};

namespace {
[[noreturn]] void fail(const std::string& ifname, const char* what) {
  throw std::runtime_error("CAN bus " + ifname + ": " + what + ": " + std::strerror(errno));
}
}  // namespace

CanBus::CanBus(const std::string& ifname, int rcvbuf_bytes) : name_(ifname), batch_(std::make_unique<Batch>()) {
  if (ifname.empty() || ifname.size() >= IFNAMSIZ) throw std::runtime_error("CAN bus: bad interface name '" + ifname + "'");
  sock_ = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (sock_ < 0) fail(ifname, "socket (no SocketCAN in this kernel? see docs/hil.md)");
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, ifname.c_str(), IFNAMSIZ - 1);
  if (ioctl(sock_, SIOCGIFINDEX, &ifr) < 0) {
    close(sock_);
    fail(ifname, "no such interface");
  }
  const int ifindex = ifr.ifr_ifindex;
  if (ioctl(sock_, SIOCGIFMTU, &ifr) == 0 && ifr.ifr_mtu == CANFD_MTU) {
    const int on = 1;
    fd_ = setsockopt(sock_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) == 0;
  }
  if (setsockopt(sock_, SOL_SOCKET, SO_RCVBUFFORCE, &rcvbuf_bytes, sizeof rcvbuf_bytes) < 0)
    setsockopt(sock_, SOL_SOCKET, SO_RCVBUF, &rcvbuf_bytes, sizeof rcvbuf_bytes);
  const int on = 1;
  setsockopt(sock_, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on);
  const can_err_mask_t err = CAN_ERR_TX_TIMEOUT | CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_RESTARTED;
  setsockopt(sock_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err, sizeof err);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifindex;
  if (bind(sock_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
    close(sock_);
    fail(ifname, "bind");
  }
  auto& b = *batch_;
  for (int i = 0; i < Batch::kN; ++i) {
    b.iov[i] = {&b.frame[i], sizeof(canfd_frame)};
    b.msg[i] = {};
    b.msg[i].msg_hdr.msg_iov = &b.iov[i];
    b.msg[i].msg_hdr.msg_iovlen = 1;
  }
}

CanBus::~CanBus() {
  if (sock_ >= 0) close(sock_);
}

bool CanBus::receive(proto::CanFrame& f) {
  auto& b = *batch_;
  for (;;) {
    if (b.i >= b.n) {
      for (int i = 0; i < Batch::kN; ++i) {
        b.msg[i].msg_hdr.msg_control = b.ctrl[i];
        b.msg[i].msg_hdr.msg_controllen = sizeof b.ctrl[i];
      }
      const int n = recvmmsg(sock_, b.msg, Batch::kN, MSG_DONTWAIT, nullptr);
      b.n = n > 0 ? n : 0;
      b.i = 0;
      if (b.n == 0) return false;
    }
    const int k = b.i++;
    const canfd_frame& c = b.frame[k];
    for (cmsghdr* cm = CMSG_FIRSTHDR(&b.msg[k].msg_hdr); cm; cm = CMSG_NXTHDR(&b.msg[k].msg_hdr, cm))
      if (cm->cmsg_level == SOL_SOCKET && cm->cmsg_type == SO_RXQ_OVFL) std::memcpy(&stats_.kernel_drops, CMSG_DATA(cm), 4);
    if (c.can_id & CAN_ERR_FLAG) {
      ++stats_.error_frames;
      if (c.can_id & CAN_ERR_BUSOFF) stats_.bus_off = true;
      if (c.can_id & CAN_ERR_RESTARTED) stats_.bus_off = false;
      continue;
    }
    f = {};
    f.id = c.can_id & (c.can_id & CAN_EFF_FLAG ? CAN_EFF_MASK : CAN_SFF_MASK);
    f.flags = static_cast<std::uint8_t>((c.can_id & CAN_EFF_FLAG ? proto::kFlagEff : 0) | (c.can_id & CAN_RTR_FLAG ? proto::kFlagRtr : 0) |
                                        (b.msg[k].msg_len == CANFD_MTU ? proto::kFlagFd : 0));
    f.len = c.len > 64 ? 64 : c.len;
    std::memcpy(f.data.data(), c.data, f.len);
    ++stats_.rx;
    return true;
  }
}

bool CanBus::send(const proto::CanFrame& f) {
  ssize_t r;
  if (f.flags & proto::kFlagFd) {
    if (!fd_) return false;
    canfd_frame c{};
    c.can_id = f.id & CAN_SFF_MASK;
    c.len = f.len;
    std::memcpy(c.data, f.data.data(), f.len);
    r = write(sock_, &c, CANFD_MTU);
  } else {
    can_frame c{};
    c.can_id = f.id & CAN_SFF_MASK;
    c.can_dlc = f.len > 8 ? 8 : f.len;
    std::memcpy(c.data, f.data.data(), c.can_dlc);
    r = write(sock_, &c, CAN_MTU);
  }
  if (r < 0) {
    ++stats_.tx_full;
    return false;
  }
  ++stats_.tx;
  return true;
}

int CanBus::send_batch(const proto::CanFrame* f, int n) {
  n = std::min(n, Batch::kN);
  canfd_frame c[Batch::kN];
  iovec iov[Batch::kN];
  mmsghdr msg[Batch::kN];
  int k = 0;
  for (int i = 0; i < n; ++i) {
    const bool fd = (f[i].flags & proto::kFlagFd) != 0;
    if (fd && !fd_) continue;
    c[k] = canfd_frame{};
    c[k].can_id = f[i].id & CAN_SFF_MASK;
    c[k].len = fd ? f[i].len : std::min<std::uint8_t>(f[i].len, 8);
    std::memcpy(c[k].data, f[i].data.data(), c[k].len);
    iov[k] = {&c[k], fd ? CANFD_MTU : CAN_MTU};
    msg[k] = mmsghdr{};
    msg[k].msg_hdr.msg_iov = &iov[k];
    msg[k].msg_hdr.msg_iovlen = 1;
    ++k;
  }
  int sent = 0;
  while (sent < k) {
    const int r = sendmmsg(sock_, msg + sent, static_cast<unsigned>(k - sent), MSG_DONTWAIT);
    if (r <= 0) break;
    sent += r;
  }
  stats_.tx += static_cast<std::uint64_t>(sent);
  stats_.tx_full += static_cast<std::uint64_t>(n - sent);
  return sent;
}

bool CanBus::wait(int timeout_us) {
  if (batch_->i < batch_->n) return true;
  pollfd p{sock_, POLLIN, 0};
  timespec ts{timeout_us / 1000000, static_cast<long>(timeout_us % 1000000) * 1000};
  return ppoll(&p, 1, &ts, nullptr) > 0;
}

bool CanBus::set_filters(const std::uint32_t* ids, const std::uint32_t* masks, int n) {
  can_filter k[32];
  if (n < 0 || n > 32) return false;
  for (int i = 0; i < n; ++i) k[i] = {ids[i], masks[i]};
  return setsockopt(sock_, SOL_CAN_RAW, CAN_RAW_FILTER, k, static_cast<socklen_t>(n * sizeof(can_filter))) == 0;
}

}  // namespace skinwbc::io
