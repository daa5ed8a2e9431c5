// bxCAN driver (classic CAN, polled): 3 TX mailboxes, RX FIFO 0, 32-bit mask filters.
#pragma once
#include "regs.hpp"
#include "skinwbc/fw/hal.hpp"

namespace skinwbc::stm32 {

class BxCan {
 public:
  static constexpr std::uint32_t kInrq = 1u << 0, kSleep = 1u << 1, kTxfp = 1u << 2, kAbom = 1u << 6;
  static constexpr std::uint32_t kInak = 1u << 0, kTxrq = 1u << 0, kRfom = 1u << 5;

  explicit BxCan(volatile CanRegs& r) : r_(r) {}

  // 1 Mbit/s from an 80 MHz APB1: prescaler 5, 16 tq (1 + 13 + 2), sample point 87.5 %.
  static constexpr std::uint32_t kBtr1M = (0u << 24) | ((2u - 1) << 20) | ((13u - 1) << 16) | (5u - 1);

  bool init(std::uint32_t btr = kBtr1M) {
    r_.MCR = (r_.MCR | kInrq) & ~kSleep;
    if (!wait_for([&] { return (r_.MSR & kInak) != 0; })) return false;
    r_.BTR = btr;
    r_.MCR = kInrq | kTxfp | kAbom;
    r_.MCR = kTxfp | kAbom;  // leave init mode
    return wait_for([&] { return (r_.MSR & kInak) == 0; });
  }

  bool set_filter(std::size_t i, const fw::hal::CanFilter& f) {
    if (i >= 14) return false;
    const std::uint32_t bit = 1u << i;
    r_.FMR = r_.FMR | 1u;  // FINIT
    r_.FA1R = r_.FA1R & ~bit;
    r_.FS1R = r_.FS1R | bit;     // 32-bit scale
    r_.FM1R = r_.FM1R & ~bit;    // mask mode
    r_.FFA1R = r_.FFA1R & ~bit;  // FIFO 0
    r_.filter[i].R1 = (f.id & 0x7FFu) << 21;
    r_.filter[i].R2 = ((f.mask & 0x7FFu) << 21) | 0x6u;  // and IDE = RTR = 0
    r_.FA1R = r_.FA1R | bit;
    r_.FMR = r_.FMR & ~1u;
    return true;
  }

  bool send(const proto::CanFrame& f) {
    if (f.flags & (proto::kFlagFd | proto::kFlagEff) || f.len > 8) return false;
    const std::uint32_t tsr = r_.TSR;
    int k = -1;
    for (int m = 0; m < 3; ++m)
      if (tsr & (1u << (26 + m))) {
        k = m;
        break;
      }
    if (k < 0) return false;
    auto& mb = r_.tx[k];
    mb.TIR = ((f.id & 0x7FFu) << 21) | ((f.flags & proto::kFlagRtr) ? 2u : 0u);
    mb.TDTR = f.len;
    mb.TDLR = word(f, 0);
    mb.TDHR = word(f, 4);
    mb.TIR = mb.TIR | kTxrq;
    return true;
  }

  bool receive(proto::CanFrame& f) {
    if ((r_.RF0R & 3u) == 0) return false;
    const std::uint32_t rir = r_.rx[0].RIR, rdtr = r_.rx[0].RDTR, lo = r_.rx[0].RDLR, hi = r_.rx[0].RDHR;
    r_.RF0R = r_.RF0R | kRfom;  // release the mailbox
    f = {};
    if (rir & 4u) {
      f.id = rir >> 3;
      f.flags = proto::kFlagEff;
    } else {
      f.id = rir >> 21;
    }
    if (rir & 2u) f.flags = static_cast<std::uint8_t>(f.flags | proto::kFlagRtr);
    f.len = static_cast<std::uint8_t>((rdtr & 0xFu) > 8 ? 8 : (rdtr & 0xFu));
    for (int b = 0; b < 4; ++b) {
      f.data[static_cast<std::size_t>(b)] = static_cast<std::uint8_t>(lo >> (8 * b));
      f.data[static_cast<std::size_t>(4 + b)] = static_cast<std::uint8_t>(hi >> (8 * b));
    }
    return true;
  }

  fw::hal::BusState state() const {
    const std::uint32_t esr = r_.ESR;
    if (esr & 4u) return fw::hal::BusState::bus_off;
    if (esr & 2u) return fw::hal::BusState::passive;
    return fw::hal::BusState::active;
  }
  std::uint8_t error_count() const {
    const std::uint32_t esr = r_.ESR;
    const std::uint32_t tec = (esr >> 16) & 0xFFu, rec = (esr >> 24) & 0xFFu;
    return static_cast<std::uint8_t>(tec > rec ? tec : rec);
  }
  bool fd_capable() const { return false; }

 private:
  static std::uint32_t word(const proto::CanFrame& f, std::size_t o) {
    return static_cast<std::uint32_t>(f.data[o]) | static_cast<std::uint32_t>(f.data[o + 1]) << 8 | static_cast<std::uint32_t>(f.data[o + 2]) << 16 |
           static_cast<std::uint32_t>(f.data[o + 3]) << 24;
  }
  volatile CanRegs& r_;
};

}  // namespace skinwbc::stm32
