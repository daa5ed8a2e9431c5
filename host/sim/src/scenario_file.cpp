#include "skinwbc/sim/scenario_file.hpp"

#include "skinwbc/rt/yaml_reader.hpp"
#include "skinwbc/sim/experiment_registry.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace skinwbc::sim {
namespace {

// Setting values that each key may take (anything else is an error).
const std::map<std::string, std::set<std::string>>& setting_values() {
  static const std::map<std::string, std::set<std::string>> v = {{"law", {"feedforward", "parallel"}},
                                                                 {"skin", {"true", "false"}},
                                                                 {"scene", {"forearm-rope", "forearm-bar", "forearm-tripod"}},
                                                                 {"qp", {"true", "false"}},
                                                                 {"solver", {"tsid", "uf", "wbcf"}},
                                                                 {"axis", {"x", "y"}},
                                                                 {"swing_m", {}},
                                                                 {"pokes_per_minute", {}},
                                                                 {"rest_samples", {}}};  // empty: a positive number
  return v;
}

// The project's YAML reader (FILE:LINE: key: why), and a board's CAN address.
class Reader : public rt::YamlReader<ScenarioError> {
 public:
  using rt::YamlReader<ScenarioError>::YamlReader;
  int can_address(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (v < 1 || v > 15 || v != std::floor(v)) fail(n, key, "a CAN board address is 1..15");
    return static_cast<int>(v);
  }
};

std::string joined(const std::set<std::string>& s) {
  std::string out;
  for (const auto& k : s) out += (out.empty() ? "" : ", ") + k;
  return out.empty() ? "none" : out;
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

std::string resolve(const std::string& file, const std::string& base_dir) {
  namespace fs = std::filesystem;
  const fs::path p(file);
  return (p.is_absolute() ? p : fs::path(base_dir) / p).lexically_normal().string();
}

}  // namespace

std::string ScenarioRun::setting(const std::string& key, const std::string& fallback) const {
  const auto it = settings.find(key);
  return it == settings.end() ? fallback : it->second;
}
double Scenario::reference(const std::string& key, double fallback) const {
  const auto it = references.find(key);
  return it == references.end() ? fallback : it->second;
}
double Scenario::option(const std::string& key, double fallback) const {
  const auto it = options.find(key);
  return it == options.end() ? fallback : it->second;
}
const ScenarioHilRun& Scenario::hil_run(const std::string& run) const {
  std::string known;
  for (const auto& r : hil_runs) {
    if (r.name == run) return r;
    known += (known.empty() ? "" : ", ") + r.name;
  }
  throw ScenarioError(path + ": no hil run '" + run + "' (" + (known.empty() ? "the file has no hil section" : "it has " + known) + ")");
}

Scenario load_scenario(const std::string& path) {
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f) throw ScenarioError(path + ": cannot read");
  const auto size = f.tellg();
  if (size < 0 || size > kMaxScenarioBytes)
    throw ScenarioError(path + ": " + std::to_string(static_cast<long long>(size)) + " bytes: not a scenario file");
  f.seekg(0);
  std::string text(static_cast<std::size_t>(size), '\0');
  if (!f.read(text.data(), size)) throw ScenarioError(path + ": cannot read");
  return parse_scenario(text, path);
}

