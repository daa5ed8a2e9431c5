// Skin board configuration: STM32L443, bxCAN at 1 Mbit/s, 16 AD7147 on I2C1 (board_main.hpp).
#include "ad7147.hpp"
#include "board_main.hpp"
#include "skin/skin_app.hpp"

using namespace skinwbc;
using namespace skinwbc::stm32;

namespace {

struct SkinRecipe {
  using App = fw::SkinApp;
  I2c i2c{at<I2cRegs>(kI2c1)};
  Ad7147FrontEnd fe{i2c};

  void init() { i2c.init(); }
  void read(const App& app, App::Readings& r) {
    for (std::uint8_t t = 0; t < 16; ++t)
      if (app.config().enable_mask & (1u << t)) fe.read(t, r[t]);
  }
  // Start-up baseline: kBaselineSamples readings, 1 ms apart.
  void start(App& app, App::Readings& r, Iwdg& wd, SysTickClock& clock) {
    for (int k = 0; k < App::kBaselineSamples; ++k) {
      wd.kick();
      read(app, r);
      app.add_baseline_sample(r);
      clock.wait_tick(1000);
    }
  }
};

}  // namespace

[[noreturn]] void firmware_main() {
  static SkinRecipe recipe;
  run_board(recipe);
}
