// The one STM32L4 board main: a board app (fw::BoardApp) on bxCAN at 1 Mbit/s, its config in the
// flash's NV page, the independent watchdog, the SysTick clock. A recipe (skin_board.cpp,
// ft_board.cpp) supplies only its front-end:
//   using App;
//   void init();                                     the front-end's peripherals
//   void start(App&, App::Readings&, Iwdg&, SysTickClock&);   before the loop (the skin's baselines)
//   void read(const App&, App::Readings&);           one sample
#pragma once
#include "board.hpp"
#include "layout.hpp"
#include "skinwbc/fw/board_app.hpp"
#include "skinwbc/fw/loop.hpp"

namespace skinwbc::stm32 {

template <class Recipe>
[[noreturn]] void run_board(Recipe& recipe) {
  using App = typename Recipe::App;
  static_assert(fw::BoardApp<App>);
  static BxCan can(at<CanRegs>(kCan1));
  static Iwdg wd(at<IwdgRegs>(kIwdg));
  static FlashNv nv(at<FlashRegs>(kFlash), _nv_page, kNvPageNumber);
  static SysTickClock clock;
  static typename App::Readings readings{};
  SysTickClock::start();
  can.init();
  fw::accept_host_frames(can);
  recipe.init();
  wd.start();
  typename App::Config cfg;
  if (!fw::load_config(nv, cfg)) cfg = App::default_config();
  static App app(identity(cfg.address), cfg);
  app.common().enter_bootloader = [] { enter_bootloader(); };
  recipe.start(app, readings, wd, clock);
  fw::run_loop(
      app, can, clock, wd, fw::LoopOptions{},
      [&](App& a, typename App::Out& out, std::uint32_t) {
        recipe.read(a, readings);
        a.process(readings, out);
      },
      [&](const typename App::Config& c) { return fw::save_config(nv, c); }, [] { return false; });
  for (;;) {}
}

}  // namespace skinwbc::stm32