namespace {

// The scenario's name, experiment, plant, robot and duration; its experiment's entry.
const Experiment& read_header(const Reader& rd, const YAML::Node& root, Scenario& s) {
  s.name = rd.text(root["name"], "name");
  s.experiment = rd.text(root["experiment"], "experiment");
  const Experiment* e = find_experiment(s.experiment);
  if (!e) {
    std::string known;
    for (const auto& x : experiments()) known += (known.empty() ? "" : ", ") + std::string(x.name);
    rd.fail(root["experiment"], "experiment", "'" + s.experiment + "' is not one of " + known);
  }
  for (const auto& [key, text] : {std::pair{"section", &s.section}, {"summary", &s.summary}, {"thesis", &s.thesis}, {"plant", &s.plant}})
    if (root[key]) *text = rd.text(root[key], key);
  if (!e->plants.count(s.plant)) rd.fail(root["plant"], "plant", s.experiment + " runs on " + joined(e->plants) + ", not " + s.plant);
  s.robot = rd.text(root["robot"], "robot");
  if (root["floating"]) s.floating = rd.boolean(root["floating"], "floating");
  s.results = root["results"] ? rd.text(root["results"], "results") : "scenario-" + s.name;
  if (root["duration_s"]) {
    s.duration_s = rd.number(root["duration_s"], "duration_s");
    if (s.duration_s < 0 || s.duration_s > 600) rd.fail(root["duration_s"], "duration_s", "must be in [0, 600] s");
  }
  return *e;
}

// skin (calibrate-skin, forearm-force): the patch as files, in place of the generated forearm.
void read_skin(const Reader& rd, const YAML::Node& skin, const std::string& dir, Scenario& s) {
  const bool forearm = s.experiment == "forearm-force";
  if (s.experiment != "calibrate-skin" && !forearm) rd.fail(skin, "skin", "only calibrate-skin and forearm-force take a skin patch");
  if (forearm) rd.keys(skin, "skin", {"taxels", "frame", "joints", "hand", "posture"});
  else rd.keys(skin, "skin", {"taxels", "cover", "frame", "sensor", "joints", "signs"});
  if (!skin["taxels"]) rd.fail(skin, "skin.taxels", "missing");
  for (const char* k : {"taxels", "cover"})
    if (skin[k]) {
      std::string& f = std::string(k) == "taxels" ? s.skin_taxels : s.skin_cover;
      f = resolve(rd.text(skin[k], std::string("skin.") + k), dir);
      if (!std::filesystem::is_regular_file(f)) rd.fail(skin[k], std::string("skin.") + k, f + ": no such file");
    }
  if (skin["frame"]) s.skin_frame = rd.text(skin["frame"], "skin.frame");
  if (skin["sensor"]) s.skin_sensor = rd.nonempty_text(skin["sensor"], "skin.sensor");
  if (forearm) {  // §4.3.2's arm: the force-controlled joints, the end-effector, the posture held
    for (const char* k : {"frame", "joints", "hand", "posture"})
      if (!skin[k]) rd.fail(skin, std::string("skin.") + k, "missing (a patch other than the generated forearm names its arm)");
    const YAML::Node j = skin["joints"], p = skin["posture"];
    if (!j.IsSequence() || j.size() == 0) rd.fail(j, "skin.joints", "a list of the force-controlled joints");
    for (std::size_t i = 0; i < j.size(); ++i) s.skin_joints.push_back(rd.nonempty_text(j[i], "skin.joints[" + std::to_string(i) + "]"));
    s.skin_hand = rd.nonempty_text(skin["hand"], "skin.hand");
    if (!p.IsMap() || p.size() == 0) rd.fail(p, "skin.posture", "a map of joint: angle (rad)");
    for (const auto& kv : p) {
      const std::string name = kv.first.as<std::string>();
      s.skin_posture.emplace_back(name, rd.number(kv.second, "skin.posture." + name));
    }
    return;
  }
  // Table 2.1's j0-j3 on this robot: four joints, and four signs of 1 or -1.
  for (const char* k : {"joints", "signs"}) {
    const YAML::Node n = skin[k];
    if (!n) continue;
    const std::string key = std::string("skin.") + k;
    if (!n.IsSequence() || n.size() != 4) rd.fail(n, key, "a list of four (Table 2.1's j0-j3: shoulder pitch, roll, yaw, elbow)");
    for (std::size_t i = 0; i < 4; ++i) {
      const std::string ki = key + "[" + std::to_string(i) + "]";
      if (std::string(k) == "joints") {
        s.skin_joints.push_back(rd.nonempty_text(n[i], ki));
      } else {
        const double v = rd.number(n[i], ki);
        if (v != 1 && v != -1) rd.fail(n[i], ki, "1 or -1");
        s.skin_signs.push_back(v);
      }
    }
  }
}

// runs: each named once, its settings among the experiment's, with their values.
void read_runs(const Reader& rd, const YAML::Node& runs, const Experiment& e, Scenario& s) {
  if (!runs.IsSequence() || runs.size() == 0) rd.fail(runs, "runs", "expected a list of runs");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string where = "runs[" + std::to_string(i) + "]";
    std::set<std::string> known = e.settings;
    known.insert("name");
    rd.keys(runs[i], where, known);
    ScenarioRun r;
    if (!runs[i]["name"]) rd.fail(runs[i], where + ".name", "missing");
    r.name = rd.text(runs[i]["name"], where + ".name");
    for (const auto& kv : runs[i]) {
      const std::string k = kv.first.as<std::string>();
      if (k == "name") continue;
      const std::string v = rd.text(kv.second, where + "." + k);
      const auto& allowed = setting_values().at(k);
      if (allowed.empty() && !(rd.number(kv.second, where + "." + k) > 0)) rd.fail(kv.second, where + "." + k, "must be > 0");
      if (!allowed.empty() && !allowed.count(v)) rd.fail(kv.second, where + "." + k, "'" + v + "' is not one of " + joined(allowed));
      r.settings[k] = v;
    }
    if (std::any_of(s.runs.begin(), s.runs.end(), [&](const ScenarioRun& o) { return o.name == r.name; }))
      rd.fail(runs[i]["name"], where + ".name", "run '" + r.name + "' twice");
    s.runs.push_back(r);
  }
}

