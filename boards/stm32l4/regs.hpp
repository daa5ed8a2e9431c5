// STM32L4 register blocks used by our drivers (RM0394). Drivers take `volatile Block&`, so host
// tests pass a plain Block in memory and check what the driver wrote.
#pragma once
#include <cstddef>
#include <cstdint>

namespace skinwbc::stm32 {

struct CanRegs {  // bxCAN
  std::uint32_t MCR, MSR, TSR, RF0R, RF1R, IER, ESR, BTR;
  std::uint32_t reserved0[88];
  struct Tx {
    std::uint32_t TIR, TDTR, TDLR, TDHR;
  } tx[3];
  struct Rx {
    std::uint32_t RIR, RDTR, RDLR, RDHR;
  } rx[2];
  std::uint32_t reserved1[12];
  std::uint32_t FMR, FM1R, reserved2, FS1R, reserved3, FFA1R, reserved4, FA1R;
  std::uint32_t reserved5[8];
  struct Filter {
    std::uint32_t R1, R2;
  } filter[28];
};
static_assert(offsetof(CanRegs, BTR) == 0x1C);
static_assert(offsetof(CanRegs, tx) == 0x180);
static_assert(offsetof(CanRegs, rx) == 0x1B0);
static_assert(offsetof(CanRegs, FMR) == 0x200);
static_assert(offsetof(CanRegs, FA1R) == 0x21C);
static_assert(offsetof(CanRegs, filter) == 0x240);

struct IwdgRegs {
  std::uint32_t KR, PR, RLR, SR, WINR;
};
static_assert(offsetof(IwdgRegs, WINR) == 0x10);

struct FlashRegs {
  std::uint32_t ACR, PDKEYR, KEYR, OPTKEYR, SR, CR;
};
static_assert(offsetof(FlashRegs, CR) == 0x14);

struct I2cRegs {
  std::uint32_t CR1, CR2, OAR1, OAR2, TIMINGR, TIMEOUTR, ISR, ICR, PECR, RXDR, TXDR;
};
static_assert(offsetof(I2cRegs, TXDR) == 0x28);

struct AdcRegs {
  std::uint32_t ISR, IER, CR, CFGR, CFGR2, SMPR1, SMPR2, reserved0, TR1, TR2, TR3, reserved1, SQR1, SQR2, SQR3, SQR4, DR;
};
static_assert(offsetof(AdcRegs, SQR1) == 0x30);
static_assert(offsetof(AdcRegs, DR) == 0x40);

struct RccRegs {
  std::uint32_t CR, ICSCR, CFGR, PLLCFGR, PLLSAI1CFGR, reserved0, CIER, CIFR, CICR, reserved1, AHB1RSTR, AHB2RSTR, AHB3RSTR, reserved2, APB1RSTR1,
      APB1RSTR2, APB2RSTR, reserved3, AHB1ENR, AHB2ENR, AHB3ENR, reserved4, APB1ENR1, APB1ENR2, APB2ENR;
};
static_assert(offsetof(RccRegs, AHB2ENR) == 0x4C);
static_assert(offsetof(RccRegs, APB1ENR1) == 0x58);

struct GpioRegs {
  std::uint32_t MODER, OTYPER, OSPEEDR, PUPDR, IDR, ODR, BSRR, LCKR, AFR[2];
};

template <class T>
inline volatile T& at(std::uintptr_t address) {
  return *reinterpret_cast<volatile T*>(address);
}

// Bounded wait: true when cond() became true within `spins` polls (never hang on dead hardware).
template <class Cond>
inline bool wait_for(Cond&& cond, std::uint32_t spins = 100000) {
  for (std::uint32_t i = 0; i < spins; ++i)
    if (cond()) return true;
  return false;
}

}  // namespace skinwbc::stm32
