// Register-level STM32L4 drivers against a fake register block in memory.
#include <gtest/gtest.h>

#include <cstring>

#include "bxcan.hpp"
#include "flash_nv.hpp"
#include "iwdg.hpp"
#include "skinwbc/common/crc32.hpp"

using namespace skinwbc;
using namespace skinwbc::stm32;

TEST(Crc32, CheckValue) {
  const char* s = "123456789";
  EXPECT_EQ(crc32(reinterpret_cast<const std::uint8_t*>(s), 9), 0xCBF43926u);  // the CRC-32 check value
  EXPECT_EQ(crc32_update(crc32(reinterpret_cast<const std::uint8_t*>(s), 4), reinterpret_cast<const std::uint8_t*>(s) + 4, 5), 0xCBF43926u);
}

TEST(BxCan, InitTimesOutOnDeadHardwareAndSetsBitTiming) {
  CanRegs r{};
  BxCan can(r);
  EXPECT_FALSE(can.init());  // INAK never rises: no hang, a clear failure
  r.MSR = BxCan::kInak;      // INAK up, but it never drops: still a failure, bounded
  EXPECT_FALSE(can.init());
  EXPECT_EQ(r.BTR, BxCan::kBtr1M);
  // 1 Mbit/s from 80 MHz: BRP 5, 1 + TS1 13 + TS2 2 = 16 tq
  EXPECT_EQ((r.BTR & 0x3FFu) + 1, 5u);
  EXPECT_EQ(((r.BTR >> 16) & 0xFu) + 1, 13u);
  EXPECT_EQ(((r.BTR >> 20) & 0x7u) + 1, 2u);
  EXPECT_EQ(r.MCR, BxCan::kTxfp | BxCan::kAbom);  // out of init mode, auto bus-off recovery
}

TEST(BxCan, SendFillsAFreeMailbox) {
  CanRegs r{};
  BxCan can(r);
  proto::CanFrame f;
  f.id = 0x35A;
  f.len = 8;
  for (std::uint8_t i = 0; i < 8; ++i) f.data[i] = static_cast<std::uint8_t>(0x10 + i);
  EXPECT_FALSE(can.send(f));  // no mailbox empty
  r.TSR = 1u << 27;           // mailbox 1 empty
  ASSERT_TRUE(can.send(f));
  EXPECT_EQ(r.tx[1].TIR, (0x35Au << 21) | 1u);  // STID, TXRQ
  EXPECT_EQ(r.tx[1].TDTR, 8u);
  EXPECT_EQ(r.tx[1].TDLR, 0x13121110u);
  EXPECT_EQ(r.tx[1].TDHR, 0x17161514u);
  f.flags = proto::kFlagFd;
  EXPECT_FALSE(can.send(f));  // bxCAN has no FD
}

TEST(BxCan, ReceiveParsesAndReleases) {
  CanRegs r{};
  BxCan can(r);
  proto::CanFrame f;
  EXPECT_FALSE(can.receive(f));
  r.RF0R = 1;  // one pending
  r.rx[0].RIR = 0x423u << 21;
  r.rx[0].RDTR = 8;
  r.rx[0].RDLR = 0x04030205;
  r.rx[0].RDHR = 0x08070605;
  ASSERT_TRUE(can.receive(f));
  EXPECT_EQ(f.id, 0x423u);
  EXPECT_EQ(f.len, 8);
  EXPECT_EQ(f.data[0], 0x05);
  EXPECT_EQ(f.data[7], 0x08);
  EXPECT_TRUE(r.RF0R & BxCan::kRfom);
  r.rx[0].RIR = (0x1ABCDu << 3) | 4u;  // extended
  ASSERT_TRUE(can.receive(f));
  EXPECT_EQ(f.flags & proto::kFlagEff, proto::kFlagEff);
  EXPECT_EQ(f.id, 0x1ABCDu);
}

TEST(BxCan, FiltersAndErrorState) {
  CanRegs r{};
  BxCan can(r);
  ASSERT_TRUE(can.set_filter(3, {0x200, 0x700}));
  EXPECT_EQ(r.filter[3].R1, 0x200u << 21);
  EXPECT_EQ(r.filter[3].R2, (0x700u << 21) | 6u);
  EXPECT_TRUE(r.FA1R & (1u << 3));
  EXPECT_TRUE(r.FS1R & (1u << 3));
  EXPECT_FALSE(r.FM1R & (1u << 3));
  EXPECT_EQ(r.FMR & 1u, 0u);  // left filter init
  EXPECT_FALSE(can.set_filter(14, {}));
  r.ESR = (130u << 16) | 2u;
  EXPECT_EQ(can.state(), fw::hal::BusState::passive);
  EXPECT_EQ(can.error_count(), 130);
  r.ESR = 4u;
  EXPECT_EQ(can.state(), fw::hal::BusState::bus_off);
}

TEST(Iwdg, StartSequence) {
  IwdgRegs r{};
  Iwdg w(r);
  w.start(3, 100);
  EXPECT_EQ(r.PR, 3u);
  EXPECT_EQ(r.RLR, 100u);
  EXPECT_EQ(r.KR, 0xAAAAu);  // last: reload
  // A kick writes the reload key, and nothing else: clear KR, and a kick must write it again.
  r.KR = 0;
  const IwdgRegs before = r;
  w.kick();
  EXPECT_EQ(r.KR, 0xAAAAu);
  EXPECT_EQ(r.PR, before.PR);
  EXPECT_EQ(r.RLR, before.RLR);
}

