// A scripted stimulus for posix boards, until the simulator's shared memory replaces it.
//
// Text, one event a line, '#' comments, times in ms of board time (SYNC time in lock-step):
//   skin T0 T1 TRIANGLE TAXEL|all DELTA   raw counts DELTA above the resting value during [T0, T1)
//   ft   T0 T1 D0 D1 D2 D3 D4 D5          strain offsets ramping from 0 at T0 to D at T1, then held
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace skinwbc::posix {

class Stimulus {
 public:
  static constexpr std::uint16_t kSkinRest = 20000;
  static constexpr std::uint16_t kStrainRest = 32768;

  // Throws std::runtime_error naming the file and line on a bad script.
  static Stimulus from_file(const std::string& path);
  static Stimulus from_string(const std::string& text, const std::string& origin = "<string>");

  std::uint16_t skin_raw(std::uint32_t t_ms, int triangle, int taxel) const;
  std::array<std::uint16_t, 6> strain_raw(std::uint32_t t_ms) const;

 private:
  struct Press {
    std::uint32_t t0, t1;
    int triangle, taxel;  // taxel -1: all
    int delta;
  };
  struct Ramp {
    std::uint32_t t0, t1;
    std::array<int, 6> d;
  };
  std::vector<Press> presses_;
  std::vector<Ramp> ramps_;
};

}  // namespace skinwbc::posix
