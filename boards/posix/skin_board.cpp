// skinwbc-skin-board: the skin board firmware as a Linux process on SocketCAN (board_main.hpp).
#include "board_main.hpp"
#include "skin/skin_app.hpp"

using namespace skinwbc;

namespace {

struct SkinRecipe {
  using App = fw::SkinApp;
  static constexpr const char* kName = "skin";
  static constexpr const char* kAbout =
      "Skin board firmware (posix build): samples a scripted stimulus and speaks the skinwbc protocol on SocketCAN.";
  std::string triangles = "0x00FF";

  void add_options(CLI::App& cli) {
    cli.add_option("--triangles", triangles, "enable mask of the triangles on this board (default config)")->capture_default_str();
  }
  fw::SkinConfig defaults() const {
    fw::SkinConfig c = App::default_config();
    c.enable_mask = static_cast<std::uint16_t>(std::stoul(triangles, nullptr, 0));
    return c;
  }
  std::string describe(const fw::SkinConfig& c) const {
    char b[32];
    std::snprintf(b, sizeof b, "triangles 0x%04x, ", c.enable_mask);
    return b;
  }
  // Start-up baseline on resting values: the simulator's, when there is one.
  void start(App& app, posix::Inputs& in) {
    if (in.shm) in.shm->wait_for_reading(app.address(), 30.0);
    App::Readings r{};
    for (int k = 0; k < App::kBaselineSamples; ++k) {
      read(app, in, 0, r);
      app.add_baseline_sample(r);
    }
  }
  void read(const App& app, posix::Inputs& in, std::uint32_t t_ms, App::Readings& r) {
    const bool sim = in.simulated(app.address(), t_ms);  // until the simulator writes: resting values
    for (int t = 0; t < 16; ++t) {
      auto& tr = r[static_cast<std::size_t>(t)];
      tr.connected = tr.acked = true;
      for (int i = 0; i < 12; ++i)
        tr.raw[i] =
            in.shm ? (sim ? in.reading.skin[static_cast<std::size_t>(12 * t + i)] : posix::Stimulus::kSkinRest) : in.stimulus.skin_raw(t_ms, t, i);
    }
  }
};

}  // namespace

int main(int argc, char** argv) { return posix::run_board<SkinRecipe>(argc, argv); }