// A metric list: RUN.METRIC keys of `run_names` (direct's or hil's), each asserting something.
std::vector<ScenarioMetric> read_metrics(const Reader& rd, const YAML::Node& list, const std::string& where0,
                                         const std::vector<std::string>& run_names) {
  auto check_key = [&](const YAML::Node& n, const std::string& where, const std::string& key) {
    const auto dot = key.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == key.size()) rd.fail(n, where, "'" + key + "': expected RUN.METRIC");
    if (std::find(run_names.begin(), run_names.end(), key.substr(0, dot)) == run_names.end())
      rd.fail(n, where, "'" + key + "': no run named " + key.substr(0, dot));
  };
  if (!list.IsSequence() || list.size() == 0) rd.fail(list, where0, "expected a list of metrics");
  std::vector<ScenarioMetric> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string where = where0 + "[" + std::to_string(i) + "]";
    const YAML::Node m = list[i];
    rd.keys(m, where, {"key", "thesis", "max", "min", "below", "label"});
    ScenarioMetric sm;
    if (!m["key"]) rd.fail(m, where + ".key", "missing");
    sm.key = rd.text(m["key"], where + ".key");
    check_key(m["key"], where + ".key", sm.key);
    if (m["label"]) sm.label = rd.text(m["label"], where + ".label");
    if (m["thesis"]) sm.thesis = rd.number(m["thesis"], where + ".thesis");
    if (m["max"]) sm.max = rd.number(m["max"], where + ".max");
    if (m["min"]) sm.min = rd.number(m["min"], where + ".min");
    if (m["below"]) {
      sm.below = rd.text(m["below"], where + ".below");
      check_key(m["below"], where + ".below", sm.below);
    }
    if (std::isnan(sm.max) && std::isnan(sm.min) && sm.below.empty()) rd.fail(m, where, "asserts nothing: give max, min or below");
    if (!std::isnan(sm.max) && !std::isnan(sm.min) && sm.min > sm.max) rd.fail(m, where, "min above max");
    out.push_back(sm);
  }
  return out;
}

// A HIL run's posix board.
ScenarioBoard read_board(const Reader& rd, const YAML::Node& n, const std::string& bw) {
  rd.keys(n, bw, {"kind", "address", "serial", "triangles"});
  ScenarioBoard sb;
  const std::string kind = rd.text(n["kind"], bw + ".kind");
  if (kind != "skin" && kind != "ft") rd.fail(n["kind"], bw + ".kind", "'" + kind + "' is not skin or ft");
  sb.kind = kind == "skin" ? proto::BoardType::skin : proto::BoardType::ft;
  sb.address = rd.can_address(n["address"], bw + ".address");
  sb.serial = n["serial"] ? static_cast<int>(rd.number(n["serial"], bw + ".serial")) : 100 * sb.address;
  if (n["triangles"]) {
    if (sb.kind != proto::BoardType::skin) rd.fail(n["triangles"], bw + ".triangles", "only a skin board has triangles");
    const std::string t = rd.text(n["triangles"], bw + ".triangles");
    std::size_t used = 0;
    unsigned long v = 0;
    try {
      v = std::stoul(t, &used, 0);  // 0x007F or 127
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != t.size() || v < 1 || v > 0xFFFF)
      rd.fail(n["triangles"], bw + ".triangles", "'" + t + "' is not a mask of 1..16 modules (0x0001..0xFFFF)");
    sb.triangles = static_cast<unsigned>(v);
  }
  return sb;
}

