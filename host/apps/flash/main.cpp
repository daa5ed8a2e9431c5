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
#include <stdexcept>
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
const char* type_name(std::uint8_t t) { return proto::board_type_name(static_cast<proto::BoardType>(t)); }  // an image header's byte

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

struct Options {
  std::string can = "vcan0", file, type_filter, wrap_type, wrap_version = "1.0.0";
  std::vector<int> boards;
  bool dry_run = false, no_reboot = false, rollback = false, quiet = false;
  int timeout_ms = 3000;
};

void add_options(CLI::App& app, Options& o) {
  app.add_option("image", o.file, "image: .bin or .hex skinwbc image; anything else needs --wrap")->check(CLI::ExistingFile);
  app.add_option("--can", o.can)->capture_default_str();
  app.add_option("-b,--board", o.boards, "board address (repeat for several)")->check(CLI::Range(1, 14));
  app.add_option("--type", o.type_filter, "flash every board of this type: skin or ft")->check(CLI::IsMember({"skin", "ft"}));
  app.add_option("--wrap", o.wrap_type, "wrap a raw payload (e.g. a posix board ELF) as an image for this board type")
      ->check(CLI::IsMember({"skin", "ft"}));
  app.add_option("--wrap-version", o.wrap_version, "version for --wrap (MAJOR.MINOR.PATCH)");
  app.add_flag("--dry-run", o.dry_run, "check the image against the boards, write nothing");
  app.add_flag("--no-reboot", o.no_reboot, "commit but stay in the bootloader");
  app.add_flag("--rollback", o.rollback, "make the other valid slot active and reboot (no image)");
  app.add_flag("-q,--quiet", o.quiet, "no progress bar");
  app.add_option("--timeout-ms", o.timeout_ms, "how long a board may stay silent")->check(CLI::Range(100, 60000));
}

struct BadImage : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The image from a .bin, a .hex, or a raw payload wrapped on the fly; checked before any bus is opened.
std::vector<std::uint8_t> load_image(const Options& o, proto::ImageHeader& hdr) {
  const bool hex = o.file.size() > 4 && o.file.substr(o.file.size() - 4) == ".hex";
  auto bytes = io::read_file(o.file);
  if (hex) bytes = io::parse_intel_hex(std::string(bytes.begin(), bytes.end()), o.file);
  if (!o.wrap_type.empty()) {
    unsigned ma = 0, mi = 0, pa = 0;
    if (std::sscanf(o.wrap_version.c_str(), "%u.%u.%u", &ma, &mi, &pa) != 3) throw std::runtime_error("--wrap-version must be MAJOR.MINOR.PATCH");
    bytes = io::wrap_image(bytes, o.wrap_type == "ft" ? proto::BoardType::ft : proto::BoardType::skin, static_cast<std::uint8_t>(ma),
                           static_cast<std::uint8_t>(mi), static_cast<std::uint8_t>(pa), 0xFF, proto::kImageFlagPosix, "wrapped", o.file);
  }
  const std::string why = io::check_image(bytes, &hdr);
  if (!why.empty()) throw BadImage(o.file + ": " + why);
  std::printf("image %s: %s board, version %d.%d.%d, %.1f KiB\n", o.file.c_str(), type_name(hdr.board_type), hdr.major, hdr.minor, hdr.patch,
              bytes.size() / 1024.0);
  return bytes;
}

// One flashing run: find the boards, send them into their bootloaders, flash them interleaved,
// see them back in their apps, and print the summary. `rc` is the exit status so far.
class FlashRun {
 public:
  FlashRun(const Options& o, std::vector<std::uint8_t> image, const proto::ImageHeader& hdr)
      : o_(o), bus_(o.can), image_(std::move(image)), hdr_(hdr) {}

  int run() {
    find_targets();
    if (targets_.empty()) {
      std::fprintf(stderr, "skinwbc-flash: nothing to flash\n");
      return rc_ ? rc_ : kNotFound;
    }
    if (o_.dry_run) return dry_run();
    enter_bootloaders();
    if (o_.rollback) roll_back();
    flash();
    if (!o_.no_reboot) confirm_reboot();
    print_summary();
    return rc_;
  }

