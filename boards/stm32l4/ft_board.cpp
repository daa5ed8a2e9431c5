// F/T board configuration: STM32L443, bxCAN at 1 Mbit/s, six strain channels on ADC1 (board_main.hpp).
#include "board_main.hpp"
#include "ft/ft_app.hpp"
#include "strain_adc.hpp"

using namespace skinwbc;
using namespace skinwbc::stm32;

namespace {

struct FtRecipe {
  using App = fw::FtApp;
  StrainAdc adc{at<AdcRegs>(kAdc1)};

  void init() { adc.init(); }
  void start(App&, App::Readings&, Iwdg&, SysTickClock&) {}
  void read(const App&, App::Readings& r) { adc.read(r); }
};

}  // namespace

[[noreturn]] void firmware_main() {
  static FtRecipe recipe;
  run_board(recipe);
}
