// skinwbc-skin-board: the skin board firmware as a Linux process on SocketCAN.
#include <cstdio>
#include <memory>

#include "board.hpp"
#include "options.hpp"
#include "skin/skin_app.hpp"
#include "sensor_shm.hpp"
#include "stimulus.hpp"

using namespace skinwbc;

int main(int argc, char** argv) {
  CLI::App cli{"Skin board firmware (posix build): samples a scripted stimulus and speaks the skinwbc protocol on SocketCAN."};
  posix::BoardOptions o;
  o.add_to(cli);
  std::string triangles = "0x00FF";
  cli.add_option("--triangles", triangles, "enable mask of the triangles on this board (default config)")->capture_default_str();
  CLI11_PARSE(cli, argc, argv);
  try {
    posix::SocketCan can(o.can);
    if (!fw::accept_host_frames(can)) std::fprintf(stderr, "%s: warning: acceptance filters refused; every frame is read\n", argv[0]);
    // Lock-step waits on the bus (wakes on SYNC); free-running sleeps on the absolute clock: in UML
    // a relative poll timeout loses ~20 % of 1 ms periods, clock_nanosleep(TIMER_ABSTIME) none.
    posix::Clock clock(o.lock_step ? &can : nullptr);
    posix::FileNv nv(o.nv);
    posix::NoWatchdog wd;
    const posix::Stimulus stim = o.stimulus.empty() ? posix::Stimulus{} : posix::Stimulus::from_file(o.stimulus);
    const std::unique_ptr<posix::ShmSensors> shm = o.sensors.empty() ? nullptr : std::make_unique<posix::ShmSensors>(o.sensors, 30.0);
    fw::SkinConfig cfg;
    const bool from_nv = !o.nv.empty() && fw::load_config(nv, cfg);
    if (!from_nv) {
      cfg = fw::SkinConfig{};
      cfg.address = static_cast<std::uint8_t>(o.address);
      cfg.enable_mask = static_cast<std::uint16_t>(std::stoul(triangles, nullptr, 0));
    }
    fw::SkinApp app(o.identity(), cfg);
    std::fprintf(stderr, "skin board: serial %u, address %d (%s), %s, triangles 0x%04x, on %s%s\n", o.serial, app.address(),
                 from_nv ? "from NV" : "default", o.lock_step ? "lock-step" : "free-running", cfg.enable_mask, o.can.c_str(),
                 can.fd_capable() ? " (FD)" : "");
    app.common().enter_bootloader = posix::enter_bootloader;
    posix::install_stop_handlers();
    const std::uint32_t end_us = o.seconds > 0 ? static_cast<std::uint32_t>(o.seconds * 1e6) : 0;
    fw::SkinApp::Readings r{};
    simshm::Reading sr;
    // Lock step: t_ms is the SYNC cycle (1 ms each), and the physics read are that of the cycle before.
    auto read = [&](std::uint32_t t_ms) {
      const bool sim = shm && (o.lock_step ? shm->read_for_sync(app.address(), t_ms, sr)
                                           : shm->read(app.address(), sr));  // until the simulator writes: resting values
      for (int t = 0; t < 16; ++t) {
        r[static_cast<std::size_t>(t)].connected = r[static_cast<std::size_t>(t)].acked = true;
        for (int i = 0; i < 12; ++i)
          r[static_cast<std::size_t>(t)].raw[i] =
              shm ? (sim ? sr.skin[static_cast<std::size_t>(12 * t + i)] : posix::Stimulus::kSkinRest) : stim.skin_raw(t_ms, t, i);
      }
    };
    if (shm) shm->wait_for_reading(app.address(), 30.0);       // the baselines are the simulator's resting values, not ours
    for (int k = 0; k < fw::SkinApp::kBaselineSamples; ++k) {  // start-up baseline on resting values
      read(0);
      app.add_baseline_sample(r);
    }
    posix::AnsweredSyncs answered;
    fw::LoopOptions lo;
    lo.lock_step = o.lock_step;
    const auto st = fw::run_loop(
        app, can, clock, wd, lo,
        [&](fw::SkinApp& a, fw::SkinApp::Out& out, std::uint32_t now) {
          if (o.lock_step) answered.digest.add(now / 1000);
          read(now / 1000);
          a.process(r, out);
        },
        [&](const fw::SkinConfig& c) { return !o.nv.empty() && fw::save_config(nv, c); },
        [&] { return posix::g_stop || (end_us && clock.now_us() >= end_us); });
    std::fprintf(stderr, "skin board: stopped: %u samples, %u frames sent, %u SYNCs, %u TX retries\n", st.samples, st.tx, st.syncs, st.tx_retries);
    answered.print("skin board");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-skin-board: %s\n", e.what());
    return 1;
  }
}