 private:
  // 1. Find the boards. Up to 3 rounds: on a lossy bus one Ping or its reply can be lost.
  void find_targets() {
    std::map<int, proto::PingReply> found;
    std::set<int> in_boot;
    for (int round = 0; round < 3; ++round) {
      bus_.send(*proto::encode(proto::Ping{}, proto::kHostAddress, proto::kBroadcastAddress));
      bus_.send(*proto::encode(proto::BootGetState{}, proto::kHostAddress, proto::kBroadcastAddress));
      listen(bus_, 300, [&](const proto::CanFrame& f) {
        if (const auto r = proto::decode<proto::PingReply>(f)) found[r->src] = r->msg;
        if (const auto r = proto::decode<proto::BootState>(f)) in_boot.insert(r->src);
      });
      bool all = !o_.boards.empty();
      for (int a : o_.boards) all = all && (found.count(a) || in_boot.count(a));
      if (all) break;
    }
    std::set<int> want(o_.boards.begin(), o_.boards.end());
    if (!o_.type_filter.empty())
      for (const auto& [a, p] : found)
        if (std::string(type_name(static_cast<std::uint8_t>(p.board_type))) == o_.type_filter) want.insert(a);
    for (int a : want) {
      if (!found.count(a) && !in_boot.count(a)) {
        std::fprintf(stderr, "board %d: not found on %s\n", a, o_.can.c_str());
        rc_ = kNotFound;
        continue;
      }
      Target t{static_cast<std::uint8_t>(a), found.count(a) ? found[a] : proto::PingReply{}, in_boot.count(a) > 0, nullptr, {}, {}, "", ""};
      if (!o_.rollback && found.count(a) && static_cast<std::uint8_t>(t.ping.board_type) != hdr_.board_type) {
        std::fprintf(stderr, "board %d: is a %s board, the image is for %s\n", a, type_name(static_cast<std::uint8_t>(t.ping.board_type)),
                     type_name(hdr_.board_type));
        rc_ = kWrongType;
        continue;
      }
      targets_.push_back(std::move(t));
    }
  }

  int dry_run() const {
    for (const auto& t : targets_)
      std::printf("board %d: %s %s, would get %d.%d.%d (%zu bytes)\n", t.addr, type_name(static_cast<std::uint8_t>(t.ping.board_type)),
                  t.in_boot
                      ? "in its bootloader"
                      : ("running " + std::to_string(t.ping.fw_major) + "." + std::to_string(t.ping.fw_minor) + "." + std::to_string(t.ping.fw_patch))
                            .c_str(),
                  hdr_.major, hdr_.minor, hdr_.patch, image_.size());
    std::printf("dry run: nothing written\n");
    return rc_;
  }

  // 2. Into the bootloaders; a session for each board that is there.
  void enter_bootloaders() {
    std::set<int> pending;
    for (auto& t : targets_)
      if (!t.in_boot) bus_.send(*proto::encode(proto::BootEnter{proto::kBootUnlock}, proto::kHostAddress, t.addr)), pending.insert(t.addr);
    const auto enter_deadline = Clock::now() + std::chrono::milliseconds(o_.timeout_ms);
    while (!pending.empty() && Clock::now() < enter_deadline)
      listen(bus_, 50, [&](const proto::CanFrame& f) {
        if (const auto r = proto::decode<proto::BootState>(f); r && r->msg.mode == proto::BoardState::bootloader) pending.erase(r->src);
      });
    for (auto& t : targets_) {
      if (pending.count(t.addr)) {
        t.result = "did not enter its bootloader";
        rc_ = kFailed;
      } else if (o_.rollback) {
        bus_.send(*proto::encode(proto::BootRollback{}, proto::kHostAddress, t.addr));
      } else {
        t.session = std::make_unique<io::FlashSession>(t.addr, image_, !o_.no_reboot);
        t.session->set_timeout_ms(static_cast<std::uint64_t>(o_.timeout_ms) / 10);
        t.start = Clock::now();
      }
    }
  }

  void roll_back() {
    listen(bus_, o_.timeout_ms / 3, [&](const proto::CanFrame& f) {
      if (const auto e = proto::decode<proto::BootError>(f))
        for (auto& t : targets_)
          if (t.addr == e->src) t.result = io::FlashSession::result_text(e->msg.result), rc_ = kFailed;
    });
    for (auto& t : targets_)
      if (t.result.empty()) bus_.send(*proto::encode(proto::BootReboot{}, proto::kHostAddress, t.addr));
  }

  void progress(bool final, bool tty) const {
    std::string line;
    for (const auto& t : targets_) {
      if (!t.session) continue;
      const double p = static_cast<double>(t.session->offset()) / static_cast<double>(t.session->size());
      const int bars = static_cast<int>(p * 20);
      line += "board " + std::to_string(t.addr) + " [" + std::string(static_cast<std::size_t>(bars), '#') +
              std::string(static_cast<std::size_t>(20 - bars), '.') + "] " + std::to_string(static_cast<int>(p * 100)) + "%  ";
    }
    if (tty) std::printf("\r%s", line.c_str());
    else if (final || !o_.quiet) std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  }