// hil: the motors, the runs over vcan (their boards, controller, script) and their metrics.
void read_hil(const Reader& rd, const YAML::Node& hil, const std::string& dir, Scenario& s) {
  rd.keys(hil, "hil", {"metrics", "motors", "runs"});
  if (const YAML::Node mo = hil["motors"]) {
    rd.keys(mo, "hil.motors", {"addresses", "watchdog_ms"});
    if (const YAML::Node a = mo["addresses"]) {
      if (!a.IsSequence() || a.size() == 0) rd.fail(a, "hil.motors.addresses", "expected a list of CAN addresses");
      s.hil_motor_addresses.clear();
      for (std::size_t j = 0; j < a.size(); ++j) {
        s.hil_motor_addresses.push_back(rd.can_address(a[j], "hil.motors.addresses[" + std::to_string(j) + "]"));
      }
    }
    if (const YAML::Node w = mo["watchdog_ms"]) {
      s.hil_motor_watchdog_ms = rd.number(w, "hil.motors.watchdog_ms");
      if (s.hil_motor_watchdog_ms <= 0) rd.fail(w, "hil.motors.watchdog_ms", "must be > 0");
    }
  }
  const YAML::Node hr = hil["runs"];
  if (!hr || !hr.IsSequence() || hr.size() == 0) rd.fail(hil, "hil.runs", "expected a list of runs");
  for (std::size_t i = 0; i < hr.size(); ++i) {
    const std::string where = "hil.runs[" + std::to_string(i) + "]";
    rd.keys(hr[i], where, {"name", "plant", "boards", "controller", "controller_args", "script", "timeout_s"});
    ScenarioHilRun r;
    for (const char* k : {"name", "script"})
      if (!hr[i][k]) rd.fail(hr[i], where + "." + k, "missing");
    r.name = rd.text(hr[i]["name"], where + ".name");
    r.script = rd.text(hr[i]["script"], where + ".script");
    if (hr[i]["plant"]) r.plant_args = rd.text(hr[i]["plant"], where + ".plant");
    if (hr[i]["controller"]) {
      r.controller = resolve(rd.text(hr[i]["controller"], where + ".controller"), dir);
      if (!std::filesystem::is_regular_file(r.controller)) rd.fail(hr[i]["controller"], where + ".controller", r.controller + ": no such file");
    }
    if (hr[i]["controller_args"]) r.controller_args = rd.text(hr[i]["controller_args"], where + ".controller_args");
    if (hr[i]["timeout_s"]) {
      const double t = rd.number(hr[i]["timeout_s"], where + ".timeout_s");
      if (t < 10 || t > 3600) rd.fail(hr[i]["timeout_s"], where + ".timeout_s", "must be in [10, 3600] s");
      r.timeout_s = static_cast<int>(t);
    }
    if (const YAML::Node b = hr[i]["boards"]) {
      if (!b.IsSequence()) rd.fail(b, where + ".boards", "expected a list of boards");
      for (std::size_t j = 0; j < b.size(); ++j) r.boards.push_back(read_board(rd, b[j], where + ".boards[" + std::to_string(j) + "]"));
    }
    if (std::any_of(s.hil_runs.begin(), s.hil_runs.end(), [&](const ScenarioHilRun& o) { return o.name == r.name; }))
      rd.fail(hr[i]["name"], where + ".name", "run '" + r.name + "' twice");
    s.hil_runs.push_back(r);
  }
  std::vector<std::string> hil_names;
  for (const auto& r : s.hil_runs) hil_names.push_back(r.name);
  if (hil["metrics"]) s.hil_metrics = read_metrics(rd, hil["metrics"], "hil.metrics", hil_names);
}

}  // namespace

