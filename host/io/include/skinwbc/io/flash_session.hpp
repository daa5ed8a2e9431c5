// The host side of flashing one board, without any transport: feed it the board's frames and the
// time, send what it returns. A window is kBootWindow data frames closed by a BootQuery; the
// board's one BootAck says where the next window starts (go-back-N: a lost frame means resending
// from it). A lost query or ack: BootQuery again after a silent timeout, a bounded number of
// retries, then a clear failure.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "skinwbc/common/crc32.hpp"
#include "skinwbc/proto/codec.hpp"

namespace skinwbc::io {

class FlashSession {
 public:
  enum class Step { begin, data, end, commit, reboot, done, failed };

  FlashSession(std::uint8_t address, std::vector<std::uint8_t> image, bool reboot = true)
      : addr_(address), image_(std::move(image)), reboot_(reboot) {}

  // Frames to send now (call after each receive and periodically); now_ms drives the timeouts.
  std::vector<proto::CanFrame> poll(std::uint64_t now_ms) {
    std::vector<proto::CanFrame> tx;
    if (step_ == Step::done || step_ == Step::failed) return tx;
    // Verifying reads the whole slot back: give it longer than a window ack.
    const std::uint64_t timeout = step_ == Step::end || step_ == Step::commit ? 10 * timeout_ms_ : timeout_ms_;
    if (waiting_ && now_ms - sent_ms_ < timeout) return tx;
    if (waiting_) {  // timed out
      if (++retries_ > kMaxRetries) return fail("board " + std::to_string(addr_) + " stopped answering"), tx;
      if (step_ == Step::data) {
        push(tx, proto::BootQuery{});
        return mark(now_ms), tx;
      }
      resend_ = true;
    }
    switch (step_) {
      case Step::begin: push(tx, proto::BootBegin{static_cast<std::uint32_t>(image_.size()), crc32_of_image()}); break;
      case Step::data: {
        proto::BootData d;
        std::uint32_t off = offset_;
        for (std::uint8_t k = 0; k < proto::kBootWindow && off < image_.size(); ++k) {
          d.seq = static_cast<std::uint8_t>((off / proto::kBootDataBytes) & 63u);  // the frame's index in the image
          d.data = {};
          for (std::uint32_t i = 0; i < proto::kBootDataBytes && off + i < image_.size(); ++i) d.data[i] = image_[off + i];
          push(tx, d);
          off += proto::kBootDataBytes;
          ++data_frames_;
        }
        sent_end_ = off;
        push(tx, proto::BootQuery{});  // closes the window: the board programs it and acks
        break;
      }
      case Step::end: push(tx, proto::BootEnd{}); break;
      case Step::commit: push(tx, proto::BootCommit{}); break;
      case Step::reboot:
        push(tx, proto::BootReboot{});
        step_ = Step::done;
        return tx;
      default: break;
    }
    resend_ = false;
    return mark(now_ms), tx;
  }

  // A frame from the bus.
  void receive(const proto::CanFrame& f) {
    if (proto::id_class(f.id) != proto::MsgClass::bootloader || proto::id_source(f.id) != addr_) return;
    proto::dispatch(f, [&](const auto& d) {
      using M = decltype(std::remove_cvref_t<decltype(d)>::msg);
      if constexpr (std::is_same_v<M, proto::BootAck>) {
        // An ack never moves us back past the last acknowledged offset: the board's resume point
        // after a lost frame is never below it, a stale (delayed, duplicated) ack always is.
        if ((step_ == Step::begin || step_ == Step::data) && d.msg.next_offset >= offset_) {
          if (d.msg.next_offset < sent_end_) ++rewinds_;  // resend from there: frames were lost
          offset_ = d.msg.next_offset;
          step_ = offset_ >= image_.size() ? Step::end : Step::data;
          waiting_ = false;
          retries_ = 0;
        }
      } else if constexpr (std::is_same_v<M, proto::BootVerified>) {
        if (step_ == Step::end) step_ = Step::commit, waiting_ = false, retries_ = 0, board_crc_ = d.msg.crc;
      } else if constexpr (std::is_same_v<M, proto::BootState>) {
        if (step_ == Step::commit) step_ = reboot_ ? Step::reboot : Step::done, waiting_ = false;
      } else if constexpr (std::is_same_v<M, proto::BootError>) {
        std::string why = result_text(d.msg.result);
        if (d.msg.result == proto::BootResult::too_large)  // the detail is the slot's size
          why += ": the image is " + std::to_string(image_.size()) + " bytes, the slot holds " + std::to_string(d.msg.detail);
        fail("board " + std::to_string(addr_) + ": " + why);
      }
    });
  }

  Step step() const { return step_; }
  bool finished() const { return step_ == Step::done || step_ == Step::failed; }
  const std::string& error() const { return error_; }
  std::uint32_t offset() const { return offset_; }
  std::size_t size() const { return image_.size(); }
  std::uint64_t data_frames() const { return data_frames_; }
  std::uint32_t rewinds() const { return rewinds_; }
  void set_timeout_ms(std::uint64_t t) { timeout_ms_ = t; }

  static const char* result_text(proto::BootResult r) {
    switch (r) {
      case proto::BootResult::bad_unlock: return "bad unlock word";
      case proto::BootResult::too_large: return "image too large for the slot";
      case proto::BootResult::wrong_board: return "image is for another board type";
      case proto::BootResult::bad_header: return "bad image header";
      case proto::BootResult::crc_mismatch: return "CRC mismatch after writing";
      case proto::BootResult::not_verified: return "nothing verified to commit";
      case proto::BootResult::flash_error: return "flash write failed";
      case proto::BootResult::sequence: return "sequence error";
      case proto::BootResult::truncated: return "image truncated";
      case proto::BootResult::hw_incompatible: return "image not for this hardware revision";
      default: return "error";
    }
  }

 private:
  static constexpr int kMaxRetries = 20;
  template <class M>
  void push(std::vector<proto::CanFrame>& tx, const M& m) {
    tx.push_back(*proto::encode(m, proto::kHostAddress, addr_));
  }
  std::uint32_t crc32_of_image() const { return crc32(image_.data(), image_.size()); }
  void mark(std::uint64_t now) {
    waiting_ = true;
    sent_ms_ = now;
  }
  void fail(const std::string& why) {
    step_ = Step::failed;
    error_ = why;
  }

  std::uint8_t addr_;
  std::vector<std::uint8_t> image_;
  bool reboot_;
  Step step_ = Step::begin;
  bool waiting_ = false, resend_ = false;
  std::uint64_t sent_ms_ = 0, timeout_ms_ = 100, data_frames_ = 0;
  int retries_ = 0;
  std::uint32_t offset_ = 0, sent_end_ = 0, board_crc_ = 0, rewinds_ = 0;
  std::string error_;
};

}  // namespace skinwbc::io
