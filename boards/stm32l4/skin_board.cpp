// Skin board configuration: STM32L443, bxCAN at 1 Mbit/s, 16 AD7147 on I2C1.
#include "ad7147.hpp"
#include "board.hpp"
#include "layout.hpp"
#include "skin/skin_app.hpp"
#include "skinwbc/fw/loop.hpp"

using namespace skinwbc;
using namespace skinwbc::stm32;

namespace {
fw::SkinApp::Readings g_readings;
}

[[noreturn]] void firmware_main() {
  static BxCan can(at<CanRegs>(kCan1));
  static Iwdg wd(at<IwdgRegs>(kIwdg));
  static FlashNv nv(at<FlashRegs>(kFlash), _nv_page, kNvPageNumber);
  static I2c i2c(at<I2cRegs>(kI2c1));
  static Ad7147FrontEnd fe(i2c);
  static SysTickClock clock;
  SysTickClock::start();
  can.init();
  fw::accept_host_frames(can);
  i2c.init();
  wd.start();
  fw::SkinConfig cfg;
  if (!fw::load_config(nv, cfg)) cfg = fw::SkinConfig{};
  static fw::SkinApp app(identity(cfg.address), cfg);
  app.common().enter_bootloader = [] { enter_bootloader(); };
  auto read_all = [&] {
    for (std::uint8_t t = 0; t < 16; ++t)
      if (app.config().enable_mask & (1u << t)) fe.read(t, g_readings[t]);
  };
  for (int k = 0; k < fw::SkinApp::kBaselineSamples; ++k) {
    wd.kick();
    read_all();
    app.add_baseline_sample(g_readings);
    clock.wait_tick(1000);
  }
  fw::run_loop(
      app, can, clock, wd, fw::LoopOptions{},
      [&](fw::SkinApp& a, fw::SkinApp::Out& out, std::uint32_t) {
        read_all();
        a.process(g_readings, out);
      },
      [&](const fw::SkinConfig& c) { return fw::save_config(nv, c); }, [] { return false; });
  for (;;) {}
}
