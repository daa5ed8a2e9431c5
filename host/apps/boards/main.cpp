// skinwbc-boards: finds the sensor boards on a bus, gets and sets their parameters, saves them to
// NV, and reports boards that go missing.
#include "skinwbc/cli.hpp"
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "skinwbc/io/can_bus.hpp"
#include "skinwbc/io/describe.hpp"

using namespace skinwbc;
using Clock = std::chrono::steady_clock;

namespace {
volatile std::sig_atomic_t g_stop = 0;
enum Exit { kOk = 0, kUsage = 2, kMissing = 3, kNoReply = 4, kRefused = 5 };

const char* error_name(proto::BoardError e) {
  switch (e) {
    case proto::BoardError::unknown_command: return "unknown command";
    case proto::BoardError::bad_argument: return "bad argument";
    case proto::BoardError::not_supported: return "not supported by this board";
    case proto::BoardError::nv_failure: return "NV storage failure";
    case proto::BoardError::busy: return "busy";
    case proto::BoardError::wrong_serial: return "wrong serial";
    default: return "?";
  }
}

// Sends `cmd` to `addr` and waits for reply R from it (or ErrorReply). Prints the reply.
template <class R, class C>
int request(io::CanBus& bus, std::uint8_t addr, const C& cmd, int timeout_ms, std::uint8_t reply_from = 0) {
  const auto f = proto::encode(cmd, proto::kHostAddress, addr);
  if (!f) {
    std::fprintf(stderr, "skinwbc-boards: invalid command: %s\n", proto::to_string(f.error()));
    return kUsage;
  }
  if (!bus.send(*f)) {
    std::fprintf(stderr, "skinwbc-boards: cannot send on %s\n", bus.name().c_str());
    return kNoReply;
  }
  const std::uint8_t from = reply_from ? reply_from : addr;
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  proto::CanFrame rx;
  while (Clock::now() < deadline) {
    if (!bus.wait(10000)) continue;
    while (bus.receive(rx)) {
      if (proto::id_source(rx.id) != from) continue;
      if (const auto r = proto::decode<R>(rx)) {
        std::printf("%s\n", io::describe(*r).c_str());
        return kOk;
      }
      if (const auto e = proto::decode<proto::ErrorReply>(rx); e && e->msg.opcode == C::info.disc_value) {
        std::fprintf(stderr, "board %d: error: %s\n", from, error_name(e->msg.code));
        return kRefused;
      }
    }
  }
  std::fprintf(stderr, "skinwbc-boards: no reply from board %d within %d ms\n", from, timeout_ms);
  return kNoReply;
}

std::set<int> parse_list(const std::string& s) {
  std::set<int> out;
  std::size_t i = 0;
  while (i < s.size()) {
    const auto j = s.find(',', i);
    out.insert(std::stoi(s.substr(i, j - i)));
    if (j == std::string::npos) break;
    i = j + 1;
  }
  return out;
}

struct Options {
  std::string can = "vcan0", expect, param;
  int timeout_ms = 300, addr = 0, missing_ms = 300;
  std::vector<long> values;
  double seconds = 0;
};

int discover(io::CanBus& bus, const Options& o) {
  const int timeout_ms = o.timeout_ms;
  const std::string &expect = o.expect, &can = o.can;
  const auto p = proto::encode(proto::Ping{}, proto::kHostAddress, proto::kBroadcastAddress);
  const auto s = proto::encode(proto::GetSerial{}, proto::kHostAddress, proto::kBroadcastAddress);
  bus.send(*p);
  bus.send(*s);
  std::map<int, proto::PingReply> pings;
  std::map<int, proto::SerialReply> serials;
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  proto::CanFrame rx;
  while (Clock::now() < deadline)
    if (bus.wait(10000))
      while (bus.receive(rx)) {
        if (const auto r = proto::decode<proto::PingReply>(rx)) pings[r->src] = r->msg;
        if (const auto r = proto::decode<proto::SerialReply>(rx)) serials[r->src] = r->msg;
      }
  std::printf("%-8s %-6s %-9s %-10s %-10s\n", "address", "type", "firmware", "state", "serial");
  for (const auto& [ad, pr] : pings) {
    const auto sr = serials.find(ad);
    std::printf("%-8d %-6s %d.%d.%-5d %-10s %-10s\n", ad, proto::board_type_name(pr.board_type), pr.fw_major, pr.fw_minor, pr.fw_patch,
                pr.state == proto::BoardState::app          ? "app"
                : pr.state == proto::BoardState::bootloader ? "bootloader"
                                                            : "safe",
                sr == serials.end() ? "?" : std::to_string(sr->second.serial).c_str());
  }
  int rc = kOk;
  if (!expect.empty())
    for (int e : parse_list(expect))
      if (!pings.count(e)) {
        std::printf("board %d: MISSING\n", e);
        rc = kMissing;
      }
  std::printf("%zu board(s) found on %s\n", pings.size(), can.c_str());
  return rc;
}

// A command's values, checked for their count.
struct Values {
  const Options& o;
  bool need(std::size_t n) const {
    if (o.values.size() != n) {
      std::fprintf(stderr, "skinwbc-boards: %s takes %zu value(s), got %zu (see --help)\n", o.param.c_str(), n, o.values.size());
      return false;
    }
    return true;
  }
  std::uint8_t u8(std::size_t i) const { return static_cast<std::uint8_t>(o.values[i]); }
  std::uint16_t u16(std::size_t i) const { return static_cast<std::uint16_t>(o.values[i]); }
  std::int16_t i16(std::size_t i) const { return static_cast<std::int16_t>(o.values[i]); }
};

int get_parameter(io::CanBus& bus, const Options& o) {
  const auto a = static_cast<std::uint8_t>(o.addr);
  const std::string& param = o.param;
  const int timeout_ms = o.timeout_ms;
  const Values v{o};
  if (param == "tx-mode") return request<proto::TxModeReply>(bus, a, proto::GetTxMode{}, timeout_ms);
  if (param == "skin-board") return request<proto::SkinBoardReply>(bus, a, proto::SkinGetBoard{}, timeout_ms);
  if (param == "skin-triangle" && v.need(1)) return request<proto::SkinTriangleReply>(bus, a, proto::SkinGetTriangle{v.u8(0)}, timeout_ms);
  if (param == "ft-matrix" && v.need(2)) return request<proto::FtMatrixReply>(bus, a, proto::FtGetMatrix{v.u8(0), v.u8(1)}, timeout_ms);
  if (param == "ft-tare" && v.need(1)) return request<proto::FtTareReply>(bus, a, proto::FtGetTare{v.u8(0)}, timeout_ms);
  if (param == "ft-full-scale" && v.need(1)) return request<proto::FtFullScaleReply>(bus, a, proto::FtGetFullScale{v.u8(0)}, timeout_ms);
  std::fprintf(stderr, "skinwbc-boards: unknown parameter '%s' or wrong arguments (see get --help)\n", param.c_str());
  return kUsage;
}

int set_parameter(io::CanBus& bus, const Options& o) {
  const auto a = static_cast<std::uint8_t>(o.addr);
  const std::string& param = o.param;
  const int timeout_ms = o.timeout_ms;
  const Values v{o};
  if (param == "tx-mode" && v.need(2))
    return request<proto::TxModeReply>(bus, a, proto::SetTxMode{{static_cast<proto::TxMode>(o.values[0]), v.u16(1)}}, timeout_ms);
  if (param == "skin-board" && v.need(3))
    return request<proto::SkinBoardReply>(bus, a, proto::SkinSetBoard{{v.u16(0), v.u8(1), v.u8(2)}}, timeout_ms);
  if (param == "skin-triangle" && v.need(4))
    return request<proto::SkinTriangleReply>(bus, a, proto::SkinSetTriangle{{v.u8(0), v.u8(1), v.u8(2), v.u16(3)}}, timeout_ms);
  if (param == "ft-matrix" && v.need(3)) return request<proto::FtMatrixReply>(bus, a, proto::FtSetMatrix{{v.u8(0), v.u8(1), v.i16(2)}}, timeout_ms);
  if (param == "ft-tare" && v.need(2)) return request<proto::FtTareReply>(bus, a, proto::FtSetTare{{v.u8(0), v.i16(1)}}, timeout_ms);
  if (param == "ft-full-scale" && v.need(2)) return request<proto::FtFullScaleReply>(bus, a, proto::FtSetFullScale{{v.u8(0), v.u16(1)}}, timeout_ms);
  if (param == "address" && v.need(2))
    return request<proto::AddressReply>(bus, a, proto::SetAddress{v.u8(0), static_cast<std::uint32_t>(o.values[1])}, timeout_ms, v.u8(0));
  std::fprintf(stderr, "skinwbc-boards: unknown parameter '%s' or wrong values (see set --help)\n", param.c_str());
  return kUsage;
}

int watch_heartbeats(io::CanBus& bus, const Options& o) {
  const double seconds = o.seconds;
  const int missing_ms = o.missing_ms;
  const std::string& expect = o.expect;
  skinwbc::cli::stop_on_signals(g_stop);
  const auto boards = parse_list(expect);
  std::map<int, Clock::time_point> last;
  std::map<int, bool> missing;
  const auto t0 = Clock::now();
  for (int b : boards) last[b] = t0, missing[b] = false;
  proto::CanFrame rx;
  int rc = kOk;
  std::set<int> heard;
  while (!g_stop && (seconds <= 0 || Clock::now() - t0 < std::chrono::duration<double>(seconds))) {
    if (bus.wait(20000))
      while (bus.receive(rx))
        if (const auto h = proto::decode<proto::Heartbeat>(rx); h && boards.count(h->src)) {
          last[h->src] = Clock::now();
          if (heard.insert(h->src).second && heard.size() == boards.size())
            std::printf("%8.3f watching: every board heard (%zu)\n", std::chrono::duration<double>(Clock::now() - t0).count(), heard.size());
          if (missing[h->src]) {
            missing[h->src] = false;
            std::printf("%8.3f board %d back\n", std::chrono::duration<double>(Clock::now() - t0).count(), h->src);
          }
        }
    for (int b : boards)
      if (!missing[b] && Clock::now() - last[b] > std::chrono::milliseconds(missing_ms)) {
        missing[b] = true;
        rc = kMissing;
        std::printf("%8.3f board %d MISSING (no heartbeat for %d ms) at %.3f\n", std::chrono::duration<double>(Clock::now() - t0).count(), b,
                    missing_ms, std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count());
      }
    std::fflush(stdout);
  }
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Finds the skinwbc sensor boards on a bus, gets and sets their parameters, and reports missing boards."};
  app.require_subcommand(1);
  Options o;
  app.add_option("--can", o.can, "SocketCAN interface")->capture_default_str();
  app.add_option("--timeout-ms", o.timeout_ms, "how long to wait for replies")->check(CLI::Range(1, 60000))->capture_default_str();
  auto* discover_cmd = app.add_subcommand("discover", "ping every board: type, address, firmware, serial");
  discover_cmd->add_option("--expect", o.expect, "addresses that must answer, e.g. 2,5 (exit 3 when one is missing)");
  auto* get = app.add_subcommand("get", "read a parameter: tx-mode | skin-board | skin-triangle T | ft-matrix R C | ft-tare CH | ft-full-scale AXIS");
  get->add_option("address", o.addr, "board address")->required()->check(CLI::Range(1, 14));
  get->add_option("param", o.param, "parameter")->required();
  get->add_option("args", o.values, "indices");
  auto* set = app.add_subcommand("set",
                                 "write a parameter: tx-mode MODE PERIOD_US | skin-board MASK TAXEL_MS AVG_100US | skin-triangle T SHIFT "
                                 "THRESHOLD GAIN | ft-matrix R C Q15 | ft-tare CH OFFSET | ft-full-scale AXIS FS | address NEW SERIAL");
  set->add_option("address", o.addr, "board address")->required()->check(CLI::Range(1, 14));
  set->add_option("param", o.param, "parameter")->required();
  set->add_option("values", o.values, "values")->required();
  auto* save = app.add_subcommand("save", "write the board's running config to its NV storage");
  save->add_option("address", o.addr, "board address")->required()->check(CLI::Range(1, 14));
  auto* watch = app.add_subcommand("watch", "follow heartbeats; report boards that go missing and come back");
  watch->add_option("--expect", o.expect, "addresses to watch, e.g. 2,5")->required();
  watch->add_option("--seconds", o.seconds, "stop after this long (0: until Ctrl-C)");
  watch->add_option("--missing-after-ms", o.missing_ms, "no heartbeat for this long means missing")->capture_default_str();
  if (const auto rc = skinwbc::cli::parse(app, argc, argv)) return *rc;
  try {
    io::CanBus bus(o.can);
    if (*discover_cmd) return discover(bus, o);
    if (*get) return get_parameter(bus, o);
    if (*set) return set_parameter(bus, o);
    if (*save) return request<proto::Ack>(bus, static_cast<std::uint8_t>(o.addr), proto::SaveConfig{}, std::max(o.timeout_ms, 1000));
    if (*watch) return watch_heartbeats(bus, o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-boards: %s\n", e.what());
    return 1;
  }
  return kUsage;
}
