// Lock step: which SYNC a sample answers. A sensor board stamps each sample with the low bits of
// the SYNC cycle it answers (`seq`: 8 bits F/T, 6 bits skin); the host, which knows the newest
// SYNC, resolves the stamp to the whole cycle and so pairs every sample with its own SYNC, however
// late it comes. A board answers its SYNCs in order, so the sample after the one of cycle L names
// the first cycle after L with those bits. When several cycles with those bits lie between L and
// the newest SYNC (the board was silent for 2^bits cycles or more), the board is either working
// off a backlog (a stall) or answering the newest SYNCs again (it restarted or lost SYNCs). It is
// taken to work off a backlog, so never filed under a newer cycle, until 2^bits / 4 samples in a
// row are each at most one SYNC late as the newest: an on-time board's pattern, which a backlog
// shows only if it stands still at the SYNC rate within one cycle of a multiple of 2^bits late.
// A backlog's lateness may stay or grow for a while (the board no faster than the host).
#pragma once
#include <cstdint>

namespace skinwbc::proto {

// The count and sum of the SYNC cycles in [from, to) that samples answered: a board and the host
// that filed its samples compute it apart, and equal digests say every sample of the window was
// filed under the SYNC it answers (the HIL tests' oracle, SKINWBC_SYNC_DIGEST=FROM:TO).
struct SyncDigest {
  std::uint32_t from = 0, to = 0;
  std::uint64_t count = 0, sum = 0;
  constexpr void add(std::uint32_t cycle) {
    if (cycle - from < to - from) ++count, sum += cycle;
  }
  // "FROM:TO" (decimal, FROM < TO); anything else, or null: an empty window.
  static constexpr SyncDigest window(const char* text) {
    SyncDigest d;
    if (!text) return d;
    std::uint64_t v[2] = {0, 0};
    int k = 0, digits = 0;
    for (const char* c = text; *c; ++c) {
      if (*c == ':' && k == 0 && digits) k = 1, digits = 0;
      else if (*c >= '0' && *c <= '9' && (v[k] = v[k] * 10 + static_cast<std::uint64_t>(*c - '0')) <= 0xFFFFFFFFu) ++digits;
      else return d;
    }
    if (k == 1 && digits && v[0] < v[1]) d.from = static_cast<std::uint32_t>(v[0]), d.to = static_cast<std::uint32_t>(v[1]);
    return d;
  }
};

class SyncCycle {
 public:
  explicit constexpr SyncCycle(unsigned bits) : mask_((1u << bits) - 1u) {}

  // A sample stamped `stamp` came while `newest` was the newest SYNC. Returns its whole cycle.
  constexpr std::uint32_t on_sample(std::uint32_t stamp, std::uint32_t newest) {
    stamp &= mask_;
    const std::uint32_t latest = newest - ((newest - stamp) & mask_);  // the latest at or before the newest
    std::uint32_t c = latest;
    if (have_) {
      const std::uint32_t next = last_ + 1u + ((stamp - last_ - 1u) & mask_);  // the first after the last sample
      const bool after_last = static_cast<std::int32_t>(newest - next) >= 0;
      const bool ambiguous = after_last && next != latest;
      newest_on_time_ = ambiguous && newest - latest <= 1u ? newest_on_time_ + 1u : 0u;
      if (after_last && newest_on_time_ <= (mask_ + 1u) / 4u) c = next;  // a backlog, unless on time as the newest
      const std::int32_t gap = static_cast<std::int32_t>(c - last_);
      if (gap > 0) {
        const auto g = static_cast<std::uint32_t>(gap);
        if (period_ && g % period_ == 0) missed_ += g / period_ - 1u;  // samples lost: the schedule stands
        else period_ = g;                                              // a new period or phase
      }
    }
    if (newest != c) ++late_;
    else ++on_time_;
    last_ = c, have_ = true;
    digest.add(c);
    return c;
  }
  // Expected to answer SYNC `cycle` (its next sample, one period after its last), and not yet.
  constexpr bool due(std::uint32_t cycle) const { return have_ && period_ && last_ + period_ == cycle; }
  constexpr bool started() const { return have_; }
  constexpr std::uint32_t last() const { return last_; }        // the whole cycle of the last sample
  constexpr std::uint32_t period() const { return period_; }    // cycles between samples (0: not yet two)
  constexpr std::uint64_t on_time() const { return on_time_; }  // samples that came before the next SYNC
  constexpr std::uint64_t late() const { return late_; }        // samples that came after it
  constexpr std::uint32_t missed() const { return missed_; }    // due samples that never came
  SyncDigest digest;                                            // of the cycles the samples were filed under

 private:
  std::uint32_t mask_;
  std::uint32_t last_ = 0, period_ = 0, missed_ = 0, newest_on_time_ = 0;  // ambiguous samples in a row on time as the newest
  std::uint64_t on_time_ = 0, late_ = 0;
  bool have_ = false;
};

inline constexpr unsigned kFtSyncBits = 8, kSkinSyncBits = 6;

}  // namespace skinwbc::proto
