// The bootloader of the STM32L4 boards (built once per board type): flashing over CAN into the A/B
// slots (layout.hpp), then a copy of the active slot into the execution region and a jump to it.
// It stays when the app asked (BootEnter), when a command for it arrives within 100 ms, or when no
// slot holds a valid image; then it announces itself every second.
#include "board.hpp"
#include "internal_flash.hpp"
#include "skinwbc/fw/config_store.hpp"
#include "layout.hpp"
#if defined(SKINWBC_BOOT_FT)
#include "ft/ft_app.hpp"
using Config = skinwbc::fw::FtConfig;
constexpr auto kBoardType = skinwbc::proto::BoardType::ft;
#else
#include "skin/skin_app.hpp"
using Config = skinwbc::fw::SkinConfig;
constexpr auto kBoardType = skinwbc::proto::BoardType::skin;
#endif

using namespace skinwbc;
using namespace skinwbc::stm32;
using Loader = fw::Bootloader<InternalFlash>;

namespace {
Iwdg g_wd(at<IwdgRegs>(kIwdg));
void kick() { g_wd.kick(); }

std::uint32_t crc_of(const InternalFlash& fl, std::uint32_t off, std::uint32_t n) {
  std::uint32_t crc = 0;
  std::uint8_t chunk[256];
  for (std::uint32_t done = 0; done < n; done += sizeof chunk) {
    const std::uint32_t k = n - done < sizeof chunk ? n - done : static_cast<std::uint32_t>(sizeof chunk);
    if (!fl.read(off + done, chunk, k)) return ~crc;
    crc = crc32_update(crc, chunk, k);
  }
  return crc;
}

// The execution region holds the slot's payload (the same bytes, by CRC), copying it when not.
bool install(InternalFlash& fl, std::uint8_t slot, const proto::ImageHeader& h) {
  const std::uint32_t n = h.payload_size;
  if (n > kSlotSize || crc_of(fl, kExecOffset, n) == h.payload_crc) return n <= kSlotSize;
  if (!fl.erase(kExecOffset, n)) return false;
  std::uint8_t chunk[256];
  for (std::uint32_t done = 0; done < n; done += sizeof chunk) {
    kick();
    std::uint32_t k = n - done < sizeof chunk ? n - done : static_cast<std::uint32_t>(sizeof chunk);
    if (!fl.read(kMcuLayout.slot_offset[slot] + sizeof h + done, chunk, k)) return false;
    while (k % 8) chunk[k++] = 0xFF;
    if (!fl.program(kExecOffset + done, chunk, k)) return false;
  }
  return crc_of(fl, kExecOffset, n) == h.payload_crc;
}

// An app's vector table: its stack in RAM and its reset handler (Thumb) inside the region.
bool plausible(std::uintptr_t vtor) {
  const std::uint32_t sp = at<std::uint32_t>(vtor), pc = at<std::uint32_t>(vtor + 4);
  return sp > 0x20000000u && sp <= 0x20010000u && (pc & 1u) && pc > vtor && pc < vtor + kSlotSize;
}

[[noreturn]] void jump(std::uintptr_t vtor) {
  at<std::uint32_t>(0xE000E010) = 0;                                 // SysTick off: the app starts its own
  at<std::uint32_t>(0xE000ED08) = static_cast<std::uint32_t>(vtor);  // VTOR
  const std::uint32_t sp = at<std::uint32_t>(vtor), pc = at<std::uint32_t>(vtor + 4);
  asm volatile("msr msp, %0\n bx %1" : : "r"(sp), "r"(pc) : "memory");
  __builtin_unreachable();
}
}  // namespace

[[noreturn]] void firmware_main() {
  static BxCan can(at<CanRegs>(kCan1));
  static FlashNv nv(at<FlashRegs>(kFlash), _nv_page, kNvPageNumber);
  static InternalFlash flash(at<FlashRegs>(kFlash), reinterpret_cast<std::uint8_t*>(kFlashBase), kFlashSize, kick);
  static SysTickClock clock;
  SysTickClock::start();
  can.init();
  can.set_filter(0, {proto::make_id(proto::MsgClass::bootloader, 0, 0), 0x7u << 8});  // class 7 only
  g_wd.start();
  bool stay = at<std::uint32_t>(kBootRequestAddress) == kBootStayMagic;
  at<std::uint32_t>(kBootRequestAddress) = 0;
  Config cfg;
  if (!fw::load_config(nv, cfg)) cfg = Config{};
  const auto id = identity(cfg.address);
  static Loader bl(flash, kMcuLayout, kBoardType, id.hw_rev, cfg.address);
  static Loader::Out out;
  auto drain = [&] {
    proto::CanFrame f;
    while (out.pop(f)) wait_for([&] { return can.send(f); });
  };
  bl.announce(out);
  drain();
  const std::uint32_t t0 = clock.now_us();
  std::uint32_t last_announce = t0;
  for (;;) {
    g_wd.kick();
    const std::uint32_t now = clock.now_us();
    if (!stay && now - t0 > 100000) {
      const int slot = bl.boot_slot();
      proto::ImageHeader h;
      if (slot >= 0 && bl.slot_valid(static_cast<std::uint8_t>(slot), &h) && install(flash, static_cast<std::uint8_t>(slot), h) &&
          plausible(kFlashBase + kExecOffset))
        jump(kFlashBase + kExecOffset);
      stay = true;  // nothing bootable: stay and be flashed
    }
    if (stay && now - last_announce > 1000000) {
      bl.announce(out);
      last_announce = now;
    }
    proto::CanFrame f;
    while (can.receive(f)) {
      const std::uint8_t dst = proto::id_low(f.id);
      if (proto::id_source(f.id) == proto::kHostAddress && (dst == cfg.address || dst == proto::kBroadcastAddress)) stay = true;
      if (bl.on_frame(f, out) == fw::BootAction::reboot) {
        drain();
        system_reset();
      }
      drain();
    }
  }
}
