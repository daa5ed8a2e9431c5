// The bootloader (flashing over CAN): two image slots (A/B) and a metadata record naming the active
// one. Pure logic over a flash device; the board supplies the device, the CAN port and the reboot.
//
// It never bricks a board: an image is written into the slot that is not running, verified (CRC,
// header, board type, hardware) before it can be committed, and the metadata is double-buffered
// (two records with a sequence number; a torn write leaves the older one valid). At boot the active
// slot is checked again; a bad one falls back to the other valid slot, and with none the board stays
// in the bootloader and announces itself.
#pragma once
#include <array>
#include <cstdint>

#include "skinwbc/fw/frame_queue.hpp"
#include "skinwbc/proto/image.hpp"

namespace skinwbc::fw {

struct FlashLayout {
  std::uint32_t slot_offset[2];
  std::uint32_t slot_size;
  std::uint32_t meta_offset[2];  // two metadata records, each in its own erase unit
  std::uint32_t erase_unit;      // program granularity is 8 bytes
};

// What the bootloader needs from a flash device (offsets are device-relative).
template <class T>
concept FlashDevice = requires(T& f, std::uint32_t off, std::uint8_t* b, const std::uint8_t* cb, std::uint32_t n) {
  { f.read(off, b, n) } -> std::same_as<bool>;
  { f.erase(off, n) } -> std::same_as<bool>;
  { f.program(off, cb, n) } -> std::same_as<bool>;
};

struct BootMeta {
  std::uint32_t magic = 0x4154454Du;  // "META"
  std::uint32_t seq = 0;
  std::uint8_t active = 0;
  std::uint8_t pad[3] = {};
  std::uint32_t crc = 0;
  std::uint32_t compute_crc() const { return crc32(reinterpret_cast<const std::uint8_t*>(this), 12); }
  bool valid() const { return magic == 0x4154454Du && active < 2 && crc == compute_crc(); }
};
static_assert(sizeof(BootMeta) == 16);

enum class BootAction : std::uint8_t { none, reboot };

template <FlashDevice Flash>
class Bootloader {
 public:
  static constexpr std::size_t kQueue = 8;
  using Out = FrameQueue<kQueue>;

  Bootloader(Flash& flash, const FlashLayout& layout, proto::BoardType type, std::uint8_t hw_rev, std::uint8_t address)
      : flash_(flash), layout_(layout), type_(type), hw_rev_(hw_rev), address_(address) {
    load_meta();
  }

  std::uint8_t address() const { return address_; }
  std::uint8_t active_slot() const { return meta_.active; }

  // A slot holds a valid image for this board: header, board type, hardware, payload CRC.
  bool slot_valid(std::uint8_t s, proto::ImageHeader* out = nullptr) const {
    proto::ImageHeader h;
    if (!flash_.read(layout_.slot_offset[s], reinterpret_cast<std::uint8_t*>(&h), sizeof h)) return false;
    if (!h.self_consistent() || !h.runs_on(type_, hw_rev_) || h.payload_size > layout_.slot_size - sizeof h) return false;
    if (crc_of(layout_.slot_offset[s] + sizeof h, h.payload_size) != h.payload_crc) return false;
    if (out) *out = h;
    return true;
  }

  // The slot to boot, or -1 (stay in the bootloader). Falls back to the other valid slot and
  // records the fallback.
  int boot_slot() {
    if (slot_valid(meta_.active)) return meta_.active;
    const std::uint8_t other = static_cast<std::uint8_t>(1 - meta_.active);
    if (slot_valid(other)) {
      write_meta(other);
      return other;
    }
    return -1;
  }

  proto::BootState state() const {
    proto::BootState s;
    s.mode = proto::BoardState::bootloader;
    s.phase = phase_;
    s.active_slot = meta_.active;
    proto::ImageHeader h;
    for (std::uint8_t k = 0; k < 2; ++k)
      if (slot_valid(k, k == meta_.active ? &h : nullptr)) s.valid_slots = static_cast<std::uint8_t>(s.valid_slots | (1u << k));
    if (s.valid_slots & (1u << meta_.active)) s.version_major = h.major, s.version_minor = h.minor, s.version_patch = h.patch;
    return s;
  }
  void announce(Out& out) const { out.emit(state(), address_, proto::kHostAddress); }

