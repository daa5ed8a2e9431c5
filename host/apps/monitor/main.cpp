// skinwbc-monitor: a DDS subscriber to every skinwbc topic. Prints a one-screen status (rates,
// loop statistics, F/T, skin, contacts, task errors) and can record each topic to CSV.
#include "skinwbc/cli.hpp"
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <thread>

#include "skinwbc/io/dds.hpp"

using namespace skinwbc;
namespace dds = skinwbc::io::dds;
using Clock = std::chrono::steady_clock;

namespace {
volatile std::sig_atomic_t g_stop = 0;

double stamp_s(const msg::Header& h) { return h.stamp.sec + h.stamp.nanosec * 1e-9; }

// Samples seen on one topic, and its rate over the last display period.
struct Counter {
  std::uint64_t total = 0, at_last = 0;
  double rate = 0;
  void tick(double dt) {
    rate = dt > 0 ? static_cast<double>(total - at_last) / dt : 0;
    at_last = total;
  }
};

// One CSV file per topic, opened on first use, with its header.
class Recorder {
 public:
  explicit Recorder(std::string dir) : dir_(std::move(dir)) {
    if (!dir_.empty()) std::filesystem::create_directories(dir_);
  }
  ~Recorder() {
    for (auto& [_, f] : files_) std::fclose(f);
  }
  bool on() const { return !dir_.empty(); }
  std::FILE* file(const std::string& topic, const std::string& header) {
    auto it = files_.find(topic);
    if (it != files_.end()) return it->second;
    const std::string path = dir_ + "/" + topic + ".csv";
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + path);
    std::fprintf(f, "%s\n", header.c_str());
    files_[topic] = f;
    return f;
  }

 private:
  std::string dir_;
  std::map<std::string, std::FILE*> files_;
};

std::string vec3(const msg::Vector3& v) {
  char b[96];
  std::snprintf(b, sizeof b, "[%7.2f %7.2f %7.2f]", v.x, v.y, v.z);
  return b;
}

