// skinwbc-demo: the end-to-end path that exists today. Simulated skin and F/T boards encode their
// samples as CAN frames; the host side decodes them, pairs multi-frame samples and publishes them
// on DDS (loopback); a subscriber process prints what arrives.
#include "skinwbc/cli.hpp"
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>

#include "skinwbc/io/dds.hpp"
#include "skinwbc/proto/assemble.hpp"

using namespace skinwbc;
using namespace skinwbc::proto;
namespace dds = skinwbc::io::dds;
using Clock = std::chrono::steady_clock;

namespace {
constexpr std::uint8_t kSkinBoard = 2, kFtBoard = 5;
constexpr double kForceFullScale = 100.0;  // N

// Subscriber process: prints a status line every 500 ms. Returns 0 when it saw both streams.
int subscriber(int seconds) {
  dds::Participant p;
  dds::Reader<msg::SkinSample> skin(p, dds::Qos::reliable(64));
  dds::Reader<msg::FtWrench> ft(p, dds::Qos::reliable(64));
  long n_skin = 0, n_ft = 0;
  int max_taxel = 0;
  double fz = 0;
  const auto end = Clock::now() + std::chrono::seconds(seconds + 3);
  auto next_print = Clock::now() + std::chrono::milliseconds(500);
  auto last_rx = Clock::now();
  while (Clock::now() < end && !(n_ft > 0 && Clock::now() - last_rx > std::chrono::seconds(1))) {
    skin.take_each([&](const msg::SkinSample& s) {
      ++n_skin;
      max_taxel = 0;
      for (std::uint32_t t = 0; t < s.triangles._length; ++t)
        for (auto v : s.triangles._buffer[t].taxels) max_taxel = std::max<int>(max_taxel, v);
    });
    ft.take_each([&](const msg::FtWrench& w) {
      ++n_ft;
      fz = w.wrench.force.z;
      last_rx = Clock::now();
    });
    if (Clock::now() >= next_print) {
      std::printf("  [subscriber] skin samples %5ld  max taxel %3d | F/T samples %5ld  Fz %6.2f N\n", n_skin, max_taxel, n_ft, fz);
      std::fflush(stdout);
      next_print += std::chrono::milliseconds(500);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return n_skin > 0 && n_ft > 0 ? 0 : 1;
}

struct BusStats {
  long frames = 0, bits = 0, errors = 0;
  void add(const CanFrame& f) {
    ++frames;
    bits += 47 + 8 * f.len + (34 + 8 * f.len - 1) / 4;  // worst-case stuffing
  }
};
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "End-to-end demo of what exists today: simulated skin and F/T boards -> CAN frames -> host decoding -> DDS "
      "(loopback) -> a subscriber. The vcan HIL bench and the controller come later."};
  int seconds = 5;
  app.add_option("-s,--seconds", seconds, "how long to stream")->check(CLI::Range(1, 600));
  if (const auto rc = skinwbc::cli::parse(app, argc, argv)) return *rc;

  std::printf(
      "skinwbc demo: a skin board (addr %d, 1 triangle pressed) and an F/T board (addr %d, force ramp),\n"
      "encoded to CAN, decoded and published on DDS for %d s. No vcan yet: frames go through memory.\n",
      kSkinBoard, kFtBoard, seconds);
  std::fflush(stdout);
  const pid_t child = fork();
  if (child < 0) {
    std::perror("fork");
    return 1;
  }
  if (child == 0) _exit(subscriber(seconds));

  dds::Participant p;
  dds::Writer<msg::SkinSample> skin_w(p, dds::Qos::reliable(64));
  dds::Writer<msg::FtWrench> ft_w(p, dds::Qos::reliable(64));
  for (int i = 0; i < 300 && (skin_w.matched() == 0 || ft_w.matched() == 0); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));

