// The board main loop, the same on every board: receive -> (on SYNC, or on the clock) sample ->
// app -> transmit. Lock-step: the app's time is the SYNC cycle (1 ms each), so a slow host or bus
// changes nothing; free-running: the board's own clock.
#pragma once
#include <cstdint>

#include "skinwbc/fw/board_app.hpp"
#include "skinwbc/fw/config_store.hpp"
#include "skinwbc/fw/frame_queue.hpp"
#include "skinwbc/fw/hal.hpp"
#include "skinwbc/fw/mgmt.hpp"

namespace skinwbc::fw {

struct LoopOptions {
  bool lock_step = false;
  std::uint32_t tick_us = 1000;         // free-running poll period
  std::uint32_t sync_period_us = 1000;  // app time per SYNC cycle
};

struct LoopStats {
  std::uint32_t syncs = 0, samples = 0, tx = 0, tx_retries = 0, saves = 0;
};

// A sensor board hears the host only: SYNC, management commands and the bootloader's entry. A
// board stalled in lock step then queues its SYNCs alone, and answers every one when it resumes.
template <hal::CanPort Can>
bool accept_host_frames(Can& can) {
  using proto::MsgClass;
  constexpr std::uint32_t kClassAndSource = 0x7F0;
  bool ok = true;
  std::size_t i = 0;
  for (MsgClass c : {MsgClass::sync, MsgClass::board_mgmt, MsgClass::bootloader})
    ok = can.set_filter(i++, {proto::make_id(c, proto::kHostAddress, 0), kClassAndSource}) && ok;
  return ok;
}

// Runs until stop() is true (a real MCU passes a function that never is). `sample(app, out, now_us)`
// reads the front-end and calls app.process(), at the app time (SYNC time in lock step, where the
// sample is stamped with the SYNC it answers: app.answer_sync); `save(cfg)` writes NV.
template <BoardApp App, hal::CanPort Can, hal::Clock Clk, hal::Watchdog Wd, class Sample, class Save, class Stop>
LoopStats run_loop(App& app, Can& can, Clk& clock, Wd& wd, const LoopOptions& opt, Sample&& sample, Save&& save, Stop&& stop) {
  typename App::Out out;
  LoopStats st;
  auto drain = [&] {
    while (!out.empty()) {
      if (!can.send(out.front())) {
        ++st.tx_retries;  // mailbox full: keep the frame for the next pass
        return;
      }
      proto::CanFrame done;
      out.pop(done);
      ++st.tx;
    }
  };
  // One step of app time `now`: sample when due, heartbeat, NV save.
  auto step = [&](std::uint32_t now, std::uint32_t sync_cycle) {
    if (opt.lock_step) {  // one sample per SYNC on the schedule's grid, stamped with it
      if (app.sample_due(now, true)) {
        app.answer_sync(sync_cycle);
        sample(app, out, now);
        ++st.samples;
        drain();
      }
    } else {
      for (std::uint32_t n = 0; n < kMaxCatchUp && app.sample_due(now); ++n) {
        sample(app, out, now);
        ++st.samples;
        drain();
      }
    }
    app.tick(now, can.error_count(), out);
    if (app.common().save_requested) {
      app.common().save_requested = false;
      ++st.saves;
      if (save(app.config())) out.emit(proto::Ack{proto::SaveConfig::info.disc_value}, app.address(), proto::kHostAddress);
      else out.emit(proto::ErrorReply{proto::SaveConfig::info.disc_value, proto::BoardError::nv_failure}, app.address(), proto::kHostAddress);
    }
    drain();
  };
  while (!stop()) {
    wd.kick();
    proto::CanFrame f;
    while (can.receive(f)) {
      if (opt.lock_step && proto::id_class(f.id) == proto::MsgClass::sync) {
        if (const auto s = proto::decode<proto::Sync>(f)) {
          ++st.syncs;
          step(s->msg.cycle * opt.sync_period_us, s->msg.cycle);  // every SYNC is one step, however many queued up
        }
        continue;
      }
      if (proto::id_class(f.id) == proto::MsgClass::bootloader) {
        // BootEnter with the unlock word, to this board: hand over to the bootloader.
        const auto e = proto::decode<proto::BootEnter>(f);
        if (e && e->dst == app.address() && e->msg.unlock == proto::kBootUnlock && app.common().enter_bootloader) app.common().enter_bootloader();
        continue;
      }
      app.on_frame(f, out);
    }
    if (!opt.lock_step) step(clock.now_us(), 0);
    drain();
    if (!opt.lock_step || out.empty()) clock.wait_tick(opt.lock_step ? 100u : opt.tick_us);
  }
  return st;
}

}  // namespace skinwbc::fw
