// The one posix board main: a board app (fw::BoardApp) as a Linux process on SocketCAN. What is
// the same for every board lives here (the bus, the clock, NV, the config from NV or the defaults,
// the loop, the stop); a recipe (skin_board.cpp, ft_board.cpp) supplies only what differs:
//   using App;                       the firmware app
//   static constexpr const char* kName, kAbout;
//   void add_options(CLI::App&);     its own options
//   App::Config defaults() const;    its configuration without NV (the address is set here)
//   std::string describe(const App::Config&) const;   for the start-up line
//   void start(App&, Inputs&);       before the loop (the skin's baselines)
//   void read(const App&, Inputs&, std::uint32_t t_ms, App::Readings&);   one sample's front-end
#pragma once
#include <cstdio>
#include <memory>
#include <string>

#include "board.hpp"
#include "options.hpp"
#include "sensor_shm.hpp"
#include "skinwbc/fw/board_app.hpp"
#include "stimulus.hpp"

namespace skinwbc::posix {

// Where a posix board's front-end reads come from: the simulator's sensor channel, a scripted
// stimulus, or resting values.
struct Inputs {
  explicit Inputs(const BoardOptions& o)
      : lock_step(o.lock_step),
        stimulus(o.stimulus.empty() ? Stimulus{} : Stimulus::from_file(o.stimulus)),
        shm(o.sensors.empty() ? nullptr : std::make_unique<ShmSensors>(o.sensors, 30.0)) {}
  // The simulator's reading for this sample: false until it writes (lock step: t_ms is the SYNC
  // cycle, and the physics read are that of the cycle before).
  bool simulated(std::uint8_t address, std::uint32_t t_ms) {
    return shm && (lock_step ? shm->read_for_sync(address, t_ms, reading) : shm->read(address, reading));
  }
  bool lock_step;
  Stimulus stimulus;
  std::unique_ptr<ShmSensors> shm;
  simshm::Reading reading;
};

template <class Recipe>
int run_board(int argc, char** argv) {
  using App = typename Recipe::App;
  static_assert(fw::BoardApp<App>);
  CLI::App cli{Recipe::kAbout};
  BoardOptions o;
  o.add_to(cli);
  Recipe recipe;
  recipe.add_options(cli);
  CLI11_PARSE(cli, argc, argv);
  try {
    SocketCan can(o.can);
    if (!fw::accept_host_frames(can)) std::fprintf(stderr, "%s: warning: acceptance filters refused; every frame is read\n", argv[0]);
    // Lock-step waits on the bus (wakes on SYNC); free-running sleeps on the absolute clock: in UML
    // a relative poll timeout loses ~20 % of 1 ms periods, clock_nanosleep(TIMER_ABSTIME) none.
    Clock clock(o.lock_step ? &can : nullptr);
    FileNv nv(o.nv);
    NoWatchdog wd;
    Inputs in(o);
    typename App::Config cfg;
    const bool from_nv = !o.nv.empty() && fw::load_config(nv, cfg);
    if (!from_nv) {
      cfg = recipe.defaults();
      cfg.address = static_cast<std::uint8_t>(o.address);
    }
    App app(o.identity(), cfg);
    std::fprintf(stderr, "%s board: serial %u, address %d (%s), %s, %son %s%s\n", Recipe::kName, o.serial, app.address(),
                 from_nv ? "from NV" : "default", o.lock_step ? "lock-step" : "free-running", recipe.describe(cfg).c_str(), o.can.c_str(),
                 can.fd_capable() ? " (FD)" : "");
    app.common().enter_bootloader = enter_bootloader;
    install_stop_handlers();
    const std::uint32_t end_us = o.seconds > 0 ? static_cast<std::uint32_t>(o.seconds * 1e6) : 0;
    recipe.start(app, in);
    AnsweredSyncs answered;
    fw::LoopOptions lo;
    lo.lock_step = o.lock_step;
    typename App::Readings r{};
    const auto st = fw::run_loop(
        app, can, clock, wd, lo,
        [&](App& a, typename App::Out& out, std::uint32_t now) {
          if (o.lock_step) answered.digest.add(now / 1000);
          recipe.read(a, in, now / 1000, r);
          a.process(r, out);
        },
        [&](const typename App::Config& c) { return !o.nv.empty() && fw::save_config(nv, c); },
        [&] { return g_stop || (end_us && clock.now_us() >= end_us); });
    std::fprintf(stderr, "%s board: stopped: %u samples, %u frames sent, %u SYNCs, %u TX retries\n", Recipe::kName, st.samples, st.tx, st.syncs,
                 st.tx_retries);
    const std::string who = std::string(Recipe::kName) + " board";
    answered.print(who.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-%s-board: %s\n", Recipe::kName, e.what());
    return 1;
  }
}

}  // namespace skinwbc::posix
