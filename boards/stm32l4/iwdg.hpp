// Independent watchdog: ~100 ms at LSI 32 kHz (prescaler /32, reload 100).
#pragma once
#include "regs.hpp"

namespace skinwbc::stm32 {

class Iwdg {
 public:
  explicit Iwdg(volatile IwdgRegs& r) : r_(r) {}
  void start(std::uint32_t prescaler_code = 3, std::uint32_t reload = 100) {
    r_.KR = 0xCCCC;  // start
    r_.KR = 0x5555;  // unlock PR/RLR
    r_.PR = prescaler_code;
    r_.RLR = reload;
    wait_for([&] { return (r_.SR & 0x7u) == 0; });
    r_.KR = 0xAAAA;
  }
  void kick() { r_.KR = 0xAAAA; }

 private:
  volatile IwdgRegs& r_;
};

}  // namespace skinwbc::stm32
