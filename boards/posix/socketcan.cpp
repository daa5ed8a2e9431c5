#include "socketcan.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace skinwbc::posix {

struct SocketCan::Raw {
  canfd_frame frame[kBatch];
  iovec iov[kBatch];
  alignas(cmsghdr) char ctrl[kBatch][CMSG_SPACE(sizeof(std::uint32_t))];
  mmsghdr msg[kBatch];
};

namespace {
[[noreturn]] void fail(const std::string& ifname, const char* what) {
  throw std::runtime_error("SocketCAN " + ifname + ": " + what + ": " + std::strerror(errno));
}
}  // namespace

SocketCan::SocketCan(const std::string& ifname, int rcvbuf_bytes) {
  if (ifname.empty() || ifname.size() >= IFNAMSIZ) throw std::runtime_error("SocketCAN: bad interface name '" + ifname + "'");
  sock_ = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (sock_ < 0) fail(ifname, "socket (is the can/can-raw module loaded?)");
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
  // Kernel-side receive buffer: UML receivers are slow, and the default loses frames.
  if (setsockopt(sock_, SOL_SOCKET, SO_RCVBUFFORCE, &rcvbuf_bytes, sizeof rcvbuf_bytes) < 0)
    setsockopt(sock_, SOL_SOCKET, SO_RCVBUF, &rcvbuf_bytes, sizeof rcvbuf_bytes);
  const int on = 1;
  setsockopt(sock_, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on);
  const can_err_mask_t err_mask = CAN_ERR_TX_TIMEOUT | CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_RESTARTED;
  setsockopt(sock_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask);
  const int no = 0;
  setsockopt(sock_, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &no, sizeof no);
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifindex;
  if (bind(sock_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
    close(sock_);
    fail(ifname, "bind");
  }
  if (const char* d = std::getenv("SKINWBC_CAN_RX_DROP")) {
    rx_drop_ = std::atof(d);
    rng_ = static_cast<std::uint64_t>(getpid()) * 0x9E3779B97F4A7C15ull + 1;
  }
}

SocketCan::~SocketCan() {
  if (sock_ >= 0) close(sock_);
  delete batch_;
}

// One recvmmsg for up to kBatch frames: a receiver in UML manages far more frames per second.
bool SocketCan::fill_batch() {
  if (!batch_) batch_ = new Raw;  // once, at the first receive: not in any loop's steady state
  for (int i = 0; i < kBatch; ++i) {
    batch_->iov[i] = {&batch_->frame[i], sizeof(canfd_frame)};
    batch_->msg[i] = {};
    batch_->msg[i].msg_hdr.msg_iov = &batch_->iov[i];
    batch_->msg[i].msg_hdr.msg_iovlen = 1;
    batch_->msg[i].msg_hdr.msg_control = batch_->ctrl[i];
    batch_->msg[i].msg_hdr.msg_controllen = sizeof batch_->ctrl[i];
  }
  const int n = recvmmsg(sock_, batch_->msg, kBatch, MSG_DONTWAIT, nullptr);
  batch_n_ = n > 0 ? n : 0;
  batch_i_ = 0;
  return batch_n_ > 0;
}

bool SocketCan::send(const proto::CanFrame& f) {
  if (f.flags & proto::kFlagFd) {
    if (!fd_) return false;
    canfd_frame c{};
    c.can_id = f.id & CAN_SFF_MASK;
    c.len = f.len;
    c.flags = (f.flags & proto::kFlagBrs) ? CANFD_BRS : 0;
    std::memcpy(c.data, f.data.data(), f.len);
    return write(sock_, &c, CANFD_MTU) == CANFD_MTU;
  }
  can_frame c{};
  c.can_id = (f.id & CAN_SFF_MASK) | ((f.flags & proto::kFlagRtr) ? CAN_RTR_FLAG : 0u);
  c.can_dlc = f.len > 8 ? 8 : f.len;
  std::memcpy(c.data, f.data.data(), c.can_dlc);
  return write(sock_, &c, CAN_MTU) == CAN_MTU;
}

bool SocketCan::receive(proto::CanFrame& f) {
  for (;;) {
    if (batch_i_ >= batch_n_) {
      if (known_empty_) {
        known_empty_ = false;
        return false;
      }
      if (!fill_batch()) return false;  // EAGAIN: nothing pending
    }
    const int k = batch_i_++;
    const canfd_frame& c = batch_->frame[k];
    const auto n = batch_->msg[k].msg_len;
    msghdr& msg = batch_->msg[k].msg_hdr;
    for (cmsghdr* cm = CMSG_FIRSTHDR(&msg); cm; cm = CMSG_NXTHDR(&msg, cm))
      if (cm->cmsg_level == SOL_SOCKET && cm->cmsg_type == SO_RXQ_OVFL) std::memcpy(&drops_, CMSG_DATA(cm), sizeof drops_);
    if (c.can_id & CAN_ERR_FLAG) {
      ++errors_;
      if (c.can_id & CAN_ERR_BUSOFF) state_ = fw::hal::BusState::bus_off;
      else if (c.can_id & CAN_ERR_RESTARTED) state_ = fw::hal::BusState::active;
      else if (c.can_id & CAN_ERR_CRTL) state_ = fw::hal::BusState::passive;
      continue;
    }
    if (rx_drop_ > 0) {  // xorshift64
      rng_ ^= rng_ << 13, rng_ ^= rng_ >> 7, rng_ ^= rng_ << 17;
      if (static_cast<double>(rng_ >> 11) / 9007199254740992.0 < rx_drop_) continue;
    }
    f = {};
    f.id = c.can_id & (c.can_id & CAN_EFF_FLAG ? CAN_EFF_MASK : CAN_SFF_MASK);
    f.flags = static_cast<std::uint8_t>((c.can_id & CAN_EFF_FLAG ? proto::kFlagEff : 0) | (c.can_id & CAN_RTR_FLAG ? proto::kFlagRtr : 0) |
                                        (n == CANFD_MTU ? proto::kFlagFd : 0));
    f.len = c.len > 64 ? 64 : c.len;
    std::memcpy(f.data.data(), c.data, f.len);
    if (nfilters_ == 0) return true;
    for (std::size_t i = 0; i < nfilters_; ++i)
      if (((f.id ^ filters_[i].id) & filters_[i].mask) == 0) return true;
  }
}

bool SocketCan::wait_readable(int timeout_us) {
  pollfd p{sock_, POLLIN, 0};
  timespec ts{timeout_us / 1000000, static_cast<long>(timeout_us % 1000000) * 1000};
  const bool readable = ppoll(&p, 1, &ts, nullptr) > 0;
  known_empty_ = !readable;
  return readable;
}

bool SocketCan::set_filter(std::size_t i, const fw::hal::CanFilter& f) {
  if (i >= 16) return false;
  filters_[i] = f;
  if (i >= nfilters_) nfilters_ = i + 1;
  // The kernel filters too (fewer wake-ups); ours above keeps the semantics exact.
  can_filter k[16];
  for (std::size_t j = 0; j < nfilters_; ++j) k[j] = {filters_[j].id, filters_[j].mask};
  return setsockopt(sock_, SOL_CAN_RAW, CAN_RAW_FILTER, k, static_cast<socklen_t>(nfilters_ * sizeof(can_filter))) == 0;
}

}  // namespace skinwbc::posix