  // 3. Flash, all targets interleaved.
  void flash() {
    const bool tty = isatty(1) && !o_.quiet;
    auto last_progress = Clock::now();
    for (;;) {
      bool busy = false;
      for (auto& t : targets_) {
        if (!t.session || t.session->finished()) continue;
        busy = true;
        for (const auto& f : t.session->poll(now_ms())) bus_.send(f);
      }
      if (!busy) break;
      proto::CanFrame f;
      if (bus_.wait(2000))
        while (bus_.receive(f))
          for (auto& t : targets_)
            if (t.session) t.session->receive(f);
      if (Clock::now() - last_progress > std::chrono::milliseconds(tty ? 100 : 2000)) {
        progress(false, tty);
        last_progress = Clock::now();
      }
    }
    progress(true, tty);
    if (tty) std::printf("\n");
    for (auto& t : targets_) {
      if (!t.session) continue;
      t.end = Clock::now();
      if (t.session->step() == io::FlashSession::Step::failed) {
        t.result = t.session->error();
        rc_ = kFailed;
        // Nothing was committed: send the board back to the image it was running.
        if (!o_.no_reboot) bus_.send(*proto::encode(proto::BootReboot{}, proto::kHostAddress, t.addr));
      }
    }
  }

  // 4. Back in the app with the new version? BootReboot is not acknowledged (the board is gone): a
  // board not back in its app after 1.5 s gets it again (a lost frame leaves it waiting in its
  // bootloader; the app ignores it).
  void confirm_reboot() {
    std::set<int> waiting;
    for (auto& t : targets_)
      if (t.result.empty()) waiting.insert(t.addr);
    const auto deadline = Clock::now() + std::chrono::milliseconds(3 * o_.timeout_ms);
    auto rebooted = Clock::now();
    while (!waiting.empty() && Clock::now() < deadline) {
      if (Clock::now() - rebooted > std::chrono::milliseconds(1500)) {
        for (const int a : waiting) bus_.send(*proto::encode(proto::BootReboot{}, proto::kHostAddress, static_cast<std::uint8_t>(a)));
        rebooted = Clock::now();
      }
      bus_.send(*proto::encode(proto::Ping{}, proto::kHostAddress, proto::kBroadcastAddress));
      listen(bus_, 200, [&](const proto::CanFrame& f) {
        if (const auto r = proto::decode<proto::PingReply>(f); r && waiting.count(r->src))
          for (auto& t : targets_)
            if (t.addr == r->src) {
              t.new_version = std::to_string(r->msg.fw_major) + "." + std::to_string(r->msg.fw_minor) + "." + std::to_string(r->msg.fw_patch);
              t.ping = r->msg;  // the app's answer: its type too (a blank board's bootloader did not say)
              waiting.erase(r->src);
            }
      });
    }
    for (auto& t : targets_)
      if (waiting.count(t.addr)) t.result = "flashed, but did not come back after the reboot", rc_ = kFailed;
  }

  void print_summary() const {
    std::printf("%-6s %-8s %-10s %8s %8s %9s %8s  %s\n", "board", "type", "version", "KiB", "seconds", "KiB/s", "rewinds", "result");
    for (const auto& t : targets_) {
      const double s = t.session ? std::chrono::duration<double>(t.end - t.start).count() : 0;
      // A board flashed in its bootloader and not back (--no-reboot): the image's type, which its bootloader checked.
      const auto type = t.ping.board_type != proto::BoardType::unknown ? static_cast<std::uint8_t>(t.ping.board_type)
                        : t.session                                    ? hdr_.board_type
                                                                       : 0;
      std::printf("%-6d %-8s %-10s %8.1f %8.2f %9.1f %8u  %s\n", t.addr, type_name(type), t.new_version.empty() ? "-" : t.new_version.c_str(),
                  image_.size() / 1024.0, s, s > 0 ? image_.size() / 1024.0 / s : 0, t.session ? t.session->rewinds() : 0,
                  t.result.empty() ? "ok" : t.result.c_str());
    }
  }

  const Options& o_;
  io::CanBus bus_;
  std::vector<std::uint8_t> image_;
  proto::ImageHeader hdr_;
  std::vector<Target> targets_;
  int rc_ = kOk;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const auto rc = skinwbc::cli::parse_into(o, "Flashes skinwbc boards over CAN: one board, a list, or every board of a type.", argc, argv))
    return *rc;
  if (o.boards.empty() && o.type_filter.empty()) {
    std::fprintf(stderr, "skinwbc-flash: say which boards: --board N (repeatable) or --type skin|ft\n");
    return kUsage;
  }
  if (!o.rollback && o.file.empty()) {
    std::fprintf(stderr, "skinwbc-flash: no image given (see --help)\n");
    return kUsage;
  }
  try {
    proto::ImageHeader hdr;
    std::vector<std::uint8_t> image = o.rollback ? std::vector<std::uint8_t>{} : load_image(o, hdr);
    return FlashRun(o, std::move(image), hdr).run();
  } catch (const BadImage& e) {
    std::fprintf(stderr, "skinwbc-flash: %s\n", e.what());
    return kBadImage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-flash: %s\n", e.what());
    return 1;
  }
}
