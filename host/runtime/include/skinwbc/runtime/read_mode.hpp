// The controller's transport and clock: its CAN buses, and the three ways a cycle reads its inputs
// (rt.mode), as strategies behind one interface (ros2_control's hardware-interface side):
//   periodic  sleep to the next period, then take what has arrived;
//   sync      the SYNC master: pace to the rate, send SYNC k, then wait for every motor board's
//             answer to k and every due sensor's (their samples name their SYNC), or the timeout;
//   follow    wait for the master's next SYNC (its number is the cycle), then as sync.
// In lock step time is the SYNC count (t0 + k periods): a guest that stalls (UML) never makes an
// input look stale. Nothing here allocates after construction.
#pragma once
#include <csignal>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "skinwbc/io/can_bus.hpp"
#include "skinwbc/rt/config.hpp"
#include "skinwbc/rt/loop_stats.hpp"
#include "skinwbc/rt/periodic.hpp"
#include "skinwbc/rt/sensor_hub.hpp"

namespace skinwbc::runtime {

class ControlLoop;

// One io::CanBus a configured bus, its kernel filter set to that bus's boards (and, following, to
// the master's SYNCs).
class CanBuses {
 public:
  // Throws naming the interface that cannot be opened; a refused filter is a warning.
  CanBuses(const rt::ControllerConfig& c, std::vector<std::string>& warnings);
  std::size_t size() const { return buses_.size(); }
  io::CanBus& operator[](std::size_t i) { return *buses_[i]; }
  // Waits up to timeout_us for a frame (one bus: blocks on it; several: polls each 200 us in
  // turn), then hands every frame to on_frame(bus, frame).
  template <class OnFrame>
  void poll(int timeout_us, OnFrame&& on_frame) {
    proto::CanFrame f;
    for (std::size_t b = 0; b < buses_.size(); ++b) {
      if (!buses_[b]->wait(buses_.size() == 1 ? timeout_us : 200)) continue;
      while (buses_[b]->receive(f)) on_frame(static_cast<int>(b), f);
    }
  }
  // Every frame that has arrived, without waiting.
  template <class OnFrame>
  void drain(OnFrame&& on_frame) {
    proto::CanFrame f;
    for (std::size_t b = 0; b < buses_.size(); ++b)
      while (buses_[b]->receive(f)) on_frame(static_cast<int>(b), f);
  }
  // The loop's torque frames, one system call a bus.
  void write(const ControlLoop& loop);

 private:
  std::vector<std::unique_ptr<io::CanBus>> buses_;
};

class ReadMode {
 public:
  // stop: the caller's flag (a signal handler's); seconds: the run's length from now (0: no end).
  ReadMode(const rt::ControllerConfig& c, const volatile std::sig_atomic_t& stop, double seconds);
  virtual ~ReadMode() = default;
  // This cycle's inputs into the hub; false when the run ends first (follow: no SYNC came).
  virtual bool read(CanBuses& buses, rt::SensorHub& hub, rt::LoopStats& stats) = 0;
  virtual const char* name() const = 0;
  virtual bool lock_step() const { return true; }
  // The stamp of this cycle's inputs, read at read_done: the SYNC count's time in lock step.
  std::int64_t stamp(std::int64_t read_done) const { return lock_step() ? sync_time() : read_done; }
  std::int64_t woke() const { return woke_; }     // when the cycle woke
  std::uint32_t cycle() const { return cycle_; }  // the SYNC number (lock step), else 0
  std::uint64_t sync_timeouts() const { return sync_timeouts_; }
  // After the cycle's work: its compute time; periodic mode counts an overrun.
  void done(rt::LoopStats& stats, std::int64_t read_done) { clock_.done(stats, woke_, read_done, !lock_step()); }
  std::int64_t period_ns() const { return period_ns_; }
  std::int64_t t0() const { return t0_; }
  bool running() const { return !stop_ && (seconds_ <= 0 || rt::now_ns() - t0_ < static_cast<std::int64_t>(seconds_ * 1e9)); }

 protected:
  std::int64_t sync_time() const { return t0_ + static_cast<std::int64_t>(cycle_) * period_ns_; }
  // Every motor board's answer to this SYNC and every due sensor's, or rt.sync_timeout_ms.
  void await_answers(CanBuses& buses, rt::SensorHub& hub);

  const std::int64_t period_ns_, sync_timeout_ns_;
  const volatile std::sig_atomic_t& stop_;
  const double seconds_;
  rt::PeriodicClock clock_;
  const std::int64_t t0_;  // after the clock, as the controller has always taken it
  std::int64_t woke_ = 0;
  std::uint32_t cycle_ = 0;
  std::uint64_t sync_timeouts_ = 0;
};

// The strategy of c.rt.mode.
std::unique_ptr<ReadMode> make_read_mode(const rt::ControllerConfig& c, const volatile std::sig_atomic_t& stop, double seconds);

}  // namespace skinwbc::runtime