  BootAction on_frame(const proto::CanFrame& f, Out& out) {
    if (proto::id_class(f.id) != proto::MsgClass::bootloader || proto::id_source(f.id) != proto::kHostAddress) return BootAction::none;
    const std::uint8_t dst = proto::id_low(f.id);
    if (dst != address_ && dst != proto::kBroadcastAddress) return BootAction::none;
    BootAction act = BootAction::none;
    proto::dispatch_in(
        f, [&](const auto& d) { act = command(d, out); }, Commands{});
    return act;
  }

  proto::BootPhase phase() const { return phase_; }

 private:
  using Commands = proto::TypeList<proto::BootEnter, proto::BootGetState, proto::BootBegin, proto::BootData, proto::BootQuery, proto::BootEnd,
                                   proto::BootCommit, proto::BootRollback, proto::BootReboot>;

  template <class D>
  BootAction command(const D& d, Out& out) {
    using M = decltype(D::msg);
    using namespace proto;
    if constexpr (std::is_same_v<M, BootEnter> || std::is_same_v<M, BootGetState>) {
      announce(out);
    } else if constexpr (std::is_same_v<M, BootBegin>) {
      target_ = static_cast<std::uint8_t>(slot_valid(meta_.active) ? 1 - meta_.active : meta_.active);
      if (d.msg.size > layout_.slot_size || d.msg.size < sizeof(proto::ImageHeader)) {
        phase_ = BootPhase::failed;
        // too large: the detail is the slot's size, so the host can say by how much; nothing was erased.
        return d.msg.size > layout_.slot_size ? error<M>(out, BootResult::too_large, layout_.slot_size)
                                              : error<M>(out, BootResult::truncated, d.msg.size);
      }
      if (!flash_.erase(layout_.slot_offset[target_], d.msg.size)) return error<M>(out, BootResult::flash_error, 0);
      size_ = d.msg.size;
      crc_ = d.msg.crc;
      committed_ = false;
      offset_ = 0;
      written_ = 0;
      fill_ = 0;
      phase_ = BootPhase::receiving;
      ack(out);
    } else if constexpr (std::is_same_v<M, BootData>) {
      if (phase_ != BootPhase::receiving) return BootAction::none;
      // seq is the frame's index in the image (offset / 7) mod 64, so a retransmitted window (after a
      // stale or duplicated ack) can never pass for the next one.
      // lost, stale or duplicated: ignore; the window's BootQuery says where to resume
      if (d.msg.seq != expected_seq()) return BootAction::none;
      const std::uint32_t n = size_ - offset_ < kBootDataBytes ? size_ - offset_ : kBootDataBytes;
      for (std::uint32_t i = 0; i < n; ++i) buf_[fill_++] = d.msg.data[i];
      offset_ += n;
      if (fill_ + kBootDataBytes > buf_.size() && !flush(false)) return error<BootData>(out, BootResult::flash_error, offset_);
    } else if constexpr (std::is_same_v<M, BootQuery>) {
      // The end of a window: program it now, while the host waits for this ack (a single-bank MCU
      // stalls during programming, so nothing should be arriving).
      if (phase_ == BootPhase::receiving && !flush(false)) return error<M>(out, BootResult::flash_error, offset_);
      ack(out);
    } else if constexpr (std::is_same_v<M, BootEnd>) {
      if (phase_ == BootPhase::verified) {  // a retransmitted BootEnd: same answer
        out.emit(BootVerified{verified_crc_, target_}, address_, kHostAddress);
        return BootAction::none;
      }
      if (phase_ != BootPhase::receiving || offset_ != size_) return error<M>(out, BootResult::truncated, offset_);
      if (fill_ && !flush(true)) return error<M>(out, BootResult::flash_error, offset_);
      const std::uint32_t crc = crc_of(layout_.slot_offset[target_], size_);
      proto::ImageHeader h;
      flash_.read(layout_.slot_offset[target_], reinterpret_cast<std::uint8_t*>(&h), sizeof h);
      phase_ = BootPhase::failed;
      if (crc != crc_) return error<M>(out, BootResult::crc_mismatch, crc);
      if (!h.self_consistent() || h.payload_size + sizeof h != size_) return error<M>(out, BootResult::bad_header, 0);
      if (h.board_type != static_cast<std::uint8_t>(type_)) return error<M>(out, BootResult::wrong_board, h.board_type);
      if (!h.runs_on(type_, hw_rev_)) return error<M>(out, BootResult::hw_incompatible, h.hw_compat);
      if (!slot_valid(target_)) return error<M>(out, BootResult::crc_mismatch, h.payload_crc);
      phase_ = BootPhase::verified;
      verified_crc_ = crc;
      out.emit(BootVerified{crc, target_}, address_, kHostAddress);
    } else if constexpr (std::is_same_v<M, BootCommit>) {
      if (committed_ && meta_.active == target_) {  // a retransmitted BootCommit: same answer
        announce(out);
        return BootAction::none;
      }
      if (phase_ != BootPhase::verified) return error<M>(out, BootResult::not_verified, 0);
      if (!write_meta(target_)) return error<M>(out, BootResult::flash_error, 0);
      phase_ = BootPhase::idle;
      committed_ = true;
      announce(out);
    } else if constexpr (std::is_same_v<M, BootRollback>) {
      const std::uint8_t other = static_cast<std::uint8_t>(1 - meta_.active);
      if (!slot_valid(other)) return error<M>(out, BootResult::not_verified, other);
      if (!write_meta(other)) return error<M>(out, BootResult::flash_error, 0);
      announce(out);
    } else if constexpr (std::is_same_v<M, BootReboot>) {
      return BootAction::reboot;
    }
    return BootAction::none;
  }

