// F/T board configuration: STM32L443, bxCAN at 1 Mbit/s, six strain channels on ADC1.
#include "board.hpp"
#include "layout.hpp"
#include "ft/ft_app.hpp"
#include "skinwbc/fw/loop.hpp"
#include "strain_adc.hpp"

using namespace skinwbc;
using namespace skinwbc::stm32;

[[noreturn]] void firmware_main() {
  static BxCan can(at<CanRegs>(kCan1));
  static Iwdg wd(at<IwdgRegs>(kIwdg));
  static FlashNv nv(at<FlashRegs>(kFlash), _nv_page, kNvPageNumber);
  static StrainAdc adc(at<AdcRegs>(kAdc1));
  static SysTickClock clock;
  SysTickClock::start();
  can.init();
  fw::accept_host_frames(can);
  adc.init();
  wd.start();
  fw::FtConfig cfg;
  if (!fw::load_config(nv, cfg)) cfg = fw::FtConfig::identity_matrix();
  static fw::FtApp app(identity(cfg.address), cfg);
  app.common().enter_bootloader = [] { enter_bootloader(); };
  fw::run_loop(
      app, can, clock, wd, fw::LoopOptions{},
      [&](fw::FtApp& a, fw::FtApp::Out& out, std::uint32_t) {
        std::uint16_t raw[6];
        adc.read(raw);
        a.process(raw, out);
      },
      [&](const fw::FtConfig& c) { return fw::save_config(nv, c); }, [] { return false; });
  for (;;) {}
}
