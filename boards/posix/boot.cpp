// skinwbc-posix-boot: the bootloader of a posix board. Its flash is a file with the MCU's layout
// (two slots and two metadata records); a slot holds a posix build of the board app. At start it
// announces itself; unless told to stay within 100 ms (any bootloader command) it boots the active
// valid slot by exec'ing it. The app comes back here by exec'ing this program (BootEnter).
#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bootloader/bootloader.hpp"
#include "socketcan.hpp"

using namespace skinwbc;
using Clock = std::chrono::steady_clock;

namespace {
constexpr std::uint32_t kSlot = 8u << 20;  // 8 MiB per slot: a posix board app
constexpr fw::FlashLayout kPosixLayout{{0, kSlot}, kSlot, {2 * kSlot, 2 * kSlot + 4096}, 4096};
constexpr std::uint32_t kFlashSize = 2 * kSlot + 8192;

// A power cut for the tests (SKINWBC_POWER_CUT=KIND:N): the process dies (_exit) inside a flash
// operation, leaving what a cut leaves: erase:N, N bytes of the slot's erase done; program:N, the
// image programmed up to byte N, the page that crosses it torn (programmed in part); verify:N,
// BootEnd's CRC read to byte N; commit:N, the new metadata record erased and N of its bytes
// programmed. N counts within the one transfer.
struct PowerCut {
  enum class Kind { none, erase, program, verify, commit } kind = Kind::none;
  std::uint64_t at = 0;
  static PowerCut from_env() {
    PowerCut c;
    const char* e = std::getenv("SKINWBC_POWER_CUT");
    if (!e || !*e) return c;
    const std::string s(e);
    const auto colon = s.find(':');
    const std::string k = s.substr(0, colon);
    c.kind = k == "erase" ? Kind::erase : k == "program" ? Kind::program : k == "verify" ? Kind::verify : k == "commit" ? Kind::commit : Kind::none;
    char* end = nullptr;
    c.at = colon == std::string::npos ? 0 : std::strtoull(s.c_str() + colon + 1, &end, 10);
    if (c.kind == Kind::none || colon == std::string::npos || !end || *end)
      throw std::runtime_error("SKINWBC_POWER_CUT='" + s + "': expected erase|program|verify|commit:BYTES");
    return c;
  }
};

class FileFlash {
 public:
  enum class Phase { transfer, verify, commit };  // which bootloader command is running (for PowerCut)
  explicit FileFlash(const std::string& path) : cut_(PowerCut::from_env()) {
    fd_ = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error(path + ": cannot open flash file: " + std::strerror(errno));
    struct stat st {};
    fstat(fd_, &st);
    if (st.st_size < kFlashSize) {  // a new, erased flash
      std::vector<std::uint8_t> ff(65536, 0xFF);
      for (off_t o = st.st_size; o < kFlashSize; o += static_cast<off_t>(ff.size()))
        if (pwrite(fd_, ff.data(), std::min<std::size_t>(ff.size(), static_cast<std::size_t>(kFlashSize - o)), o) < 0)
          throw std::runtime_error(path + ": cannot initialise the flash file");
    }
    if (cut_.kind != PowerCut::Kind::none) std::fprintf(stderr, "bootloader: a power cut is armed (%s)\n", std::getenv("SKINWBC_POWER_CUT"));
  }
  ~FileFlash() { close(fd_); }
  void set_phase(Phase p) { phase_ = p; }
  bool read(std::uint32_t off, std::uint8_t* b, std::uint32_t n) {
    if (phase_ == Phase::verify && cut_.kind == PowerCut::Kind::verify && done_ + n > cut_.at)
      power_cut("verify", cut_.at, off + static_cast<std::uint32_t>(cut_.at - done_), 0, n);
    if (phase_ == Phase::verify) done_ += n;
    return pread(fd_, b, n, off) == static_cast<ssize_t>(n);
  }
  bool erase(std::uint32_t off, std::uint32_t n) {
    std::vector<std::uint8_t> ff(n, 0xFF);
    if (phase_ == Phase::transfer && cut_.kind == PowerCut::Kind::erase && done_ + n > cut_.at) {
      const auto part = static_cast<std::uint32_t>(cut_.at - done_);
      pwrite(fd_, ff.data(), part, off);
      power_cut("erase", cut_.at, off, part, n);
    }
    if (phase_ == Phase::transfer && cut_.kind == PowerCut::Kind::erase) done_ += n;
    return pwrite(fd_, ff.data(), n, off) == static_cast<ssize_t>(n);
  }
  bool program(std::uint32_t off, const std::uint8_t* b, std::uint32_t n) {
    const bool counted =
        (phase_ == Phase::transfer && cut_.kind == PowerCut::Kind::program) || (phase_ == Phase::commit && cut_.kind == PowerCut::Kind::commit);
    if (counted && done_ + n > cut_.at) {  // a torn page: its first bytes only
      const auto part = static_cast<std::uint32_t>(cut_.at - done_);
      pwrite(fd_, b, part, off);
      power_cut(phase_ == Phase::commit ? "commit" : "program", cut_.at, off, part, n);
    }
    if (counted) done_ += n;
    // fdatasync: a power cut (kill -9) must not lose what the bootloader already acked
    return pwrite(fd_, b, n, off) == static_cast<ssize_t>(n) && fdatasync(fd_) == 0;
  }

