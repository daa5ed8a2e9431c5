// The HAL the board loop runs on in the unit tests: a CAN port over queues (with the acceptance
// filters applied to what it receives), a clock that stands still, a watchdog that needs nothing.
#pragma once
#include <deque>
#include <vector>

#include "skinwbc/fw/hal.hpp"
#include "skinwbc/proto/can_frame.hpp"

namespace skinwbc::fwtest {

struct FakeCan {
  std::deque<proto::CanFrame> rx;
  std::vector<proto::CanFrame> tx;
  std::vector<fw::hal::CanFilter> filters;
  bool send(const proto::CanFrame& f) { return tx.push_back(f), true; }
  bool receive(proto::CanFrame& f) {
    while (!rx.empty()) {
      f = rx.front();
      rx.pop_front();
      bool pass = filters.empty();
      for (const auto& k : filters) pass = pass || ((f.id ^ k.id) & k.mask) == 0;
      if (pass) return true;
    }
    return false;
  }
  bool set_filter(std::size_t i, const fw::hal::CanFilter& f) {
    if (filters.size() <= i) filters.resize(i + 1);
    filters[i] = f;
    return true;
  }
  fw::hal::BusState state() { return fw::hal::BusState::active; }
  std::uint8_t error_count() { return 0; }
  bool fd_capable() { return false; }
};
struct FakeClock {
  std::uint32_t now_us() { return 0; }
  void wait_tick(std::uint32_t) {}
};
struct NoWatchdog {
  void kick() {}
};

}  // namespace skinwbc::fwtest
