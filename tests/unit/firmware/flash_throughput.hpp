// Flashing throughput at 1 Mbit/s from exact frame bit lengths (vcan has no bit timing): our
// protocol, run as the real bootloader core and host session in memory, against iCub canLoader's
// scheme computed the same way.
#pragma once
#include <cstring>
#include <random>
#include <vector>

#include "bootloader/bootloader.hpp"
#include "skinwbc/io/flash_session.hpp"
#include "skinwbc/proto/bus.hpp"

namespace skinwbc::flashbench {

struct BusCount {
  std::uint64_t frames = 0, bits = 0, bytes = 0;
  double gaps_s = 0;  // idle time the scheme imposes (canLoader's 5 ms per line)
  double frames_per_kib() const { return static_cast<double>(frames) * 1024.0 / static_cast<double>(bytes); }
  double kib_per_s(double bitrate = 1e6) const { return static_cast<double>(bytes) / 1024.0 / (static_cast<double>(bits) / bitrate + gaps_s); }
};

struct RamFlash {
  std::vector<std::uint8_t> mem;
  explicit RamFlash(std::size_t n) : mem(n, 0xFF) {}
  bool read(std::uint32_t off, std::uint8_t* b, std::uint32_t n) const {
    if (off + n > mem.size()) return false;
    std::memcpy(b, mem.data() + off, n);
    return true;
  }
  bool erase(std::uint32_t off, std::uint32_t n) {
    if (off + n > mem.size()) return false;
    std::memset(mem.data() + off, 0xFF, n);
    return true;
  }
  bool program(std::uint32_t off, const std::uint8_t* b, std::uint32_t n) {
    if (off + n > mem.size()) return false;
    std::memcpy(mem.data() + off, b, n);
    return true;
  }
};

// A random-payload image (random bytes stuff like real code does) of `payload` bytes.
inline std::vector<std::uint8_t> random_image(std::size_t payload, std::uint32_t seed = 7) {
  std::mt19937 rng(seed);
  std::vector<std::uint8_t> p(payload);
  for (auto& b : p) b = static_cast<std::uint8_t>(rng());
  proto::ImageHeader h;
  h.board_type = static_cast<std::uint8_t>(proto::BoardType::skin);
  h.hw_compat = 0xFF;
  h.major = 1;
  h.payload_size = static_cast<std::uint32_t>(payload);
  h.payload_crc = crc32(p.data(), p.size());
  h.header_crc = h.compute_crc();
  std::vector<std::uint8_t> img(sizeof h + payload);
  std::memcpy(img.data(), &h, sizeof h);
  std::memcpy(img.data() + sizeof h, p.data(), payload);
  return img;
}

// Flashes `img` from BootBegin to the commit's answer, counting every frame both ways. `drop` of
// the frames each way are lost; `timeouts` counts the host's silent timeouts.
inline BusCount ours(const std::vector<std::uint8_t>& img, double drop = 0, std::uint32_t seed = 1, int* timeouts = nullptr, bool* ok = nullptr) {
  constexpr std::uint32_t kSlot = 1u << 20;
  const fw::FlashLayout layout{{0, kSlot}, kSlot, {2 * kSlot, 2 * kSlot + 4096}, 4096};
  RamFlash flash(2 * kSlot + 8192);
  fw::Bootloader<RamFlash> bl(flash, layout, proto::BoardType::skin, 1, 4);
  fw::Bootloader<RamFlash>::Out out;
  io::FlashSession s(4, img, false);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0, 1);
  BusCount c;
  c.bytes = img.size();
  std::uint64_t t = 0;
  int quiet = 0;
  for (; t < 100000000 && !s.finished(); t += 1) {
    const auto tx = s.poll(t);
    quiet = tx.empty() ? quiet : 0;
    for (const auto& f : tx) {
      ++c.frames, c.bits += proto::frame_bits(f);
      if (U(rng) < drop) continue;
      bl.on_frame(f, out);
      proto::CanFrame r;
      while (out.pop(r)) {
        ++c.frames, c.bits += proto::frame_bits(r);
        if (U(rng) >= drop) s.receive(r);
      }
    }
    // With nothing in flight and nothing to send, jump to the host's timeout.
    if (tx.empty() && !s.finished()) {
      if (timeouts) ++*timeouts;
      t += 100;
    }
  }
  if (ok) *ok = s.step() == io::FlashSession::Step::done;
  return c;
}

// canLoader (iCub): 6 image bytes a frame (2 bytes of command and length, 8 on the wire), one ack
// per 16-byte Intel HEX line, 5 ms between lines. Its per-line address frame is left out, in its
// favour.
inline BusCount canloader(const std::vector<std::uint8_t>& img) {
  BusCount c;
  c.bytes = img.size();
  for (std::size_t line = 0; line < img.size(); line += 16) {
    const std::size_t n = img.size() - line < 16 ? img.size() - line : 16;
    for (std::size_t o = 0; o < n; o += 6) {
      proto::CanFrame f{};
      f.id = 0x700 | 0x0F;
      f.len = static_cast<std::uint8_t>(2 + (n - o < 6 ? n - o : 6));
      f.data[0] = 0x02;
      f.data[1] = static_cast<std::uint8_t>(f.len - 2);
      for (std::size_t i = 0; i + 2 < f.len; ++i) f.data[2 + i] = img[line + o + i];
      ++c.frames, c.bits += proto::frame_bits(f);
    }
    proto::CanFrame ack{};
    ack.id = 0x7F0;
    ack.len = 2;
    ack.data[0] = 0x02;
    ack.data[1] = 1;
    ++c.frames, c.bits += proto::frame_bits(ack);
    c.gaps_s += 0.005;
  }
  return c;
}

}  // namespace skinwbc::flashbench
