// NV config in one 2 KiB flash page: erase, then program double words. The page is read directly.
#pragma once
#include <cstring>

#include "regs.hpp"

namespace skinwbc::stm32 {

class FlashNv {
 public:
  static constexpr std::uint32_t kPageSize = 2048;
  static constexpr std::uint32_t kBsy = 1u << 16, kPg = 1u << 0, kPer = 1u << 1, kStrt = 1u << 16, kLock = 1u << 31;
  static constexpr std::uint32_t kErrors = 0xC3FAu;  // PGSERR .. OPERR

  FlashNv(volatile FlashRegs& r, std::uint8_t* page, std::uint32_t page_number) : r_(r), page_(page), pnb_(page_number) {}

  bool read(std::uint8_t* buf, std::size_t n) {
    if (n > kPageSize) return false;
    std::memcpy(buf, page_, n);
    return true;
  }
  bool write(const std::uint8_t* buf, std::size_t n) {
    if (n > kPageSize) return false;
    unlock();
    r_.SR = r_.SR & kErrors;  // clear the error flags that are set (write 1 to clear)
    r_.CR = kPer | (pnb_ << 3);
    r_.CR = r_.CR | kStrt;
    bool ok = wait_for([&] { return (r_.SR & kBsy) == 0; }, 8000000) && (r_.SR & kErrors) == 0;  // erase: ~25 ms
    r_.CR = kPg;
    for (std::size_t o = 0; ok && o < n; o += 8) {
      std::uint32_t w[2] = {0xFFFFFFFFu, 0xFFFFFFFFu};
      std::memcpy(w, buf + o, n - o < 8 ? n - o : 8);
      auto* dst = reinterpret_cast<volatile std::uint32_t*>(page_ + o);
      dst[0] = w[0];
      dst[1] = w[1];
      ok = wait_for([&] { return (r_.SR & kBsy) == 0; }) && (r_.SR & kErrors) == 0;
    }
    r_.CR = kLock;
    return ok;
  }
  std::size_t capacity() const { return kPageSize; }

 private:
  void unlock() {
    if (r_.CR & kLock) {
      r_.KEYR = 0x45670123u;
      r_.KEYR = 0xCDEF89ABu;
    }
  }
  volatile FlashRegs& r_;
  std::uint8_t* page_;
  std::uint32_t pnb_;
};

}  // namespace skinwbc::stm32
