// A lock-free single-producer single-consumer ring of trivially copyable items: the hand-off
// between the real-time thread and the DDS thread. Neither side ever waits; a full queue refuses
// the item and counts it.
#pragma once
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace skinwbc::rt {

template <class T, std::size_t N>
class SpscQueue {
  static_assert(std::is_trivially_copyable_v<T>);
  static_assert(N >= 2 && (N & (N - 1)) == 0, "capacity: a power of two");

 public:
  // Producer side.
  bool push(const T& v) {
    const std::size_t h = head_.load(std::memory_order_relaxed);
    if (h - tail_.load(std::memory_order_acquire) == N) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    items_[h & (N - 1)] = v;
    head_.store(h + 1, std::memory_order_release);
    return true;
  }
  // Consumer side.
  bool pop(T& out) {
    const std::size_t t = tail_.load(std::memory_order_relaxed);
    if (t == head_.load(std::memory_order_acquire)) return false;
    out = items_[t & (N - 1)];
    tail_.store(t + 1, std::memory_order_release);
    return true;
  }
  std::size_t size() const { return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire); }
  std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }
  static constexpr std::size_t capacity() { return N; }

 private:
  alignas(64) std::atomic<std::size_t> head_{0};
  alignas(64) std::atomic<std::size_t> tail_{0};
  alignas(64) std::atomic<std::uint64_t> dropped_{0};
  std::array<T, N> items_{};
};

// The newest value from one writer to one reader (a triple buffer): the writer never waits and the
// reader always gets the latest complete value, or nothing new.
template <class T>
class Latest {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  void write(const T& v) {
    buf_[back_] = v;
    publish();
  }
  // In place: fill back(), then publish() it (no copy of a large T).
  T& back() { return buf_[back_]; }
  void publish() {
    // Swap the back buffer with the middle one, marking it fresh.
    back_ = middle_.exchange(back_ | kFresh, std::memory_order_acq_rel) & kIndex;
  }
  // true when a value newer than the last read was taken.
  bool read(T& out) {
    if (!(middle_.load(std::memory_order_relaxed) & kFresh)) return false;
    front_ = middle_.exchange(front_, std::memory_order_acq_rel) & kIndex;
    out = buf_[front_];
    return true;
  }

 private:
  static constexpr unsigned kFresh = 4, kIndex = 3;
  std::array<T, 3> buf_{};
  unsigned back_ = 0, front_ = 1;
  alignas(64) std::atomic<unsigned> middle_{2};
};

}  // namespace skinwbc::rt