// The latest of each topic for the screen, the samples counted, and each recorded to CSV.
struct Screen {
  explicit Screen(Recorder& r) : rec(r) {
    for (const char* t : {"joint_state", "torque_command", "ft", "skin", "contacts", "controller_status", "task_reference"}) n[t];
  }
  void on(const msg::JointState& s) {
    ++n["joint_state"].total;
    double qmax = 0;
    for (std::uint32_t i = 0; i < s.position._length; ++i) qmax = std::max(qmax, std::abs(s.position._buffer[i]));
    char b[128];
    std::snprintf(b, sizeof b, "%u joints, max |q| %.3f rad", s.position._length, qmax);
    joint_line = b;
    if (rec.on()) {
      std::string h = "t";
      for (const char* k : {"q_", "v_", "tau_"})
        for (std::uint32_t i = 0; i < s.name._length; ++i) h += std::string(",") + k + s.name._buffer[i];
      std::FILE* f = rec.file("joint_state", h);
      std::fprintf(f, "%.6f", stamp_s(s.header));
      for (const auto* seq : {&s.position, &s.velocity, &s.effort})
        for (std::uint32_t i = 0; i < seq->_length; ++i) std::fprintf(f, ",%.6g", seq->_buffer[i]);
      std::fprintf(f, "\n");
    }
  }
  void on(const msg::TorqueCommand& s) {
    ++n["torque_command"].total;
    double tmax = 0;
    for (std::uint32_t i = 0; i < s.effort._length; ++i) tmax = std::max(tmax, std::abs(s.effort._buffer[i]));
    char b[128];
    std::snprintf(b, sizeof b, "seq %u, max |tau| %.2f N m", s.seq, tmax);
    torque_line = b;
    if (rec.on()) {
      std::string h = "t,seq";
      for (std::uint32_t i = 0; i < s.name._length; ++i) h += std::string(",tau_") + s.name._buffer[i];
      std::FILE* f = rec.file("torque_command", h);
      std::fprintf(f, "%.6f,%u", stamp_s(s.header), s.seq);
      for (std::uint32_t i = 0; i < s.effort._length; ++i) std::fprintf(f, ",%.6g", s.effort._buffer[i]);
      std::fprintf(f, "\n");
    }
  }
  void on(const msg::FtWrench& w) {
    ++n["ft"].total;
    ft_line[w.sensor] = std::string(w.sensor) + ": f " + vec3(w.wrench.force) + " N  m " + vec3(w.wrench.torque) + " N m  seq " +
                        std::to_string(w.seq) + " lost " + std::to_string(w.lost) + (w.saturated ? "  SATURATED" : "");
    if (rec.on())
      std::fprintf(rec.file("ft", "t,sensor,board,fx,fy,fz,mx,my,mz,seq,lost,saturated,sync_cycle"),
                   "%.6f,%s,%u,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%u,%u,%u,%u\n", stamp_s(w.header), w.sensor, w.board, w.wrench.force.x, w.wrench.force.y,
                   w.wrench.force.z, w.wrench.torque.x, w.wrench.torque.y, w.wrench.torque.z, w.seq, w.lost, w.saturated, w.sync_cycle);
  }
  void on(const msg::SkinSample& s) {
    ++n["skin"].total;
    int mx = 0, active = 0;
    for (std::uint32_t t = 0; t < s.triangles._length; ++t)
      for (auto v : s.triangles._buffer[t].taxels) mx = std::max<int>(mx, v), active += v > 10;
    const std::string key = std::to_string(s.bus) + "/" + std::to_string(s.board);
    skin_line[key] = "board " + key + ": max taxel " + std::to_string(mx) + ", " + std::to_string(active) + " above 10";
    if (rec.on()) {
      std::string h = "t,bus,board";
      for (int k = 0; k < 192; ++k) h += ",taxel" + std::to_string(k);
      std::FILE* f = rec.file("skin", h);
      std::fprintf(f, "%.6f,%u,%u", stamp_s(s.header), s.bus, s.board);
      for (std::uint32_t t = 0; t < 16; ++t)
        for (int k = 0; k < 12; ++k) std::fprintf(f, ",%u", t < s.triangles._length ? s.triangles._buffer[t].taxels[k] : 0u);
      std::fprintf(f, "\n");
    }
  }
  void on(const msg::ContactList& l) {
    ++n["contacts"].total;
    contact_lines = std::to_string(l.contacts._length) + " contact(s)\n";
    for (std::uint32_t k = 0; k < l.contacts._length; ++k) {
      const auto& c = l.contacts._buffer[k];
      const double f = std::sqrt(c.wrench.force.x * c.wrench.force.x + c.wrench.force.y * c.wrench.force.y + c.wrench.force.z * c.wrench.force.z);
      char b[256];
      std::snprintf(b, sizeof b, "    %-12s cop %s m  |f| %6.2f N  pressure %5.1f  %u taxels\n", c.link, vec3(c.cop).c_str(), f, c.pressure,
                    c.taxel_ids._length);
      contact_lines += b;
      if (rec.on())
        std::fprintf(rec.file("contacts", "t,index,link,cop_x,cop_y,cop_z,n_x,n_y,n_z,fx,fy,fz,mx,my,mz,pressure,type,taxels"),
                     "%.6f,%u,%s,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%u,%u\n", stamp_s(l.header), k, c.link, c.cop.x,
                     c.cop.y, c.cop.z, c.normal.x, c.normal.y, c.normal.z, c.wrench.force.x, c.wrench.force.y, c.wrench.force.z, c.wrench.torque.x,
                     c.wrench.torque.y, c.wrench.torque.z, c.pressure, c.type, c.taxel_ids._length);
    }
  }
  void on(const msg::ControllerStatus& s) {
    ++n["controller_status"].total;
    cycles = std::max<unsigned long long>(cycles, s.cycles);
    char b[640], head[160], wake[128] = "";
    // Periodic: the wake-up and the period's overruns. Lock step has no period: its read is the
    // wait for the boards' answers to the SYNC, and only the compute is the controller's.
    if (s.timing == 0) {
      std::snprintf(head, sizeof head, "overruns %u  missed %u", s.overruns, s.missed_cycles);
      std::snprintf(wake, sizeof wake, "    wake-up  us  min %8.1f  median %8.1f  p99 %8.1f  max %8.1f\n", s.wake_latency_us[0], s.wake_latency_us[1],
                    s.wake_latency_us[2], s.wake_latency_us[3]);
    } else {
      std::snprintf(head, sizeof head, "lock step (%s)", s.timing == 1 ? "the SYNC master" : "following the SYNC master");
    }
    std::snprintf(b, sizeof b,
                  "controller %s  cycles %llu  %s  stale mask 0x%x  limited %llu  QP fallbacks %llu\n%s"
                  "    %s us  min %8.1f  median %8.1f  p99 %8.1f  max %8.1f\n"
                  "    compute  us  min %8.1f  median %8.1f  p99 %8.1f  max %8.1f\n"
                  "    references accepted %u rejected %u  last: %s\n",
                  s.mode == 1   ? "normal"
                  : s.mode == 2 ? "SAFE"
                                : "idle",
                  static_cast<unsigned long long>(s.cycles), head, s.stale_mask, static_cast<unsigned long long>(s.limited),
                  static_cast<unsigned long long>(s.qp_fallbacks_infeasible + s.qp_fallbacks_too_large), wake,
                  s.timing == 0 ? "read    " : "boards  ", s.read_us[0], s.read_us[1], s.read_us[2], s.read_us[3], s.compute_us[0], s.compute_us[1],
                  s.compute_us[2], s.compute_us[3], s.accepted_references, s.rejected_references, s.message[0] ? s.message : "-");
    status_lines = b;
    for (std::uint32_t k = 0; k < s.tasks._length; ++k) {
      const auto& t = s.tasks._buffer[k];
      std::snprintf(b, sizeof b, "    task %-12s %s  error %.4f\n", t.name, t.enabled ? "on " : "off", t.error);
      status_lines += b;
    }
    if (rec.on())
      std::fprintf(rec.file("controller_status",
                            "t,mode,cycles,overruns,missed,stale_mask,wake_median_us,wake_p99_us,read_median_us,compute_median_us,compute_p99_us,"
                            "accepted,rejected,message"),
                   "%.6f,%u,%llu,%u,%u,%u,%.3f,%.3f,%.3f,%.3f,%.3f,%u,%u,\"%s\"\n", stamp_s(s.header), s.mode,
                   static_cast<unsigned long long>(s.cycles), s.overruns, s.missed_cycles, s.stale_mask, s.wake_latency_us[1], s.wake_latency_us[2],
                   s.read_us[1], s.compute_us[1], s.compute_us[2], s.accepted_references, s.rejected_references, s.message);
  }
  void on(const msg::TaskReference& r) {
    ++n["task_reference"].total;
    ref_line = std::string(r.task) + " action " + std::to_string(r.action);
  }

