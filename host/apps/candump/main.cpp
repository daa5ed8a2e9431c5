// skinwbc-candump: decoded skinwbc traffic from a SocketCAN interface or a candump log, with filters
// and bus load per class (frame bit lengths with stuffing, at 1 Mbit/s by default).
#include "skinwbc/cli.hpp"
#include <signal.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include "skinwbc/io/can_bus.hpp"
#include "skinwbc/io/describe.hpp"
#include "skinwbc/proto/bus.hpp"

using namespace skinwbc;

namespace {
volatile std::sig_atomic_t g_stop = 0;

const char* kClassNames[8] = {"motor-poll", "motor", "mgmt", "ft", "skin", "sync", "reserved", "boot"};

struct Load {
  std::array<std::uint64_t, 8> frames{}, bits{};
  std::uint64_t errors = 0;
  void add(const proto::CanFrame& f) {
    const auto c = static_cast<std::size_t>(proto::id_class(f.id));
    ++frames[c];
    bits[c] += proto::frame_bits(f);
  }
  void print(double seconds, double bitrate, FILE* out) const {
    std::uint64_t tf = 0, tb = 0;
    std::fprintf(out, "bus load over %.3f s at %.0f bit/s:\n  %-10s %10s %10s %8s\n", seconds, bitrate, "class", "frames", "frames/s", "load %");
    for (std::size_t c = 0; c < 8; ++c) {
      if (!frames[c]) continue;
      tf += frames[c], tb += bits[c];
      std::fprintf(out, "  %-10s %10llu %10.1f %8.2f\n", kClassNames[c], static_cast<unsigned long long>(frames[c]), frames[c] / seconds,
                   100.0 * static_cast<double>(bits[c]) / (seconds * bitrate));
    }
    std::fprintf(out, "  %-10s %10llu %10.1f %8.2f\n", "total", static_cast<unsigned long long>(tf), tf / seconds,
                 100.0 * static_cast<double>(tb) / (seconds * bitrate));
    if (errors) std::fprintf(out, "  undecodable frames: %llu\n", static_cast<unsigned long long>(errors));
  }
};

// "(1700000000.123456) vcan0 123#DEADBEEF" or FD "123##1DEADBEEF"; false on a malformed line.
bool parse_log_line(const std::string& line, double& t, std::string& iface, proto::CanFrame& f) {
  std::istringstream in(line);
  std::string ts, frame;
  if (!(in >> ts >> iface >> frame) || ts.size() < 3 || ts.front() != '(' || ts.back() != ')') return false;
  try {
    t = std::stod(ts.substr(1, ts.size() - 2));
  } catch (...) {
    return false;
  }
  const auto hash = frame.find('#');
  if (hash == std::string::npos || hash == 0) return false;
  f = {};
  try {
    f.id = static_cast<std::uint32_t>(std::stoul(frame.substr(0, hash), nullptr, 16));
  } catch (...) {
    return false;
  }
  if (hash > 3) f.flags |= proto::kFlagEff;
  std::string data = frame.substr(hash + 1);
  if (!data.empty() && data[0] == '#') {  // FD: "##<flags nibble><data>"
    f.flags |= proto::kFlagFd;
    if (data.size() < 2) return false;
    data = data.substr(2);
  } else if (!data.empty() && (data[0] == 'R' || data[0] == 'r')) {
    f.flags |= proto::kFlagRtr;
    data.clear();
  }
  if (data.size() % 2 || data.size() / 2 > 64) return false;
  f.len = static_cast<std::uint8_t>(data.size() / 2);
  for (std::size_t i = 0; i < f.len; ++i) {
    const auto hex = data.substr(2 * i, 2);
    if (hex.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos) return false;
    f.data[i] = static_cast<std::uint8_t>(std::stoul(hex, nullptr, 16));
  }
  return true;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Decodes skinwbc CAN traffic from a SocketCAN interface or a candump log (can-utils -l format)."};
  std::string can, log, message;
  std::optional<int> board, cls;
  double seconds = 0, bitrate = 1e6, stats_every = 0;
  long count = 0;
  int throttle_ms = 0;
  bool stats = false, quiet = false;
  auto* src = app.add_option_group("source");
  src->add_option("--can", can, "SocketCAN interface to read (can0, vcan0, ...)");
  src->add_option("--log", log, "candump -l log file to read")->check(CLI::ExistingFile);
  src->require_option(1);
  app.add_option("--board", board, "only frames from or to this address")->check(CLI::Range(0, 15));
  app.add_option("--class", cls, "only this identifier class (0-7)")->check(CLI::Range(0, 7));
  app.add_option("--message", message, "only this message (e.g. FtForce)");
  app.add_flag("--stats", stats, "print the bus load per class at the end");
  app.add_option("--stats-every", stats_every, "also print the bus load every N seconds (live)");
  app.add_flag("-q,--quiet", quiet, "do not print frames");
  app.add_option("--seconds", seconds, "stop after this many seconds (interface)")->check(skinwbc::cli::non_negative);
  app.add_option("--count", count, "stop after this many frames")->check(skinwbc::cli::non_negative);
  app.add_option("--throttle-ms", throttle_ms, "print each message type at most once per this many ms (a readable live view)");
  app.add_option("--bitrate", bitrate, "nominal bit rate for the load")->check(skinwbc::cli::positive)->capture_default_str();
  if (const auto rc = skinwbc::cli::parse(app, argc, argv)) return *rc;

  Load load, window;
  long shown = 0, total = 0;
  std::map<std::string, double> last_print;  // message name -> time (throttle)
  auto accept = [&](const proto::CanFrame& f) {
    if (cls && static_cast<int>(proto::id_class(f.id)) != *cls) return false;
    if (board) {
      const int s = proto::id_source(f.id), d = proto::is_polling(proto::id_class(f.id)) ? proto::id_low(f.id) : -1;
      if (s != *board && d != *board) return false;
    }
    if (!message.empty()) {
      const auto* info = proto::identify(f);
      if (!info || message != info->name) return false;
    }
    return true;
  };
  auto handle = [&](double t, const std::string& iface, const proto::CanFrame& f) {
    ++total;
    load.add(f);
    window.add(f);
    if (proto::dispatch(f, [](const auto&) {}) != proto::Error::none) ++load.errors, ++window.errors;
    if (!accept(f)) return;
    ++shown;
    if (quiet) return;
    if (throttle_ms > 0) {
      const auto* info = proto::identify(f);
      const std::string key = (info ? info->name : "?") + std::to_string(proto::id_source(f.id));
      auto it = last_print.find(key);
      if (it != last_print.end() && t - it->second < throttle_ms * 1e-3) return;
      last_print[key] = t;
    }
    std::printf("%14.6f  %-6s %03X  %s\n", t, iface.c_str(), f.id, io::describe(f).c_str());
  };

  if (!log.empty()) {
    std::ifstream in(log);
    std::string line, iface;
    double t0 = -1, t = 0;
    int lineno = 0;
    proto::CanFrame f;
    while (std::getline(in, line) && !(count && shown >= count)) {
      ++lineno;
      if (line.empty()) continue;
      if (!parse_log_line(line, t, iface, f)) {
        std::fprintf(stderr, "skinwbc-candump: %s:%d: not a candump -l line: %s\n", log.c_str(), lineno, line.c_str());
        return 2;
      }
      if (t0 < 0) t0 = t;
      handle(t, iface, f);
    }
    if (stats) load.print(t > t0 && t0 >= 0 ? t - t0 : 1.0, bitrate, stdout);
    return 0;
  }

  try {
    io::CanBus bus(can);
    skinwbc::cli::stop_on_signals(g_stop);
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    auto last_stats = t0;
    proto::CanFrame f;
    while (!g_stop && !(count && shown >= count)) {
      const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
      if (seconds > 0 && elapsed >= seconds) break;
      if (stats_every > 0 && std::chrono::duration<double>(Clock::now() - last_stats).count() >= stats_every) {
        window.print(std::chrono::duration<double>(Clock::now() - last_stats).count(), bitrate, stdout);
        std::fflush(stdout);
        window = Load{};
        last_stats = Clock::now();
      }
      if (!bus.wait(50000)) continue;
      while (bus.receive(f)) {
        handle(std::chrono::duration<double>(Clock::now() - t0).count(), can, f);
        if (count && shown >= count) break;
      }
      std::fflush(stdout);
    }
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    if (stats) load.print(elapsed > 0 ? elapsed : 1.0, bitrate, stdout);
    if (bus.stats().kernel_drops) std::printf("frames the kernel dropped (receive buffer full): %u\n", bus.stats().kernel_drops);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-candump: %s\n", e.what());
    return 1;
  }
}