Scenario parse_scenario(const std::string& yaml, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  const Reader rd(path);
  if (!root || !root.IsMap()) throw ScenarioError(path + ": not a scenario (expected a map of keys)");
  Scenario s;
  s.path = path;
  const std::string dir = std::filesystem::path(path).parent_path().string();
  try {
    rd.keys(root, "",
            {"name", "section", "summary", "thesis", "experiment", "plant", "robot", "floating", "results", "duration_s", "references", "options",
             "skin", "runs", "metrics", "hil"});
    for (const char* k : {"name", "experiment", "robot", "runs", "metrics"})
      if (!root[k]) rd.fail(root, k, "missing");
    const Experiment& e = read_header(rd, root, s);
    if (const YAML::Node skin = root["skin"]) read_skin(rd, skin, dir, s);
    s.references = rd.numbers(root["references"], "references", e.references);
    s.options = rd.numbers(root["options"], "options", e.options);

    read_runs(rd, root["runs"], e, s);
    std::vector<std::string> run_names;
    for (const auto& r : s.runs) run_names.push_back(r.name);
    s.metrics = read_metrics(rd, root["metrics"], "metrics", run_names);

    if (const YAML::Node hil = root["hil"]) read_hil(rd, hil, dir, s);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  return s;
}

std::string scenario_value(const std::string& path, const std::string& dotted_key) {
  YAML::Node n;
  try {
    n = YAML::LoadFile(path);
  } catch (const YAML::Exception&) {
    throw ScenarioError(path + ": cannot read");
  }
  std::size_t p = 0;
  while (p <= dotted_key.size()) {
    const auto e = dotted_key.find('.', p);
    const std::string k = dotted_key.substr(p, e == std::string::npos ? std::string::npos : e - p);
    if (!n.IsMap() || !n[k]) throw ScenarioError(path + ": no key " + dotted_key);
    n = n[k];
    if (e == std::string::npos) break;
    p = e + 1;
  }
  if (!n.IsScalar()) throw ScenarioError(path + ": " + dotted_key + " is not a single value");
  return n.as<std::string>();
}

std::vector<std::string> hil_bench_command(const Scenario& s, const ScenarioHilRun& run, const std::string& build_dir, const std::string& hil_dir,
                                           const std::string& robots_dir) {
  if (s.plant == "ours") throw ScenarioError(s.path + ": over vcan the plant is MuJoCo's (skinwbc-motor-sim --plant mujoco) or the rig, not ours");
  std::vector<std::string> cmd = {hil_dir + "/skinwbc-bench", "--timeout", std::to_string(run.timeout_s)};
  const bool motors = s.plant == "mujoco";  // the rig (skinwbc-poke-sim) is the script's to start
  std::string addresses;
  for (const int a : s.hil_motor_addresses) addresses += (addresses.empty() ? "" : ",") + std::to_string(a);
  char watchdog[32];
  std::snprintf(watchdog, sizeof watchdog, "%g", s.hil_motor_watchdog_ms);
  std::string motor = "motor=" + build_dir + "/host/apps/motor_sim/skinwbc-motor-sim --addresses " + addresses + " --watchdog-ms " + watchdog +
                      " --plant mujoco --urdf " + robots_dir + "/" + s.robot + " --truth $SKINWBC_BENCH_LOGS/truth.csv";
  std::string skins;  // every skin board, in the run's order: the patch's slots s on the (s / 192)th
  const ScenarioBoard* ft = nullptr;
  for (const auto& b : run.boards) {
    if (b.kind == proto::BoardType::skin) skins += (skins.empty() ? "" : ",") + std::to_string(b.address);
    if (b.kind == proto::BoardType::ft && !ft) ft = &b;
  }
  if (!skins.empty() || ft) motor += " --sensors /skinwbc-sensors";
  if (!skins.empty()) motor += " --skin-board " + skins;
  if (ft) motor += " --ft-board " + std::to_string(ft->address);
  if (!skins.empty() && !s.skin_taxels.empty())
    motor += " --skin-taxels " + s.skin_taxels;  // in the stance's forearm frame (run_hil checks skin.frame)
  if (!run.plant_args.empty()) motor += " " + run.plant_args;
  if (motors) cmd.insert(cmd.end(), {"--start", motor});
  int n_skin = 0, n_ft = 0;
  for (const auto& b : run.boards) {
    const bool is_skin = b.kind == proto::BoardType::skin;
    const int k = is_skin ? ++n_skin : ++n_ft;
    std::string name = is_skin ? "skin" : "ft";
    if (k > 1) name += std::to_string(k);
    std::string c = name + "=" + build_dir + "/boards/posix/skinwbc-" + (is_skin ? "skin" : "ft") + "-board --address " + std::to_string(b.address) +
                    " --serial " + std::to_string(b.serial);
    if (is_skin) {
      char t[16];
      std::snprintf(t, sizeof t, "0x%04X", b.triangles);
      c += std::string(" --triangles ") + t;
    }
    c += " --sensors /skinwbc-sensors --lock-step";
    cmd.insert(cmd.end(), {"--start", c});
  }
  if (!run.controller.empty()) {
    std::string c = "controller=" + build_dir + "/host/apps/controller/skinwbc-controller " + run.controller;
    if (!run.controller_args.empty()) c += " " + run.controller_args;
    cmd.insert(cmd.end(), {"--start", c});
  }
  cmd.push_back("--");
  const auto w = words(run.script);
  if (w.empty()) throw ScenarioError(s.path + ": hil run " + run.name + ": an empty script");
  cmd.push_back(hil_dir + "/" + w[0]);
  cmd.insert(cmd.end(), w.begin() + 1, w.end());
  return cmd;
}

}  // namespace skinwbc::sim
