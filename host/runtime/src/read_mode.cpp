#include "skinwbc/runtime/read_mode.hpp"

#include <algorithm>
#include <array>

#include "skinwbc/proto/codec.hpp"
#include "skinwbc/runtime/control_loop.hpp"

namespace skinwbc::runtime {

CanBuses::CanBuses(const rt::ControllerConfig& c, std::vector<std::string>& warnings) {
  for (const auto& b : c.buses) {
    buses_.push_back(std::make_unique<io::CanBus>(b.interface));
    // Kernel acceptance filters: only frames whose source is one of this bus's boards.
    std::vector<std::uint32_t> ids, masks;
    for (const auto& bd : b.boards) ids.push_back(proto::make_id(proto::MsgClass{}, bd.address, 0)), masks.push_back(0x0F0);
    // Following: the master's SYNCs too (the host side's, as a SYNC always is).
    if (c.rt.mode == rt::LoopMode::follow) ids.push_back(proto::make_id(proto::MsgClass::sync, proto::kHostAddress, 0)), masks.push_back(0x7F0);
    if (!buses_.back()->set_filters(ids.data(), masks.data(), static_cast<int>(ids.size())))
      warnings.push_back(b.interface + ": acceptance filters refused; filtering in software");
  }
}

void CanBuses::write(const ControlLoop& loop) {
  std::array<proto::CanFrame, 16> out;  // a bus's torque frames
  for (std::size_t b = 0; b < buses_.size(); ++b) {
    int n = 0;
    for (std::size_t i = 0; i < loop.frames().size() && n < static_cast<int>(out.size()); ++i)
      if (loop.bus_of(i) == static_cast<int>(b)) out[static_cast<std::size_t>(n++)] = loop.frames()[i];
    if (n) buses_[b]->send_batch(out.data(), n);
  }
}

ReadMode::ReadMode(const rt::ControllerConfig& c, const volatile std::sig_atomic_t& stop, double seconds)
    : period_ns_(static_cast<std::int64_t>(1e9 / c.rt.rate_hz)),
      sync_timeout_ns_(static_cast<std::int64_t>(c.rt.sync_timeout_ms * 1e6)),
      stop_(stop),
      seconds_(seconds),
      clock_(period_ns_),
      t0_(rt::now_ns()) {}

void ReadMode::await_answers(CanBuses& buses, rt::SensorHub& hub) {
  const std::int64_t deadline = woke_ + sync_timeout_ns_;
  for (;;) {
    if (hub.motors_complete(static_cast<std::uint8_t>(cycle_)) && hub.sensors_answered()) return;
    if (rt::now_ns() > deadline) {
      ++sync_timeouts_;
      return;
    }
    // One bus: block until a frame or the deadline (a frame wakes the poll; in UML a short timeout
    // costs a timer tick). Several: poll each briefly in turn.
    const auto left_us = static_cast<int>(std::clamp<std::int64_t>((deadline - rt::now_ns()) / 1000, 1, 1'000'000));
    buses.poll(left_us, [&](int b, const proto::CanFrame& f) { hub.on_frame(b, f, sync_time()); });
  }
}

namespace {

class Periodic final : public ReadMode {
 public:
  using ReadMode::ReadMode;
  bool read(CanBuses& buses, rt::SensorHub& hub, rt::LoopStats& stats) override {
    woke_ = clock_.wait(stats);
    buses.drain([&](int b, const proto::CanFrame& f) { hub.on_frame(b, f, woke_); });
    return true;
  }
  const char* name() const override { return "periodic"; }
  bool lock_step() const override { return false; }
};

class SyncMaster final : public ReadMode {
 public:
  SyncMaster(const rt::ControllerConfig& c, const volatile std::sig_atomic_t& stop, double seconds) : ReadMode(c, stop, seconds) {}
  bool read(CanBuses& buses, rt::SensorHub& hub, rt::LoopStats& stats) override {
    woke_ = clock_.pace(stats);  // a SYNC per period, never faster
    ++cycle_;
    hub.on_sync(cycle_);
    for (std::size_t b = 0; b < buses.size(); ++b) buses[b].send(*proto::encode(proto::Sync{cycle_}, proto::kHostAddress));
    await_answers(buses, hub);
    return true;
  }
  const char* name() const override { return "lock step (SYNC master)"; }
};

class Follow final : public ReadMode {
 public:
  using ReadMode::ReadMode;
  // The master's next SYNC (its cycle number), frames before it taken in as they come.
  bool read(CanBuses& buses, rt::SensorHub& hub, rt::LoopStats&) override {
    bool synced = false;
    while (!synced && running())
      buses.poll(100'000, [&](int b, const proto::CanFrame& f) {
        if (const auto s = proto::decode<proto::Sync>(f)) cycle_ = s->msg.cycle, synced = true, hub.on_sync(cycle_);
        else hub.on_frame(b, f, sync_time());
      });
    if (!synced) return false;
    woke_ = rt::now_ns();
    await_answers(buses, hub);
    return true;
  }
  const char* name() const override { return "lock step (following the SYNC master)"; }
};

}  // namespace

std::unique_ptr<ReadMode> make_read_mode(const rt::ControllerConfig& c, const volatile std::sig_atomic_t& stop, double seconds) {
  switch (c.rt.mode) {
    case rt::LoopMode::sync: return std::make_unique<SyncMaster>(c, stop, seconds);
    case rt::LoopMode::follow: return std::make_unique<Follow>(c, stop, seconds);
    default: return std::make_unique<Periodic>(c, stop, seconds);
  }
}

}  // namespace skinwbc::runtime