 private:
  [[noreturn]] void power_cut(const char* what, std::uint64_t at, std::uint32_t off, std::uint32_t part, std::uint32_t n) {
    fdatasync(fd_);
    std::fprintf(stderr, "bootloader: power cut: %s at byte %llu (flash offset 0x%x: %u of the %u bytes of that operation done)\n", what,
                 static_cast<unsigned long long>(at), off, part, n);
    std::fflush(stderr);
    _exit(137);
  }
  int fd_ = -1;
  PowerCut cut_;
  Phase phase_ = Phase::transfer;
  std::uint64_t done_ = 0;  // bytes of the armed kind so far
};

proto::BoardType parse_type(const std::string& s) {
  if (s == "skin") return proto::BoardType::skin;
  if (s == "ft") return proto::BoardType::ft;
  throw CLI::ValidationError("--board-type", "skin or ft");
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Bootloader of a posix board: flashing over CAN into a flash file, then exec of the active image."};
  std::string can = "vcan0", flash_path, type_name;
  int address = 1, hw_rev = 1;
  bool stay = false;
  std::vector<std::string> app_args;
  app.add_option("--can", can)->capture_default_str();
  app.add_option("--flash", flash_path, "the board's flash file (created erased when missing)")->required();
  app.add_option("--board-type", type_name, "skin or ft")->required();
  app.add_option("--address", address, "CAN address")->check(CLI::Range(1, 14));
  app.add_option("--hw-rev", hw_rev)->check(CLI::Range(0, 255));
  app.add_flag("--stay", stay, "stay in the bootloader (as after BootEnter)");
  app.add_option("app_args", app_args, "arguments for the board app (after --)");
  CLI11_PARSE(app, argc, argv);
  try {
    const proto::BoardType type = parse_type(type_name);
    FileFlash flash(flash_path);
    posix::SocketCan bus(can);
    fw::Bootloader<FileFlash> bl(flash, kPosixLayout, type, static_cast<std::uint8_t>(hw_rev), static_cast<std::uint8_t>(address));
    fw::Bootloader<FileFlash>::Out out;
    auto drain = [&] {
      proto::CanFrame f;
      while (out.pop(f)) bus.send(f);
    };
    bl.announce(out);
    drain();
    std::fprintf(stderr, "bootloader: %s board %d, active slot %d, valid slots 0x%x%s\n", type_name.c_str(), address, bl.active_slot(),
                 bl.state().valid_slots, stay ? ", staying" : "");
    const auto t0 = Clock::now();
    auto last_announce = t0;
    for (;;) {
      const bool window_open = Clock::now() - t0 < std::chrono::milliseconds(100);
      if (!stay && !window_open) {
        const int slot = bl.boot_slot();
        if (slot >= 0) {
          proto::ImageHeader h;
          bl.slot_valid(static_cast<std::uint8_t>(slot), &h);
          // Unpack the payload into an executable next to the flash file and exec it.
          const std::string exe = flash_path + ".slot" + std::to_string(slot);
          const int fd = open(exe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0755);
          std::vector<std::uint8_t> buf(h.payload_size);
          const bool ok = fd >= 0 && flash.read(kPosixLayout.slot_offset[slot] + 64, buf.data(), h.payload_size) &&
                          write(fd, buf.data(), buf.size()) == static_cast<ssize_t>(buf.size());
          if (fd >= 0) close(fd);
          if (ok) {
            std::fprintf(stderr, "bootloader: booting slot %d, version %d.%d.%d\n", slot, h.major, h.minor, h.patch);
            // The app finds its way back here through these.
            setenv("SKINWBC_BOOTLOADER", argv[0], 1);
            std::string joined;
            for (int i = 1; i < argc; ++i) joined += std::string(argv[i]) + '\x1f';
            setenv("SKINWBC_BOOTLOADER_ARGS", joined.c_str(), 1);
            // The version a board reports is the one its image header names.
            std::string version = std::to_string(h.major) + "." + std::to_string(h.minor) + "." + std::to_string(h.patch);
            std::string version_flag = "--version";
            std::vector<char*> args{const_cast<char*>(exe.c_str())};
            for (auto& a : app_args) args.push_back(a.data());
            args.push_back(version_flag.data());
            args.push_back(version.data());
            args.push_back(nullptr);
            execv(exe.c_str(), args.data());
            std::perror("bootloader: exec");
          }
          stay = true;  // could not boot: stay and be flashed
        } else {
          stay = true;
          std::fprintf(stderr, "bootloader: no valid image, staying\n");
        }
      }
      if (stay && Clock::now() - last_announce > std::chrono::seconds(1)) {
        bl.announce(out);  // a board with nothing to boot keeps saying so
        last_announce = Clock::now();
      }
      if (bus.wait_readable(window_open ? 10000 : 100000)) {
        proto::CanFrame f;
        while (bus.receive(f)) {
          // A host command addressed to us (not another board's flashing traffic): stay.
          if (proto::id_class(f.id) == proto::MsgClass::bootloader && proto::id_source(f.id) == proto::kHostAddress &&
              (proto::id_low(f.id) == address || proto::id_low(f.id) == proto::kBroadcastAddress))
            stay = true;
          // The command's phase, for a test's power cut: BootEnd verifies, BootCommit writes the record.
          const auto boot = proto::id_class(f.id) == proto::MsgClass::bootloader && f.len > 0 ? f.data[0] : 0;
          flash.set_phase(boot == proto::BootEnd::info.disc_value      ? FileFlash::Phase::verify
                          : boot == proto::BootCommit::info.disc_value ? FileFlash::Phase::commit
                                                                       : FileFlash::Phase::transfer);
          const fw::BootAction act = bl.on_frame(f, out);
          flash.set_phase(FileFlash::Phase::transfer);
          if (act == fw::BootAction::reboot) {
            drain();
            std::fprintf(stderr, "bootloader: reboot\n");
            stay = false;
            // "reboot": run the boot decision again, without --stay
            std::vector<char*> again;
            for (int i = 0; i < argc; ++i)
              if (std::strcmp(argv[i], "--stay") != 0) again.push_back(argv[i]);
            again.push_back(nullptr);
            execv(argv[0], again.data());
          }
        }
      }
      drain();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-posix-boot: %s\n", e.what());
    return 1;
  }
}
