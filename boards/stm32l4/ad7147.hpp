// Capacitive front-end: one AD7147 (12 CDC stages) per triangle on I2C1, behind an 8-channel I2C
// mux (address 0x70); mux channel t / 4 holds the AD7147s of triangles 4c .. 4c+3 at 0x2C..0x2F.
#pragma once
#include "regs.hpp"
#include "skinwbc/fw/hal.hpp"

namespace skinwbc::stm32 {

class I2c {
 public:
  static constexpr std::uint32_t kTxis = 1u << 1, kRxne = 1u << 2, kNackf = 1u << 4, kStopf = 1u << 5, kTc = 1u << 6;
  explicit I2c(volatile I2cRegs& r) : r_(r) {}
  void init() {
    r_.CR1 = 0;
    r_.TIMINGR = 0x00702991;  // 400 kHz from 80 MHz
    r_.CR1 = 1;
  }
  // Writes `n` bytes then reads `m` bytes (repeated start). False on NACK or timeout.
  bool transfer(std::uint8_t addr, const std::uint8_t* w, std::size_t n, std::uint8_t* rd, std::size_t m) {
    r_.ICR = kNackf | kStopf;
    if (n) {
      r_.CR2 = (static_cast<std::uint32_t>(addr) << 1) | (static_cast<std::uint32_t>(n) << 16) | (1u << 13) |
               (m ? 0u : (1u << 25));  // START, AUTOEND when nothing follows
      for (std::size_t i = 0; i < n; ++i) {
        if (!wait_for([&] { return (r_.ISR & (kTxis | kNackf)) != 0; }, 20000) || (r_.ISR & kNackf)) return fail();
        r_.TXDR = w[i];
      }
      if (m && !wait_for([&] { return (r_.ISR & (kTc | kNackf)) != 0; }, 20000)) return fail();
    }
    if (m) {
      r_.CR2 = (static_cast<std::uint32_t>(addr) << 1) | (1u << 10) | (static_cast<std::uint32_t>(m) << 16) | (1u << 13) |
               (1u << 25);  // read, START, AUTOEND
      for (std::size_t i = 0; i < m; ++i) {
        if (!wait_for([&] { return (r_.ISR & (kRxne | kNackf)) != 0; }, 20000) || (r_.ISR & kNackf)) return fail();
        rd[i] = static_cast<std::uint8_t>(r_.RXDR);
      }
    }
    return true;
  }

 private:
  bool fail() {
    r_.ICR = kNackf | kStopf;
    return false;
  }
  volatile I2cRegs& r_;
};

class Ad7147FrontEnd {
 public:
  static constexpr std::uint8_t kMux = 0x70, kChipBase = 0x2C;
  static constexpr std::uint16_t kCdcResultS0 = 0x00B;
  explicit Ad7147FrontEnd(I2c& bus) : bus_(bus) {}
  void read(std::uint8_t triangle, fw::hal::TriangleReading& r) {
    const std::uint8_t channel = static_cast<std::uint8_t>(1u << (triangle / 4));
    r.connected = bus_.transfer(kMux, &channel, 1, nullptr, 0);
    std::uint8_t reg[2] = {static_cast<std::uint8_t>(kCdcResultS0 >> 8), static_cast<std::uint8_t>(kCdcResultS0 & 0xFF)};
    std::uint8_t raw[24];
    r.acked = r.connected && bus_.transfer(static_cast<std::uint8_t>(kChipBase + triangle % 4), reg, 2, raw, 24);
    for (int i = 0; i < 12; ++i) r.raw[i] = r.acked ? static_cast<std::uint16_t>(raw[2 * i] << 8 | raw[2 * i + 1]) : std::uint16_t{0};
  }

 private:
  I2c& bus_;
};

}  // namespace skinwbc::stm32