  // One screen: the rates over the last `dt` seconds, then the latest of each topic.
  std::string draw(double dt, double t, int domain, const std::string& csv, bool tty) {
    for (auto& [_, c] : n) c.tick(dt);
    std::string out = tty ? "\033[H\033[2J" : "";
    char b[160];
    std::snprintf(b, sizeof b, "skinwbc-monitor  t=%.1f s  domain %d%s\n", t, domain, rec.on() ? ("  recording to " + csv).c_str() : "");
    out += b;
    out += "  rates (Hz):";
    for (const auto& [t, c] : n) {
      std::snprintf(b, sizeof b, " %s %.0f", t.c_str(), c.rate);
      out += b;
    }
    out += "\n  " + (status_lines.empty() ? std::string("no controller status yet\n") : status_lines);
    out += "  joints: " + (joint_line.empty() ? "-" : joint_line) + "   torques: " + (torque_line.empty() ? "-" : torque_line) + "\n";
    for (const auto& [_, l] : ft_line) out += "  F/T " + l + "\n";
    for (const auto& [_, l] : skin_line) out += "  skin " + l + "\n";
    out += "  contacts: " + (contact_lines.empty() ? std::string("-\n") : contact_lines);
    if (!ref_line.empty()) out += "  last reference seen: " + ref_line + "\n";
    return out;
  }