  template <class M>
  BootAction error(Out& out, proto::BootResult r, std::uint32_t detail) {
    out.emit(proto::BootError{M::info.disc_value, r, detail}, address_, proto::kHostAddress);
    return BootAction::none;
  }
  std::uint8_t expected_seq() const { return static_cast<std::uint8_t>((offset_ / proto::kBootDataBytes) & 63u); }
  void ack(Out& out) { out.emit(proto::BootAck{offset_, proto::kBootWindow}, address_, proto::kHostAddress); }
  // Programs the buffered bytes in 8-byte units and keeps the rest; at the end the tail is padded
  // with 0xFF.
  bool flush(bool last) {
    if (last)
      while (fill_ % 8) buf_[fill_++] = 0xFF;
    const std::uint32_t n = fill_ & ~7u;
    if (n == 0) return true;
    const bool ok = flash_.program(layout_.slot_offset[target_] + written_, buf_.data(), n);
    written_ += n;
    for (std::uint32_t i = n; i < fill_; ++i) buf_[i - n] = buf_[i];
    fill_ -= n;
    return ok;
  }
  std::uint32_t crc_of(std::uint32_t off, std::uint32_t n) const {
    std::uint32_t crc = 0;
    std::uint8_t chunk[256];
    for (std::uint32_t done = 0; done < n;) {
      const std::uint32_t k = n - done < sizeof chunk ? n - done : static_cast<std::uint32_t>(sizeof chunk);
      if (!flash_.read(off + done, chunk, k)) return ~crc;
      crc = crc32_update(crc, chunk, k);
      done += k;
    }
    return crc;
  }

  void load_meta() {
    BootMeta a, b;
    const bool va = flash_.read(layout_.meta_offset[0], reinterpret_cast<std::uint8_t*>(&a), sizeof a) && a.valid();
    const bool vb = flash_.read(layout_.meta_offset[1], reinterpret_cast<std::uint8_t*>(&b), sizeof b) && b.valid();
    if (va && (!vb || a.seq >= b.seq)) meta_ = a, meta_index_ = 0;
    else if (vb) meta_ = b, meta_index_ = 1;
    else meta_ = BootMeta{}, meta_.crc = meta_.compute_crc(), meta_index_ = 1;
  }
  // Writes the next record into the other copy: a torn write leaves the current one valid.
  bool write_meta(std::uint8_t active) {
    BootMeta m;
    m.seq = meta_.seq + 1;
    m.active = active;
    m.crc = m.compute_crc();
    const int idx = 1 - meta_index_;
    const std::uint32_t off = layout_.meta_offset[idx];
    if (!flash_.erase(off, layout_.erase_unit) || !flash_.program(off, reinterpret_cast<const std::uint8_t*>(&m), sizeof m)) return false;
    meta_ = m;
    meta_index_ = idx;
    return true;
  }

  Flash& flash_;
  FlashLayout layout_;
  proto::BoardType type_;
  std::uint8_t hw_rev_, address_;
  BootMeta meta_;
  int meta_index_ = 0;
  proto::BootPhase phase_ = proto::BootPhase::idle;
  std::uint8_t target_ = 0;
  std::uint32_t size_ = 0, crc_ = 0, offset_ = 0, written_ = 0;
  bool committed_ = false;
  std::uint32_t verified_crc_ = 0;
  // One window (kBootWindow x 7 bytes) plus a partial double word.
  std::array<std::uint8_t, (proto::kBootWindow * proto::kBootDataBytes + 7 + 7) / 8 * 8> buf_{};
  std::uint32_t fill_ = 0;
};

}  // namespace skinwbc::fw
