#include "skinwbc/rt/config.hpp"

#include "config_sections.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <set>
#include <cstring>
#include <sstream>

namespace skinwbc::rt {

namespace {
namespace fs = std::filesystem;
using namespace config_detail;
}  // namespace

const TaskConfig* ControllerConfig::task(const std::string& name) const {
  for (const auto& t : tasks)
    if (t.name == name) return &t;
  return nullptr;
}

namespace {
ControllerConfig parse(const std::string& yaml, const std::string& origin, const std::string& base_dir, bool check_files);
}

ControllerConfig parse_config(const std::string& yaml, const std::string& origin, const std::string& base_dir, bool check_files) {
  try {
    return parse(yaml, origin, base_dir, check_files);
  } catch (const YAML::Exception& e) {  // anything yaml-cpp refuses below the checks (odd keys, depth)
    throw ConfigError(origin + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

namespace {
// robot: and rt:.
void parse_robot_rt(const Parser& p, const YAML::Node& root, ControllerConfig& c) {
  const YAML::Node robot = root["robot"];
  p.keys(robot, "robot", {"urdf", "floating_base"}, {"urdf"});
  c.urdf = p.file(robot["urdf"], "robot.urdf");
  if (robot["floating_base"]) c.floating_base = p.boolean(robot["floating_base"], "robot.floating_base");

  if (const YAML::Node rt = root["rt"]) {
    p.keys(rt, "rt", {"rate_hz", "priority", "cpu", "lock_memory", "mode", "sync_timeout_ms"});
    if (rt["rate_hz"]) c.rt.rate_hz = p.number(rt["rate_hz"], "rt.rate_hz", 1, 10000);
    if (rt["priority"]) c.rt.priority = p.integer(rt["priority"], "rt.priority", 0, 99);
    if (rt["cpu"]) c.rt.cpu = p.integer(rt["cpu"], "rt.cpu", -1, 1023);
    if (rt["lock_memory"]) c.rt.lock_memory = p.boolean(rt["lock_memory"], "rt.lock_memory");
    if (rt["sync_timeout_ms"]) c.rt.sync_timeout_ms = p.number(rt["sync_timeout_ms"], "rt.sync_timeout_ms", 0.1, 10000);
    if (rt["mode"])
      c.rt.mode =
          p.choice<LoopMode>(rt["mode"], "rt.mode", {{"periodic", LoopMode::periodic}, {"sync", LoopMode::sync}, {"follow", LoopMode::follow}});
  }
}

// buses: each with its boards, an address once a bus.
void parse_buses(const Parser& p, const YAML::Node& root, ControllerConfig& c) {
  const YAML::Node buses = root["buses"];
  if (!buses.IsSequence() || buses.size() == 0) p.fail(buses, "buses", "expected a list of at least one bus");
  for (std::size_t i = 0; i < buses.size(); ++i) {
    const YAML::Node b = buses[i];
    const std::string w = at("buses", i);
    p.keys(b, w, {"interface", "fd", "boards"}, {"interface", "boards"});
    BusConfig bc;
    bc.interface = p.nonempty_text(b["interface"], w + ".interface");
    if (bc.interface.size() > 15) p.fail(b["interface"], w + ".interface", "longer than an interface name can be (15)");
    for (const auto& o : c.buses)
      if (o.interface == bc.interface) p.fail(b["interface"], w + ".interface", "'" + bc.interface + "' listed twice");
    if (b["fd"]) bc.fd = p.boolean(b["fd"], w + ".fd");
    const YAML::Node boards = b["boards"];
    if (!boards.IsSequence()) p.fail(boards, w + ".boards", "expected a list");
    std::set<int> seen;
    for (std::size_t k = 0; k < boards.size(); ++k) {
      const std::string wk = at(w + ".boards", k);
      p.keys(boards[k], wk, {"address", "type"}, {"address", "type"});
      BoardConfig bd;
      bd.address = static_cast<std::uint8_t>(p.integer(boards[k]["address"], wk + ".address", 1, 14));
      bd.kind = p.choice<proto::BoardType>(boards[k]["type"], wk + ".type",
                                           {{"skin", proto::BoardType::skin}, {"ft", proto::BoardType::ft}, {"motor", proto::BoardType::motor}});
      if (!seen.insert(bd.address).second) p.fail(boards[k]["address"], wk + ".address", "two boards at address " + std::to_string(bd.address));
      bc.boards.push_back(bd);
    }
    c.buses.push_back(bc);
  }
}

// A sensor's board: on its bus, at its address, of its kind.
void check_board(const Parser& p, const ControllerConfig& c, const YAML::Node& n, const std::string& key, const std::string& bus, int address,
                 proto::BoardType kind) {
  for (const auto& b : c.buses)
    if (b.interface == bus) {
      for (const auto& bd : b.boards)
        if (bd.address == address) {
          if (bd.kind != kind) p.fail(n, key, "board " + std::to_string(address) + " on " + bus + " is not of this type");
          return;
        }
      p.fail(n, key, "no board " + std::to_string(address) + " on bus " + bus);
    }
  p.fail(n, key, "no bus '" + bus + "'");
}

// ft_sensors: and skin:, each on a board of its kind.
void parse_sensors(const Parser& p, const YAML::Node& root, ControllerConfig& c) {
  if (const YAML::Node fts = root["ft_sensors"]) {
    if (!fts.IsSequence()) p.fail(fts, "ft_sensors", "expected a list");
    for (std::size_t i = 0; i < fts.size(); ++i) {
      const std::string w = at("ft_sensors", i);
      p.keys(fts[i], w, {"name", "frame", "sensor", "bus", "address", "full_scale"}, {"bus", "address"});
      FtSensorConfig f;
      // The frame, or the URDF's sensor (its name or its joint's; the frame from the model).
      if (!fts[i]["frame"] == !fts[i]["sensor"]) p.fail(fts[i], w, "give the frame or the URDF's sensor, one of the two");
      if (fts[i]["sensor"]) f.sensor = f.name = p.nonempty_text(fts[i]["sensor"], w + ".sensor");
      else f.frame = p.nonempty_text(fts[i]["frame"], w + ".frame");
      if (!fts[i]["name"] && f.sensor.empty()) p.fail(fts[i], w + ".name", "missing (with a frame; a sensor gives its own)");
      if (fts[i]["name"]) f.name = p.nonempty_text(fts[i]["name"], w + ".name");
      for (const auto& o : c.ft_sensors)
        if (o.name == f.name) p.fail(fts[i], w + ".name", "a second F/T sensor named '" + f.name + "'");
      f.bus = p.nonempty_text(fts[i]["bus"], w + ".bus");
      f.address = static_cast<std::uint8_t>(p.integer(fts[i]["address"], w + ".address", 1, 14));
      check_board(p, c, fts[i]["address"], w + ".address", f.bus, f.address, proto::BoardType::ft);
      if (const YAML::Node fs = fts[i]["full_scale"]) {
        if (!fs.IsSequence() || fs.size() != 6) p.fail(fs, w + ".full_scale", "expected 6 numbers: Fx Fy Fz (N) Tx Ty Tz (N m)");
        for (std::size_t k = 0; k < 6; ++k) f.full_scale[k] = p.number(fs[k], at(w + ".full_scale", k), 0.1, 6553.5);
      }
      c.ft_sensors.push_back(f);
    }
  }
  if (const YAML::Node skin = root["skin"]) {
    if (!skin.IsSequence()) p.fail(skin, "skin", "expected a list");
    for (std::size_t i = 0; i < skin.size(); ++i) {
      const std::string w = at("skin", i);
      p.keys(skin[i], w, {"name", "frame", "taxels", "bus", "addresses", "layout", "threshold", "cluster_radius"},
             {"name", "frame", "taxels", "bus"});
      SkinPatchConfig s;
      s.name = p.nonempty_text(skin[i]["name"], w + ".name");
      s.frame = p.nonempty_text(skin[i]["frame"], w + ".frame");
      s.taxels = p.file(skin[i]["taxels"], w + ".taxels");
      s.bus = p.nonempty_text(skin[i]["bus"], w + ".bus");
      // The boards: listed, or skinGui's layout's (its cardid, bound to the model's config later).
      if (!skin[i]["addresses"] == !skin[i]["layout"]) p.fail(skin[i], w, "give the addresses or skinGui's layout (.ini), one of the two");
      if (skin[i]["layout"]) s.layout = p.file(skin[i]["layout"], w + ".layout");
      const YAML::Node a = skin[i]["addresses"];
      if (a && (!a.IsSequence() || a.size() == 0)) p.fail(a, w + ".addresses", "expected a list of board addresses");
      for (std::size_t k = 0; a && k < a.size(); ++k) {
        const int addr = p.integer(a[k], at(w + ".addresses", k), 1, 14);
        check_board(p, c, a[k], at(w + ".addresses", k), s.bus, addr, proto::BoardType::skin);
        s.addresses.push_back(static_cast<std::uint8_t>(addr));
      }
      if (skin[i]["threshold"]) s.threshold = p.integer(skin[i]["threshold"], w + ".threshold", 1, 255);
      if (skin[i]["cluster_radius"]) s.cluster_radius = p.number(skin[i]["cluster_radius"], w + ".cluster_radius", 1e-3, 0.2);
      c.skin.push_back(s);
    }
  }
}

// dds: and safety:.
void parse_dds_safety(const Parser& p, const YAML::Node& root, ControllerConfig& c) {
  if (const YAML::Node n = root["dds"]) {
    p.keys(n, "dds", {"enabled", "domain", "rate_hz"});
    if (n["enabled"]) c.dds.enabled = p.boolean(n["enabled"], "dds.enabled");
    if (n["domain"]) c.dds.domain = p.integer(n["domain"], "dds.domain", 0, 232);
    if (n["rate_hz"]) c.dds.rate_hz = p.number(n["rate_hz"], "dds.rate_hz", 1, 1000);
  }
  if (const YAML::Node s = root["safety"]) {
    p.keys(s, "safety", {"stale_ft_ms", "stale_board_ms", "safe_mode", "damping", "torque_limit", "torque_rate_limit", "motor_watchdog_ms"});
    if (s["stale_ft_ms"]) c.safety.stale_ft_ms = p.number(s["stale_ft_ms"], "safety.stale_ft_ms", 0.1, 1000);
    if (s["stale_board_ms"]) c.safety.stale_board_ms = p.number(s["stale_board_ms"], "safety.stale_board_ms", 0.1, 10000);
    if (s["safe_mode"]) {
      c.safety.safe_mode =
          p.choice<SafeMode>(s["safe_mode"], "safety.safe_mode",
                             {{"gravity_damping", SafeMode::gravity_damping}, {"zero_torque", SafeMode::zero_torque}, {"stand", SafeMode::stand}});
      if (c.safety.safe_mode == SafeMode::stand && !c.floating_base)
        p.fail(s["safe_mode"], "safety.safe_mode", "stand needs robot.floating_base: true");
    }
    if (s["damping"]) c.safety.damping = p.number(s["damping"], "safety.damping", 0, 1e3);
    if (s["torque_limit"]) c.safety.torque_limit = p.number(s["torque_limit"], "safety.torque_limit", 0.01, 1e4);
    if (s["torque_rate_limit"]) c.safety.torque_rate_limit = p.number(s["torque_rate_limit"], "safety.torque_rate_limit", 0.01, 1e7);
    if (s["motor_watchdog_ms"]) c.safety.motor_watchdog_ms = p.number(s["motor_watchdog_ms"], "safety.motor_watchdog_ms", 1, 10000);
  }
}

void check_watchdog(const Parser& p, const YAML::Node& root, const ControllerConfig& c) {
  // The motor boards zero their torques when commands stop for motor_watchdog_ms: a cycle that may
  // wait longer (a lock step's SYNC timeout, or a period) would trip them in normal running.
  const YAML::Node at = root["safety"] && root["safety"]["motor_watchdog_ms"] ? root["safety"]["motor_watchdog_ms"] : root;
  const double cycle_ms = c.rt.mode == LoopMode::periodic ? 1000.0 / c.rt.rate_hz : c.rt.sync_timeout_ms;
  if (cycle_ms >= c.safety.motor_watchdog_ms) {
    char why[256];
    std::snprintf(
        why, sizeof why, "%g ms: the motor boards would zero their torques while a cycle %s %g ms); give the boards' watchdog, longer than that",
        c.safety.motor_watchdog_ms, c.rt.mode == LoopMode::periodic ? "runs (the period," : "waits for their answers (rt.sync_timeout_ms,", cycle_ms);
    p.fail(at, "safety.motor_watchdog_ms", why);
  }
}

ControllerConfig parse(const std::string& yaml, const std::string& origin, const std::string& base_dir, bool check_files) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ConfigError(origin + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  const Parser p(origin, base_dir, check_files);
  ControllerConfig c;
  c.path = origin;
  if (!root || root.IsNull()) throw ConfigError(origin + ": empty configuration");
  p.keys(root, "", {"robot", "rt", "buses", "ft_sensors", "skin", "control", "safety", "dds"}, {"robot", "buses"});
  // The sections in order: each may check against those before it.
  using Section = void (*)(const Parser&, const YAML::Node&, ControllerConfig&);
  for (Section read : {parse_robot_rt, parse_buses, parse_sensors, parse_control, parse_floating, parse_script, parse_dds_safety}) read(p, root, c);
  check_watchdog(p, root, c);
  return c;
}
}  // namespace

ControllerConfig load_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the configuration");
  std::stringstream s;
  s << in.rdbuf();
  return parse_config(s.str(), path, fs::path(path).parent_path().empty() ? "." : fs::path(path).parent_path().string());
}

}  // namespace skinwbc::rt
