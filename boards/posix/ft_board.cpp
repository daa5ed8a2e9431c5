// skinwbc-ft-board: the F/T board firmware as a Linux process on SocketCAN.
#include <cstdio>
#include <memory>

#include "board.hpp"
#include "ft/ft_app.hpp"
#include "options.hpp"
#include "sensor_shm.hpp"
#include "stimulus.hpp"

using namespace skinwbc;

int main(int argc, char** argv) {
  CLI::App cli{"F/T board firmware (posix build): samples a scripted stimulus and speaks the skinwbc protocol on SocketCAN."};
  posix::BoardOptions o;
  o.add_to(cli);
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
    simshm::Reading sr;
    fw::FtConfig cfg;
    const bool from_nv = !o.nv.empty() && fw::load_config(nv, cfg);
    if (!from_nv) {
      cfg = fw::FtConfig::identity_matrix();
      cfg.address = static_cast<std::uint8_t>(o.address);
    }
    fw::FtApp app(o.identity(), cfg);
    std::fprintf(stderr, "ft board: serial %u, address %d (%s), %s, on %s\n", o.serial, app.address(), from_nv ? "from NV" : "default",
                 o.lock_step ? "lock-step" : "free-running", o.can.c_str());
    app.common().enter_bootloader = posix::enter_bootloader;
    posix::install_stop_handlers();
    const std::uint32_t end_us = o.seconds > 0 ? static_cast<std::uint32_t>(o.seconds * 1e6) : 0;
    posix::AnsweredSyncs answered;
    fw::LoopOptions lo;
    lo.lock_step = o.lock_step;
    const auto st = fw::run_loop(
        app, can, clock, wd, lo,
        [&](fw::FtApp& a, fw::FtApp::Out& out, std::uint32_t now) {
          if (o.lock_step) answered.digest.add(now / 1000);
          const auto raw = stim.strain_raw(now / 1000);
          // Lock step: now is SYNC cycle x 1 ms, and the physics read are that of the cycle before.
          const bool sim = shm && (o.lock_step ? shm->read_for_sync(a.address(), now / 1000, sr) : shm->read(a.address(), sr));
          std::uint16_t r[6];
          for (int j = 0; j < 6; ++j)
            r[j] = shm ? (sim ? sr.strain[static_cast<std::size_t>(j)] : posix::Stimulus::kStrainRest) : raw[static_cast<std::size_t>(j)];
          a.process(r, out);
        },
        [&](const fw::FtConfig& c) { return !o.nv.empty() && fw::save_config(nv, c); },
        [&] { return posix::g_stop || (end_us && clock.now_us() >= end_us); });
    std::fprintf(stderr, "ft board: stopped: %u samples, %u frames sent, %u SYNCs, %u TX retries\n", st.samples, st.tx, st.syncs, st.tx_retries);
    answered.print("ft board");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-ft-board: %s\n", e.what());
    return 1;
  }
}