  SkinAssembler skin_asm;
  FtAssembler ft_asm;
  BusStats bus;
  long published = 0;
  const auto start = Clock::now();
  auto tick = start;
  // Host side: decode a frame as whatever it is and publish complete samples.
  auto host_receive = [&](const CanFrame& f) {
    const Error e = dispatch(f, [&](const auto& d) {
      using M = decltype(std::remove_cvref_t<decltype(d)>::msg);
      if constexpr (std::is_same_v<M, SkinTaxelsLo> || std::is_same_v<M, SkinTaxelsHi>) {
        SkinTriangleSample s;
        if (!skin_asm.push(d.msg, s)) return;
        msg::SkinSample out{};
        msg::SkinTriangle tri{};
        tri.triangle = s.triangle;
        std::copy(s.taxel.begin(), s.taxel.end(), tri.taxels);
        tri.out_of_range = s.out_of_range;
        tri.errors = s.errors;
        out.board = d.src;
        out.triangles._length = out.triangles._maximum = 1;
        out.triangles._buffer = &tri;
        published += skin_w.write(out);
      } else if constexpr (std::is_same_v<M, FtForce> || std::is_same_v<M, FtTorque>) {
        FtSample s;
        if (!ft_asm.push(d.msg, s)) return;
        msg::FtWrench w{};
        w.board = d.src;
        dds::set_string(w.sensor, "r_upper_arm_ft");
        for (int i = 0; i < 6; ++i) w.raw_q15[i] = s.q15[static_cast<std::size_t>(i)];
        w.wrench.force = {s.q15[0] * kForceFullScale / 32768, s.q15[1] * kForceFullScale / 32768, s.q15[2] * kForceFullScale / 32768};
        w.seq = s.seq;
        w.lost = ft_asm.lost();
        published += ft_w.write(w);
      }
    });
    if (e != Error::none) ++bus.errors;
  };
  auto send = [&](auto msg, std::uint8_t src) {
    const auto f = encode(msg, src);
    if (!f) {
      ++bus.errors;
      return;
    }
    bus.add(*f);
    host_receive(*f);
  };

  for (int k = 0; k < seconds * 1000; ++k) {
    const double t = k * 1e-3;
    // F/T board, 1 kHz: Fz ramps 0 -> 20 N and back every 4 s.
    FtSample ft;
    const double fz = 20.0 * (1.0 - std::fabs(std::fmod(t, 4.0) - 2.0) / 2.0);
    ft.q15[2] = static_cast<std::int16_t>(std::lround(fz / kForceFullScale * 32767));
    ft.seq = static_cast<std::uint8_t>(k);
    const auto fp = split(ft);
    send(fp.force, kFtBoard);
    send(fp.torque, kFtBoard);
    // Skin board, 50 Hz: triangle 3 pressed harder and harder.
    if (k % 20 == 0) {
      SkinTriangleSample s;
      s.triangle = 3;
      s.seq = static_cast<std::uint8_t>((k / 20) & 63);
      const int level = std::min(255, static_cast<int>(t * 60));
      for (std::size_t i = 0; i < 12; ++i) s.taxel[i] = static_cast<std::uint8_t>(i < 4 ? level : level / 4);
      const auto sp = split(s);
      send(sp.lo, kSkinBoard);
      send(sp.hi, kSkinBoard);
    }
    tick += std::chrono::milliseconds(1);
    std::this_thread::sleep_until(tick);
  }
  skin_w.wait_for_acks(DDS_SECS(2));
  ft_w.wait_for_acks(DDS_SECS(2));
  int status = 0;
  waitpid(child, &status, 0);
  const bool sub_ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  std::printf(
      "\nsummary: %ld CAN frames (%.1f %% of 1 Mbit/s, worst-case stuffing), %ld decode errors, %ld DDS "
      "samples published, F/T samples lost %u, subscriber %s\n",
      bus.frames, 100.0 * static_cast<double>(bus.bits) / (seconds * 1e6), bus.errors, published, ft_asm.lost(),
      sub_ok ? "saw both streams" : "FAILED");
  return sub_ok && bus.errors == 0 ? 0 : 1;
}
