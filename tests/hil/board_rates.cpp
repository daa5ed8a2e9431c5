// HIL test (inside UML): a posix skin board and a posix F/T board on vcan0. Every frame must decode;
// over 2 s the rates must be within 5 % (free-running) or exact (lock-step, SYNC from this test),
// and the contents must match the stimulus.
#include <CLI/CLI.hpp>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "skinwbc/proto/assemble.hpp"
#include "socketcan.hpp"

extern char** environ;
using namespace skinwbc;
using Clock = std::chrono::steady_clock;

namespace {
pid_t spawn(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) {
    std::fprintf(stderr, "cannot start %s\n", argv[0]);
    return -1;
  }
  return pid;
}

struct Counts {
  long skin_samples = 0, ft_samples = 0, errors = 0, heartbeats = 0;
  int taxel_2_5 = -1, taxel_2_0 = -1, taxel_3_7 = -1;
  std::array<std::int16_t, 6> ft{};
};

int fails = 0;
void check(bool ok, const char* what, double got, double want) {
  std::printf("  %-44s %10.1f  (want %.1f)  %s\n", what, got, want, ok ? "ok" : "FAIL");
  if (!ok) ++fails;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"HIL: posix skin + F/T boards on a SocketCAN interface, rates and contents."};
  std::string can = "vcan0", skin_bin, ft_bin, stimulus;
  bool lock_step = false;
  double seconds = 2.0;
  cli.add_option("--can", can);
  cli.add_option("--skin-board", skin_bin)->required();
  cli.add_option("--ft-board", ft_bin)->required();
  cli.add_option("--stimulus", stimulus)->required();
  cli.add_flag("--lock-step", lock_step);
  cli.add_option("--seconds", seconds);
  CLI11_PARSE(cli, argc, argv);

  posix::SocketCan bus(can);
  std::vector<std::string> common = {"--can", can, "--stimulus", stimulus};
  if (lock_step) common.push_back("--lock-step");
  auto with = [&](std::vector<std::string> a) {
    a.insert(a.end(), common.begin(), common.end());
    return a;
  };
  const pid_t skin = spawn(with({skin_bin, "--address", "2", "--serial", "100", "--triangles", "0x000F"}));
  const pid_t ft = spawn(with({ft_bin, "--address", "5", "--serial", "200"}));
  if (skin < 0 || ft < 0) return 2;

  Counts c;
  proto::SkinAssembler sa;
  proto::FtAssembler fa;
  auto handle = [&](const proto::CanFrame& f, bool measure) {
    const auto e = proto::dispatch(f, [&](const auto& d) {
      using M = decltype(std::remove_cvref_t<decltype(d)>::msg);
      if constexpr (std::is_same_v<M, proto::SkinTaxelsLo> || std::is_same_v<M, proto::SkinTaxelsHi>) {
        proto::SkinTriangleSample s;
        if (sa.push(d.msg, s)) {
          if (measure) ++c.skin_samples;
          if (s.triangle == 2) c.taxel_2_5 = s.taxel[5], c.taxel_2_0 = s.taxel[0];
          if (s.triangle == 3) c.taxel_3_7 = s.taxel[7];
        }
      } else if constexpr (std::is_same_v<M, proto::FtForce> || std::is_same_v<M, proto::FtTorque>) {
        proto::FtSample s;
        if (fa.push(d.msg, s)) {
          if (measure) ++c.ft_samples;
          c.ft = s.q15;
        }
      } else if constexpr (std::is_same_v<M, proto::Heartbeat>) {
        ++c.heartbeats;
      }
    });
    if (e != proto::Error::none) {
      ++c.errors;
      std::printf("  undecodable frame id 0x%03x: %s\n", f.id, proto::to_string(e));
    }
  };

  // Warm-up: 2.5 s of board time (past the press and the ramp), then measure `seconds`.
  const double warm = 2.5;
  proto::CanFrame f;
  if (!lock_step) {
    const auto t0 = Clock::now();
    while (Clock::now() - t0 < std::chrono::duration<double>(warm))
      if (bus.wait_readable(10000))
        while (bus.receive(f)) handle(f, false);
    // A VM that pauses can starve one window: measure up to three windows, keep the first that is
    // within 5 % of both rates (each window is printed).
    for (int attempt = 1; attempt <= 3; ++attempt) {
      c.skin_samples = c.ft_samples = 0;
      const auto m0 = Clock::now();
      while (Clock::now() - m0 < std::chrono::duration<double>(seconds))
        if (bus.wait_readable(10000))
          while (bus.receive(f)) handle(f, true);
      const bool ok = std::abs(c.skin_samples - 4 * 50 * seconds) <= 0.05 * 4 * 50 * seconds + 1 &&
                      std::abs(c.ft_samples - 1000 * seconds) <= 0.05 * 1000 * seconds + 1;
      std::printf("  window %d: skin %ld, F/T %ld samples%s\n", attempt, c.skin_samples, c.ft_samples, ok ? "" : " (outside 5 %)");
      if (ok) break;
    }
  } else {
    // This test is the clock master: SYNC k, then wait for the F/T sample of cycle k.
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // boards up
    const std::uint32_t warm_cycles = static_cast<std::uint32_t>(warm * 1000), n = static_cast<std::uint32_t>(seconds * 1000);
    long timeouts = 0;
    auto drain = [&](bool measure) {  // no SYNC meanwhile: only the last cycle's late frames arrive
      const auto t0 = Clock::now();
      while (Clock::now() - t0 < std::chrono::milliseconds(200))
        if (bus.wait_readable(10000))
          while (bus.receive(f)) handle(f, measure);
    };
    for (std::uint32_t k = 1; k <= warm_cycles + n; ++k) {
      const bool measure = k > warm_cycles;
      // The warm-up's last skin frames may come after its F/T sample: they are not the window's.
      if (k == warm_cycles + 1) drain(false);
      bus.send(*proto::encode(proto::Sync{k}, proto::kHostAddress));
      const long want = c.ft_samples + 1;
      const auto deadline = Clock::now() + std::chrono::milliseconds(200);
      const std::uint32_t before = fa.samples();
      while (fa.samples() == before && Clock::now() < deadline)
        if (bus.wait_readable(2000))
          while (bus.receive(f)) handle(f, measure);
      if (fa.samples() == before) ++timeouts;
      (void)want;
    }
    drain(true);  // the last skin frames of the final cycle may still be on the way
    std::printf("  lock-step cycles without an F/T sample in 200 ms: %ld\n", timeouts);
    if (timeouts) ++fails;
  }
  kill(skin, SIGTERM);
  kill(ft, SIGTERM);
  int st_skin = 0, st_ft = 0;
  waitpid(skin, &st_skin, 0);
  waitpid(ft, &st_ft, 0);

  std::printf("%s, %.1f s measured\n", lock_step ? "lock-step" : "free-running", seconds);
  const double tol = lock_step ? 0.0 : 0.05;
  const double skin_want = 4 * 50 * seconds, ft_want = 1000 * seconds;
  check(c.errors == 0, "frames the decoder rejected", double(c.errors), 0);
  check(std::abs(c.skin_samples - skin_want) <= tol * skin_want + (lock_step ? 0 : 1), "skin samples (4 triangles x 50 Hz)", double(c.skin_samples),
        skin_want);
  check(std::abs(c.ft_samples - ft_want) <= tol * ft_want + (lock_step ? 0 : 1), "F/T samples (1 kHz)", double(c.ft_samples), ft_want);
  check(fa.lost() == 0, "F/T samples lost (sequence gaps)", fa.lost(), 0);
  check(sa.lost_halves() == 0, "skin half-frames lost", sa.lost_halves(), 0);
  check(c.taxel_2_5 == 200, "triangle 2 taxel 5 (press of 800 counts >> 2)", c.taxel_2_5, 200);
  check(c.taxel_2_0 == 0, "triangle 2 taxel 0 (untouched)", c.taxel_2_0, 0);
  check(c.taxel_3_7 == 100, "triangle 3 taxel 7 (whole-triangle press 400 >> 2)", c.taxel_3_7, 100);
  // Identity calibration: Q15 output = strain * 32767 / 32768, so within one count of the offset.
  check(std::abs(c.ft[0] - 1000) <= 1 && std::abs(c.ft[1] + 2000) <= 1 && std::abs(c.ft[5] - 500) <= 1 && c.ft[2] == 0,
        "F/T after the ramp: Fx (1000 -2000 0 0 0 500)", c.ft[0], 1000);
  check(c.heartbeats >= 2 * 10 * (warm + seconds) * 0.9, "heartbeats (2 boards x 10 Hz)", double(c.heartbeats), 2 * 10 * (warm + seconds));
  check(WIFEXITED(st_skin) && WEXITSTATUS(st_skin) == 0 && WIFEXITED(st_ft) && WEXITSTATUS(st_ft) == 0, "boards exited cleanly", 1, 1);
  std::printf("%d passed, %d failed\n", 11 - fails, fails);
  return fails ? 1 : 0;
}
