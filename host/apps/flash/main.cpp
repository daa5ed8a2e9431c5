// skinwbc-flash: flashes one board, a list, or every board of a type over CAN, from a .bin or .hex
// image (or any payload wrapped on the fly). Progress, verify, summary; clear errors and a non-zero
// exit status for a wrong board type, an image too large, a timeout, a CRC mismatch, a missing board.
#include "skinwbc/cli.hpp"
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "skinwbc/io/can_bus.hpp"
#include "skinwbc/io/flash_session.hpp"
#include "skinwbc/io/image_file.hpp"

using namespace skinwbc;
using Clock = std::chrono::steady_clock;

namespace {
enum Exit { kOk = 0, kUsage = 2, kBadImage = 3, kNotFound = 4, kWrongType = 5, kFailed = 6 };

std::uint64_t now_ms() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now().time_since_epoch()).count());
}
const char* type_name(std::uint8_t t) { return t == 1 ? "skin" : t == 2 ? "ft" : t == 3 ? "motor" : "unknown"; }

struct Target {
  std::uint8_t addr;
  proto::PingReply ping;
  bool in_boot = false;
  std::unique_ptr<io::FlashSession> session;
  Clock::time_point start, end;
  std::string result;
  std::string new_version;
};

// Collects frames for `ms`, calling fn on each.
template <class Fn>
void listen(io::CanBus& bus, int ms, Fn&& fn) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(ms);
  proto::CanFrame f;
  while (Clock::now() < deadline)
    if (bus.wait(5000))
      while (bus.receive(f)) fn(f);
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Flashes skinwbc boards over CAN: one board, a list, or every board of a type."};
  std::string can = "vcan0", file, type_filter, wrap_type, wrap_version = "1.0.0";
  std::vector<int> boards;
  bool dry_run = false, no_reboot = false, rollback = false, quiet = false;
  int timeout_ms = 3000;
  app.add_option("image", file, "image: .bin or .hex skinwbc image; anything else needs --wrap")->check(CLI::ExistingFile);
  app.add_option("--can", can)->capture_default_str();
  app.add_option("-b,--board", boards, "board address (repeat for several)")->check(CLI::Range(1, 14));
  app.add_option("--type", type_filter, "flash every board of this type: skin or ft")->check(CLI::IsMember({"skin", "ft"}));
  app.add_option("--wrap", wrap_type, "wrap a raw payload (e.g. a posix board ELF) as an image for this board type")
      ->check(CLI::IsMember({"skin", "ft"}));
  app.add_option("--wrap-version", wrap_version, "version for --wrap (MAJOR.MINOR.PATCH)");
  app.add_flag("--dry-run", dry_run, "check the image against the boards, write nothing");
  app.add_flag("--no-reboot", no_reboot, "commit but stay in the bootloader");
  app.add_flag("--rollback", rollback, "make the other valid slot active and reboot (no image)");
  app.add_flag("-q,--quiet", quiet, "no progress bar");
  app.add_option("--timeout-ms", timeout_ms, "how long a board may stay silent")->check(CLI::Range(100, 60000));
  skinwbc::cli::require_finite(app);
  CLI11_PARSE(app, argc, argv);
  if (boards.empty() && type_filter.empty()) {
    std::fprintf(stderr, "skinwbc-flash: say which boards: --board N (repeatable) or --type skin|ft\n");
    return kUsage;
  }
  if (!rollback && file.empty()) {
    std::fprintf(stderr, "skinwbc-flash: no image given (see --help)\n");
    return kUsage;
  }
  try {
    std::vector<std::uint8_t> image;
    proto::ImageHeader hdr;
    if (!rollback) {
      const bool hex = file.size() > 4 && file.substr(file.size() - 4) == ".hex";
      auto bytes = io::read_file(file);
      if (hex) bytes = io::parse_intel_hex(std::string(bytes.begin(), bytes.end()), file);
      if (!wrap_type.empty()) {
        unsigned ma = 0, mi = 0, pa = 0;
        if (std::sscanf(wrap_version.c_str(), "%u.%u.%u", &ma, &mi, &pa) != 3) throw std::runtime_error("--wrap-version must be MAJOR.MINOR.PATCH");
        bytes = io::wrap_image(bytes, wrap_type == "ft" ? proto::BoardType::ft : proto::BoardType::skin, static_cast<std::uint8_t>(ma),
                               static_cast<std::uint8_t>(mi), static_cast<std::uint8_t>(pa), 0xFF, proto::kImageFlagPosix, "wrapped", file);
      }
      const std::string why = io::check_image(bytes, &hdr);
      if (!why.empty()) {
        std::fprintf(stderr, "skinwbc-flash: %s: %s\n", file.c_str(), why.c_str());
        return kBadImage;
      }
      image = std::move(bytes);
      std::printf("image %s: %s board, version %d.%d.%d, %.1f KiB\n", file.c_str(), type_name(hdr.board_type), hdr.major, hdr.minor, hdr.patch,
                  image.size() / 1024.0);
    }
    io::CanBus bus(can);
    // 1. Find the boards.
    // Up to 3 rounds: on a lossy bus one Ping or its reply can be lost.
    std::map<int, proto::PingReply> found;
    std::set<int> in_boot;
    for (int round = 0; round < 3; ++round) {
      bus.send(*proto::encode(proto::Ping{}, proto::kHostAddress, proto::kBroadcastAddress));
      bus.send(*proto::encode(proto::BootGetState{}, proto::kHostAddress, proto::kBroadcastAddress));
      listen(bus, 300, [&](const proto::CanFrame& f) {
        if (const auto r = proto::decode<proto::PingReply>(f)) found[r->src] = r->msg;
        if (const auto r = proto::decode<proto::BootState>(f)) in_boot.insert(r->src);
      });
      bool all = !boards.empty();
      for (int a : boards) all = all && (found.count(a) || in_boot.count(a));
      if (all) break;
    }
    std::vector<Target> targets;
    std::set<int> want(boards.begin(), boards.end());
    if (!type_filter.empty())
      for (const auto& [a, p] : found)
        if (std::string(type_name(static_cast<std::uint8_t>(p.board_type))) == type_filter) want.insert(a);
    int rc = kOk;
    for (int a : want) {
      if (!found.count(a) && !in_boot.count(a)) {
        std::fprintf(stderr, "board %d: not found on %s\n", a, can.c_str());
        rc = kNotFound;
        continue;
      }
      Target t{static_cast<std::uint8_t>(a), found.count(a) ? found[a] : proto::PingReply{}, in_boot.count(a) > 0, nullptr, {}, {}, "", ""};
      if (!rollback && found.count(a) && static_cast<std::uint8_t>(t.ping.board_type) != hdr.board_type) {
        std::fprintf(stderr, "board %d: is a %s board, the image is for %s\n", a, type_name(static_cast<std::uint8_t>(t.ping.board_type)),
                     type_name(hdr.board_type));
        rc = kWrongType;
        continue;
      }
      targets.push_back(std::move(t));
    }
    if (targets.empty()) {
      std::fprintf(stderr, "skinwbc-flash: nothing to flash\n");
      return rc ? rc : kNotFound;
    }
    if (dry_run) {
      for (const auto& t : targets)
        std::printf(
            "board %d: %s %s, would get %d.%d.%d (%zu bytes)\n", t.addr, type_name(static_cast<std::uint8_t>(t.ping.board_type)),
            t.in_boot ? "in its bootloader"
                      : ("running " + std::to_string(t.ping.fw_major) + "." + std::to_string(t.ping.fw_minor) + "." + std::to_string(t.ping.fw_patch))
                            .c_str(),
            hdr.major, hdr.minor, hdr.patch, image.size());
      std::printf("dry run: nothing written\n");
      return rc;
    }
    // 2. Into the bootloaders.
    for (auto& t : targets)
      if (!t.in_boot) bus.send(*proto::encode(proto::BootEnter{proto::kBootUnlock}, proto::kHostAddress, t.addr));
    std::set<int> pending;
    for (auto& t : targets)
      if (!t.in_boot) pending.insert(t.addr);
    const auto enter_deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
    while (!pending.empty() && Clock::now() < enter_deadline)
      listen(bus, 50, [&](const proto::CanFrame& f) {
        if (const auto r = proto::decode<proto::BootState>(f); r && r->msg.mode == proto::BoardState::bootloader) pending.erase(r->src);
      });
    for (auto& t : targets) {
      if (pending.count(t.addr)) {
        t.result = "did not enter its bootloader";
        rc = kFailed;
      } else if (rollback) {
        bus.send(*proto::encode(proto::BootRollback{}, proto::kHostAddress, t.addr));
      } else {
        t.session = std::make_unique<io::FlashSession>(t.addr, image, !no_reboot);
        t.session->set_timeout_ms(static_cast<std::uint64_t>(timeout_ms) / 10);
        t.start = Clock::now();
      }
    }
    if (rollback) {
      listen(bus, timeout_ms / 3, [&](const proto::CanFrame& f) {
        if (const auto e = proto::decode<proto::BootError>(f))
          for (auto& t : targets)
            if (t.addr == e->src) t.result = io::FlashSession::result_text(e->msg.result), rc = kFailed;
      });
      for (auto& t : targets)
        if (t.result.empty()) bus.send(*proto::encode(proto::BootReboot{}, proto::kHostAddress, t.addr));
    }
    // 3. Flash, all targets interleaved.
    const bool tty = isatty(1) && !quiet;
    auto progress = [&](bool final) {
      std::string line;
      for (const auto& t : targets) {
        if (!t.session) continue;
        const double p = static_cast<double>(t.session->offset()) / static_cast<double>(t.session->size());
        const int bars = static_cast<int>(p * 20);
        line += "board " + std::to_string(t.addr) + " [" + std::string(static_cast<std::size_t>(bars), '#') +
                std::string(static_cast<std::size_t>(20 - bars), '.') + "] " + std::to_string(static_cast<int>(p * 100)) + "%  ";
      }
      if (tty) std::printf("\r%s", line.c_str());
      else if (final || !quiet) std::printf("%s\n", line.c_str());
      std::fflush(stdout);
    };
    auto last_progress = Clock::now();
    for (;;) {
      bool busy = false;
      for (auto& t : targets) {
        if (!t.session || t.session->finished()) continue;
        busy = true;
        for (const auto& f : t.session->poll(now_ms())) bus.send(f);
      }
      if (!busy) break;
      proto::CanFrame f;
      if (bus.wait(2000))
        while (bus.receive(f))
          for (auto& t : targets)
            if (t.session) t.session->receive(f);
      if (Clock::now() - last_progress > std::chrono::milliseconds(tty ? 100 : 2000)) {
        progress(false);
        last_progress = Clock::now();
      }
    }
    progress(true);
    if (tty) std::printf("\n");
    for (auto& t : targets) {
      if (!t.session) continue;
      t.end = Clock::now();
      if (t.session->step() == io::FlashSession::Step::failed) {
        t.result = t.session->error();
        rc = kFailed;
        // Nothing was committed: send the board back to the image it was running.
        if (!no_reboot) bus.send(*proto::encode(proto::BootReboot{}, proto::kHostAddress, t.addr));
      }
    }
    // 4. Back in the app with the new version?
    if (!no_reboot) {
      std::set<int> waiting;
      for (auto& t : targets)
        if (t.result.empty()) waiting.insert(t.addr);
      // BootReboot is not acknowledged (the board is gone): a board not back in its app after
      // 1.5 s gets it again (a lost frame leaves it waiting in its bootloader; the app ignores it).
      const auto deadline = Clock::now() + std::chrono::milliseconds(3 * timeout_ms);
      auto rebooted = Clock::now();
      while (!waiting.empty() && Clock::now() < deadline) {
        if (Clock::now() - rebooted > std::chrono::milliseconds(1500)) {
          for (const int a : waiting) bus.send(*proto::encode(proto::BootReboot{}, proto::kHostAddress, static_cast<std::uint8_t>(a)));
          rebooted = Clock::now();
        }
        bus.send(*proto::encode(proto::Ping{}, proto::kHostAddress, proto::kBroadcastAddress));
        listen(bus, 200, [&](const proto::CanFrame& f) {
          if (const auto r = proto::decode<proto::PingReply>(f); r && waiting.count(r->src))
            for (auto& t : targets)
              if (t.addr == r->src) {
                t.new_version = std::to_string(r->msg.fw_major) + "." + std::to_string(r->msg.fw_minor) + "." + std::to_string(r->msg.fw_patch);
                t.ping = r->msg;  // the app's answer: its type too (a blank board's bootloader did not say)
                waiting.erase(r->src);
              }
        });
      }
      for (auto& t : targets)
        if (waiting.count(t.addr)) t.result = "flashed, but did not come back after the reboot", rc = kFailed;
    }
    std::printf("%-6s %-8s %-10s %8s %8s %9s %8s  %s\n", "board", "type", "version", "KiB", "seconds", "KiB/s", "rewinds", "result");
    for (const auto& t : targets) {
      const double s = t.session ? std::chrono::duration<double>(t.end - t.start).count() : 0;
      // A board flashed in its bootloader and not back (--no-reboot): the image's type, which its bootloader checked.
      const auto type = t.ping.board_type != proto::BoardType::unknown ? static_cast<std::uint8_t>(t.ping.board_type)
                        : t.session                                    ? hdr.board_type
                                                                       : 0;
      std::printf("%-6d %-8s %-10s %8.1f %8.2f %9.1f %8u  %s\n", t.addr, type_name(type), t.new_version.empty() ? "-" : t.new_version.c_str(),
                  image.size() / 1024.0, s, s > 0 ? image.size() / 1024.0 / s : 0, t.session ? t.session->rewinds() : 0,
                  t.result.empty() ? "ok" : t.result.c_str());
    }
    return rc;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-flash: %s\n", e.what());
    return 1;
  }
}
