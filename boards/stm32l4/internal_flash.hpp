// The internal flash as the bootloader's FlashDevice: page erase (2 KiB) and double-word programming
// over the FLASH registers. Offsets are from `base` (0x08000000 on the MCU, an array in tests).
#pragma once
#include <cstring>

#include "regs.hpp"

namespace skinwbc::stm32 {

class InternalFlash {
 public:
  static constexpr std::uint32_t kPage = 2048;
  static constexpr std::uint32_t kBsy = 1u << 16, kPg = 1u << 0, kPer = 1u << 1, kStrt = 1u << 16, kLock = 1u << 31;
  static constexpr std::uint32_t kErrors = 0xC3FAu;  // PGSERR .. OPERR

  // kick: called once per page, so a long erase never trips the watchdog.
  InternalFlash(volatile FlashRegs& r, std::uint8_t* base, std::uint32_t size, void (*kick)() = nullptr)
      : r_(r), base_(base), size_(size), kick_(kick) {}

  bool read(std::uint32_t off, std::uint8_t* b, std::uint32_t n) const {
    if (!inside(off, n)) return false;
    std::memcpy(b, base_ + off, n);
    return true;
  }
  // Erases every page that [off, off + n) touches.
  bool erase(std::uint32_t off, std::uint32_t n) {
    if (!inside(off, n) || n == 0) return false;
    unlock();
    bool ok = true;
    for (std::uint32_t p = off / kPage; ok && p <= (off + n - 1) / kPage; ++p) {
      if (kick_) kick_();
      r_.SR = r_.SR & kErrors;  // write 1 to clear the set error flags
      r_.CR = kPer | (p << 3);
      r_.CR = r_.CR | kStrt;
      ok = idle(kEraseSpins);
    }
    r_.CR = kLock;
    return ok;
  }
  // Programs n bytes (a multiple of 8, at an 8-byte aligned offset) into erased flash.
  bool program(std::uint32_t off, const std::uint8_t* b, std::uint32_t n) {
    if (!inside(off, n) || off % 8 || n % 8) return false;
    unlock();
    r_.SR = r_.SR & kErrors;
    r_.CR = kPg;
    bool ok = true;
    for (std::uint32_t o = 0; ok && o < n; o += 8) {
      std::uint32_t w[2];
      std::memcpy(w, b + o, 8);
      auto* dst = reinterpret_cast<volatile std::uint32_t*>(base_ + off + o);
      dst[0] = w[0];
      dst[1] = w[1];
      ok = idle();
    }
    r_.CR = kLock;
    return ok;
  }

 private:
  bool inside(std::uint32_t off, std::uint32_t n) const { return off <= size_ && n <= size_ - off; }
  // A page erase takes ~25 ms (far longer than a double word): bound the waits separately.
  static constexpr std::uint32_t kEraseSpins = 8000000, kProgramSpins = 100000;
  bool idle(std::uint32_t spins = kProgramSpins) {
    return wait_for([&] { return (r_.SR & kBsy) == 0; }, spins) && (r_.SR & kErrors) == 0;
  }
  void unlock() {
    if (r_.CR & kLock) {
      r_.KEYR = 0x45670123u;
      r_.KEYR = 0xCDEF89ABu;
    }
  }
  volatile FlashRegs& r_;
  std::uint8_t* base_;
  std::uint32_t size_;
  void (*kick_)();
};

}  // namespace skinwbc::stm32