  Recorder& rec;
  std::map<std::string, Counter> n;
  std::map<std::string, std::string> ft_line, skin_line;
  std::string contact_lines, status_lines, joint_line, torque_line, ref_line;
  unsigned long long cycles = 0;  // the controller's, from its latest status
};

struct Options {
  int domain = 0;
  double seconds = 0, interval = 0.5;
  std::string csv;
  bool expect_all = false, plain = false;
  unsigned long long until_cycles = 0;
};

int run(const Options& o) {
  Recorder rec(o.csv);
  dds::Participant p(static_cast<dds_domainid_t>(o.domain));
  // Streams are published best-effort (a reliable reader would not match them); the status reliable.
  dds::Reader<msg::SkinSample> skin(p, dds::Qos::best_effort(64));
  dds::Reader<msg::FtWrench> ft(p, dds::Qos::best_effort(64));
  dds::Reader<msg::JointState> joints(p, dds::Qos::best_effort(64));
  dds::Reader<msg::TorqueCommand> torques(p, dds::Qos::best_effort(64));
  dds::Reader<msg::ContactList> contacts(p, dds::Qos::best_effort(64));
  dds::Reader<msg::ControllerStatus> status(p, dds::Qos::reliable(16));
  dds::Reader<msg::TaskReference> refs(p, dds::Qos::reliable(16));
  Screen sc(rec);
  const auto on = [&sc](const auto& m) { sc.on(m); };
  const bool tty = isatty(1) && !o.plain;
  const auto t0 = Clock::now();
  auto last_draw = t0;
  while (!g_stop && (o.seconds <= 0 || Clock::now() - t0 < std::chrono::duration<double>(o.seconds)) &&
         (o.until_cycles == 0 || sc.cycles < o.until_cycles)) {
    joints.take_each(on, 64);
    torques.take_each(on, 64);
    ft.take_each(on, 64);
    skin.take_each(on, 64);
    contacts.take_each(on, 64);
    status.take_each(on, 16);
    refs.take_each(on, 16);
    const auto now = Clock::now();
    const double dt = std::chrono::duration<double>(now - last_draw).count();
    if (dt >= o.interval) {
      last_draw = now;
      std::fputs(sc.draw(dt, std::chrono::duration<double>(now - t0).count(), o.domain, o.csv, tty).c_str(), stdout);
      std::fflush(stdout);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::printf("skinwbc-monitor: samples:");
  bool all = true;
  for (const auto& [t, c] : sc.n) {
    std::printf(" %s %llu", t.c_str(), static_cast<unsigned long long>(c.total));
    if (t != "task_reference") all = all && c.total > 0;
  }
  std::printf("\n");
  if (o.expect_all && !all) {
    std::printf("skinwbc-monitor: not every topic was seen\n");
    return 1;
  }
  if (o.until_cycles > 0 && sc.cycles < o.until_cycles && !g_stop) {
    std::printf("skinwbc-monitor: the controller reached %llu cycles of the %llu asked for in %.1f s\n", sc.cycles, o.until_cycles, o.seconds);
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Subscribe to every skinwbc DDS topic: a live one-screen status, and CSV recording."};
  Options o;
  app.add_option("--domain", o.domain, "DDS domain")->check(CLI::Range(0, 232))->capture_default_str();
  app.add_option("--seconds", o.seconds, "stop after this long (0: until Ctrl-C)")->check(skinwbc::cli::non_negative);
  app.add_option("--interval", o.interval, "seconds between screen updates")->check(CLI::Range(0.05, 60.0))->capture_default_str();
  app.add_option("--csv", o.csv, "record every topic to DIR/TOPIC.csv");
  app.add_flag("--plain", o.plain, "print each update below the last (no screen clearing; the default when not a terminal)");
  app.add_option("--until-cycles", o.until_cycles,
                 "stop once the controller reports this many cycles (lock step: board time); with --seconds as the bound, "
                 "exit 1 if it is not reached");
  app.add_flag("--expect-all", o.expect_all, "exit 1 unless every published topic was seen (for tests)");
  if (const auto rc = skinwbc::cli::parse(app, argc, argv)) return *rc;
  skinwbc::cli::stop_on_signals(g_stop);
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skinwbc-monitor: %s\n", e.what());
    return 1;
  }
}
