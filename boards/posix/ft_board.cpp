// skinwbc-ft-board: the F/T board firmware as a Linux process on SocketCAN (board_main.hpp).
#include "board_main.hpp"
#include "ft/ft_app.hpp"

using namespace skinwbc;

namespace {

struct FtRecipe {
  using App = fw::FtApp;
  static constexpr const char* kName = "ft";
  static constexpr const char* kAbout = "F/T board firmware (posix build): samples a scripted stimulus and speaks the skinwbc protocol on SocketCAN.";

  void add_options(CLI::App&) {}
  fw::FtConfig defaults() const { return App::default_config(); }
  std::string describe(const fw::FtConfig&) const { return ""; }
  void start(App&, posix::Inputs&) {}
  void read(const App& app, posix::Inputs& in, std::uint32_t t_ms, App::Readings& r) {
    const auto raw = in.stimulus.strain_raw(t_ms);
    const bool sim = in.simulated(app.address(), t_ms);
    for (int j = 0; j < 6; ++j)
      r[j] = in.shm ? (sim ? in.reading.strain[static_cast<std::size_t>(j)] : posix::Stimulus::kStrainRest) : raw[static_cast<std::size_t>(j)];
  }
};

}  // namespace

int main(int argc, char** argv) { return posix::run_board<FtRecipe>(argc, argv); }