TEST(FlashNv, ErasesPageProgramsAndLocks) {
  FlashRegs r{};
  r.CR = FlashNv::kLock;
  alignas(8) std::uint8_t page[FlashNv::kPageSize];
  std::memset(page, 0xFF, sizeof page);
  FlashNv nv(r, page, 127);
  const std::uint8_t data[13] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13};
  ASSERT_TRUE(nv.write(data, sizeof data));
  EXPECT_EQ(r.KEYR, 0xCDEF89ABu);   // unlocked with the second key last
  EXPECT_EQ(r.CR, FlashNv::kLock);  // locked again
  std::uint8_t back[13];
  ASSERT_TRUE(nv.read(back, sizeof back));
  EXPECT_EQ(std::memcmp(back, data, sizeof data), 0);
  EXPECT_EQ(page[13], 0xFF);  // the rest of the last double word stays erased
  r.SR = 1u << 7;             // PGSERR stuck: the write reports failure
  EXPECT_FALSE(nv.write(data, sizeof data));
}

#include "ad7147.hpp"
#include "strain_adc.hpp"

TEST(I2cAd7147, ReadsTwelveStagesOrReportsNoAck) {
  I2cRegs r{};
  I2c bus(r);
  Ad7147FrontEnd fe(bus);
  fw::hal::TriangleReading t{};
  r.ISR = I2c::kNackf;  // nobody answers
  fe.read(5, t);
  EXPECT_FALSE(t.connected);
  EXPECT_FALSE(t.acked);
  EXPECT_EQ(t.raw[0], 0);
  r.ISR = I2c::kTxis | I2c::kTc | I2c::kRxne;  // everything ready, every byte reads 0x4E
  r.RXDR = 0x4E;
  fe.read(5, t);
  EXPECT_TRUE(t.connected && t.acked);
  for (auto v : t.raw) EXPECT_EQ(v, 0x4E4E);
  // The last transfer was the read of 24 bytes from the chip of triangle 5 (0x2C + 1).
  EXPECT_EQ((r.CR2 >> 1) & 0x7Fu, 0x2Du);
  EXPECT_EQ((r.CR2 >> 16) & 0xFFu, 24u);
  EXPECT_TRUE(r.CR2 & (1u << 10));  // read
}

TEST(StrainAdc, ScalesTwelveBitsAndTimesOutToARail) {
  AdcRegs r{};
  StrainAdc adc(r);
  std::uint16_t raw[6];
  adc.read(raw);  // EOC never comes
  for (auto v : raw) EXPECT_EQ(v, 0);
  r.ISR = StrainAdc::kEoc;
  r.DR = 0x800;  // mid-scale
  adc.read(raw);
  for (auto v : raw) EXPECT_EQ(v, 0x8000);
  EXPECT_TRUE(r.CR & StrainAdc::kAdstart);
}

#include "internal_flash.hpp"
#include "layout.hpp"

TEST(InternalFlash, ErasesThePagesTouchedProgramsDoubleWordsAndLocks) {
  FlashRegs r{};
  r.CR = InternalFlash::kLock;
  static std::uint8_t mem[8 * InternalFlash::kPage];
  std::memset(mem, 0xFF, sizeof mem);
  int kicks = 0;
  static int* k = &kicks;
  InternalFlash fl(r, mem, sizeof mem, [] { ++*k; });
  ASSERT_TRUE(fl.erase(3000, 3000));  // pages 1 and 2
  EXPECT_EQ(kicks, 2);
  EXPECT_EQ(r.CR, InternalFlash::kLock);
  EXPECT_EQ(r.KEYR, 0xCDEF89ABu);
  const std::uint8_t data[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  ASSERT_TRUE(fl.program(4096, data, 16));
  std::uint8_t back[16];
  ASSERT_TRUE(fl.read(4096, back, 16));
  EXPECT_EQ(std::memcmp(back, data, 16), 0);
  EXPECT_FALSE(fl.program(4100, data, 8));         // not 8-byte aligned
  EXPECT_FALSE(fl.program(4096, data, 12));        // not whole double words
  EXPECT_FALSE(fl.read(sizeof mem - 4, back, 8));  // past the end
  EXPECT_FALSE(fl.erase(sizeof mem, 1));
  r.SR = 1u << 7;  // PGSERR stuck
  EXPECT_FALSE(fl.program(0, data, 8));
}

TEST(McuLayout, SlotsExecutionRegionAndNvPageDoNotOverlap) {
  // bootloader | meta 0 | meta 1 | exec | slot A | slot B | (free) | NV page, all page aligned
  const std::uint32_t starts[] = {
      0, kMcuLayout.meta_offset[0], kMcuLayout.meta_offset[1], kExecOffset, kMcuLayout.slot_offset[0], kMcuLayout.slot_offset[1], 0x3F800};
  const std::uint32_t sizes[] = {16384, 2048, 2048, kSlotSize, kSlotSize, kSlotSize, 2048};
  for (std::size_t i = 0; i < std::size(starts); ++i) {
    EXPECT_EQ(starts[i] % InternalFlash::kPage, 0u) << i;
    if (i + 1 < std::size(starts)) {
      EXPECT_LE(starts[i] + sizes[i], starts[i + 1]) << i;
    }
  }
  EXPECT_EQ(starts[6] + sizes[6], kFlashSize);
  EXPECT_EQ(0x08000000u + starts[6], 0x0803F800u);  // the NV page the apps' linker script names
}
