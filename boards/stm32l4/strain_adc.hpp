// Strain front-end on the internal ADC1: six regular conversions (12 bit, scaled to 16 bit).
// This board has no offset DAC: set_offset_dac only records the value (the tare does the job).
#pragma once
#include "regs.hpp"

namespace skinwbc::stm32 {

class StrainAdc {
 public:
  static constexpr std::uint32_t kAden = 1u << 0, kAdstart = 1u << 2, kAdrdy = 1u << 0, kEoc = 1u << 2;
  explicit StrainAdc(volatile AdcRegs& r) : r_(r) {}
  void init() {
    r_.CR = 1u << 28;                                                 // ADVREGEN
    for (int i = 0; i < 2000; ++i) asm volatile("nop");               // regulator start-up, > 20 us
    r_.SMPR1 = 0x00FFFFFFu;                                           // long sampling: high-impedance bridges
    r_.SQR1 = 5u | (1u << 6) | (2u << 12) | (3u << 18) | (4u << 24);  // 6 conversions: IN1..IN4
    r_.SQR2 = 5u | (6u << 6);                                         // IN5, IN6
    r_.CR = r_.CR | kAden;
    wait_for([&] { return (r_.ISR & kAdrdy) != 0; });
  }
  void read(std::uint16_t (&raw)[6]) {
    r_.CR = r_.CR | kAdstart;
    for (auto& v : raw) {
      if (!wait_for([&] { return (r_.ISR & kEoc) != 0; }, 10000)) {
        v = 0;  // reads as a rail: the app flags the channel saturated
        continue;
      }
      v = static_cast<std::uint16_t>((r_.DR & 0xFFFu) << 4);
    }
  }
  void set_offset_dac(std::uint8_t ch, std::uint16_t dac) {
    if (ch < 6) dac_[ch] = dac;
  }

 private:
  volatile AdcRegs& r_;
  std::uint16_t dac_[6]{};
};

}  // namespace skinwbc::stm32
