#include "skinwbc/rt/config.hpp"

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

class Parser {
 public:
  Parser(std::string origin, std::string base, bool check_files) : origin_(std::move(origin)), base_(std::move(base)), files_(check_files) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& why) const {
    const int line = n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
    throw ConfigError(origin_ + ":" + std::to_string(line) + ": " + key + ": " + why);
  }
  // Keys of a map: all known, the required ones present.
  void keys(const YAML::Node& n, const std::string& where, std::initializer_list<const char*> known,
            std::initializer_list<const char*> required = {}) const {
    if (!n.IsMap()) fail(n, where, "expected a map");
    std::set<std::string> seen;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) fail(kv.first, where.empty() ? "(a key)" : where, "a key must be a plain name");
      const std::string k = kv.first.as<std::string>();
      if (!seen.insert(k).second) fail(kv.first, where.empty() ? k : where + "." + k, "given twice (YAML would keep only one)");
      bool ok = false;
      for (const char* c : known) ok = ok || k == c;
      if (!ok) fail(kv.first, where.empty() ? k : where + "." + k, "unknown key");
    }
    for (const char* r : required)
      if (!n[r]) fail(n, where.empty() ? r : where + "." + r, "missing");
  }
  template <class T>
  T scalar(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a value");
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      fail(n, key, "not a valid " + std::string(std::is_same_v<T, bool> ? "boolean" : std::is_integral_v<T> ? "integer" : std::is_floating_point_v<T> ? "number" : "string"));
    }
  }
  double number(const YAML::Node& n, const std::string& key, double lo, double hi) const {
    const double v = scalar<double>(n, key);
    if (!std::isfinite(v) || v < lo || v > hi) {
      std::ostringstream s;
      s << "must be in [" << lo << ", " << hi << "], got " << n.Scalar();
      fail(n, key, s.str());
    }
    return v;
  }
  int integer(const YAML::Node& n, const std::string& key, int lo, int hi) const {
    const long v = scalar<long>(n, key);
    if (v < lo || v > hi) fail(n, key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + n.Scalar());
    return static_cast<int>(v);
  }
  std::string text(const YAML::Node& n, const std::string& key) const {
    const std::string s = scalar<std::string>(n, key);
    if (s.empty()) fail(n, key, "must not be empty");
    return s;
  }
  template <class E>
  E choice(const YAML::Node& n, const std::string& key, std::initializer_list<std::pair<const char*, E>> options) const {
    const std::string s = scalar<std::string>(n, key);
    std::string all;
    for (const auto& [name, v] : options) {
      if (s == name) return v;
      all += (all.empty() ? "" : ", ") + std::string(name);
    }
    fail(n, key, "must be one of " + all + ", got '" + s + "'");
  }
  std::string file(const YAML::Node& n, const std::string& key) const {
    const std::string s = text(n, key);
    const fs::path p = fs::path(s).is_absolute() ? fs::path(s) : fs::path(base_) / s;
    if (files_ && !fs::exists(p)) fail(n, key, "no such file: " + p.string());
    return p.string();
  }
  const std::string& origin() const { return origin_; }

 private:
  std::string origin_, base_;
  bool files_;
};

std::string at(const std::string& where, std::size_t i) { return where + "[" + std::to_string(i) + "]"; }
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

  const YAML::Node robot = root["robot"];
  p.keys(robot, "robot", {"urdf", "floating_base"}, {"urdf"});
  c.urdf = p.file(robot["urdf"], "robot.urdf");
  if (robot["floating_base"]) c.floating_base = p.scalar<bool>(robot["floating_base"], "robot.floating_base");

  if (const YAML::Node rt = root["rt"]) {
    p.keys(rt, "rt", {"rate_hz", "priority", "cpu", "lock_memory", "mode", "sync_timeout_ms"});
    if (rt["rate_hz"]) c.rt.rate_hz = p.number(rt["rate_hz"], "rt.rate_hz", 1, 10000);
    if (rt["priority"]) c.rt.priority = p.integer(rt["priority"], "rt.priority", 0, 99);
    if (rt["cpu"]) c.rt.cpu = p.integer(rt["cpu"], "rt.cpu", -1, 1023);
    if (rt["lock_memory"]) c.rt.lock_memory = p.scalar<bool>(rt["lock_memory"], "rt.lock_memory");
    if (rt["sync_timeout_ms"]) c.rt.sync_timeout_ms = p.number(rt["sync_timeout_ms"], "rt.sync_timeout_ms", 0.1, 10000);
    if (rt["mode"]) c.rt.mode = p.choice<LoopMode>(rt["mode"], "rt.mode", {{"periodic", LoopMode::periodic}, {"sync", LoopMode::sync}, {"follow", LoopMode::follow}});
  }

  const YAML::Node buses = root["buses"];
  if (!buses.IsSequence() || buses.size() == 0) p.fail(buses, "buses", "expected a list of at least one bus");
  for (std::size_t i = 0; i < buses.size(); ++i) {
    const YAML::Node b = buses[i];
    const std::string w = at("buses", i);
    p.keys(b, w, {"interface", "fd", "boards"}, {"interface", "boards"});
    BusConfig bc;
    bc.interface = p.text(b["interface"], w + ".interface");
    if (bc.interface.size() > 15) p.fail(b["interface"], w + ".interface", "longer than an interface name can be (15)");
    for (const auto& o : c.buses)
      if (o.interface == bc.interface) p.fail(b["interface"], w + ".interface", "'" + bc.interface + "' listed twice");
    if (b["fd"]) bc.fd = p.scalar<bool>(b["fd"], w + ".fd");
    const YAML::Node boards = b["boards"];
    if (!boards.IsSequence()) p.fail(boards, w + ".boards", "expected a list");
    std::set<int> seen;
    for (std::size_t k = 0; k < boards.size(); ++k) {
      const std::string wk = at(w + ".boards", k);
      p.keys(boards[k], wk, {"address", "type"}, {"address", "type"});
      BoardConfig bd;
      bd.address = static_cast<std::uint8_t>(p.integer(boards[k]["address"], wk + ".address", 1, 14));
      bd.kind = p.choice<BoardKind>(boards[k]["type"], wk + ".type", {{"skin", BoardKind::skin}, {"ft", BoardKind::ft}, {"motor", BoardKind::motor}});
      if (!seen.insert(bd.address).second) p.fail(boards[k]["address"], wk + ".address", "two boards at address " + std::to_string(bd.address));
      bc.boards.push_back(bd);
    }
    c.buses.push_back(bc);
  }
  auto board = [&](const YAML::Node& n, const std::string& key, const std::string& bus, int address, BoardKind kind) {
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
  };

  if (const YAML::Node fts = root["ft_sensors"]) {
    if (!fts.IsSequence()) p.fail(fts, "ft_sensors", "expected a list");
    for (std::size_t i = 0; i < fts.size(); ++i) {
      const std::string w = at("ft_sensors", i);
      p.keys(fts[i], w, {"name", "frame", "bus", "address", "full_scale"}, {"name", "frame", "bus", "address"});
      FtSensorConfig f;
      f.name = p.text(fts[i]["name"], w + ".name");
      f.frame = p.text(fts[i]["frame"], w + ".frame");
      f.bus = p.text(fts[i]["bus"], w + ".bus");
      f.address = static_cast<std::uint8_t>(p.integer(fts[i]["address"], w + ".address", 1, 14));
      board(fts[i]["address"], w + ".address", f.bus, f.address, BoardKind::ft);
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
      p.keys(skin[i], w, {"name", "frame", "taxels", "bus", "addresses", "threshold", "cluster_radius"},
             {"name", "frame", "taxels", "bus", "addresses"});
      SkinPatchConfig s;
      s.name = p.text(skin[i]["name"], w + ".name");
      s.frame = p.text(skin[i]["frame"], w + ".frame");
      s.taxels = p.file(skin[i]["taxels"], w + ".taxels");
      s.bus = p.text(skin[i]["bus"], w + ".bus");
      const YAML::Node a = skin[i]["addresses"];
      if (!a.IsSequence() || a.size() == 0) p.fail(a, w + ".addresses", "expected a list of board addresses");
      for (std::size_t k = 0; k < a.size(); ++k) {
        const int addr = p.integer(a[k], at(w + ".addresses", k), 1, 14);
        board(a[k], at(w + ".addresses", k), s.bus, addr, BoardKind::skin);
        s.addresses.push_back(static_cast<std::uint8_t>(addr));
      }
      if (skin[i]["threshold"]) s.threshold = p.integer(skin[i]["threshold"], w + ".threshold", 1, 255);
      if (skin[i]["cluster_radius"]) s.cluster_radius = p.number(skin[i]["cluster_radius"], w + ".cluster_radius", 1e-3, 0.2);
      c.skin.push_back(s);
    }
  }
  if (const YAML::Node ctl = root["control"]) {
    p.keys(ctl, "control", {"solver", "tasks", "posture", "force_law", "floating", "script"});
    if (const YAML::Node fl = ctl["force_law"]) {
      const std::string w = "control.force_law";
      p.keys(fl, w, {"law", "contact", "skin", "ft", "joints", "contact_frame", "end_effector", "push_axis", "force_N", "k_d", "amplitude_m",
                     "period_s", "hold", "k_f", "k_i", "direction"},
             {"law", "contact", "ft"});
      ForceLawConfig& f = c.force_law;
      f.enabled = true;
      f.parallel = p.choice<bool>(fl["law"], w + ".law", {{"feedforward", false}, {"parallel", true}});
      f.use_skin = p.choice<bool>(fl["contact"], w + ".contact", {{"skin", true}, {"end_effector", false}});
      if (fl["skin"]) f.skin = p.text(fl["skin"], w + ".skin");
      if (f.use_skin && f.skin.empty()) p.fail(fl, w + ".skin", "contact: skin needs the skin patch's name");
      f.ft = p.text(fl["ft"], w + ".ft");
      bool known_ft = false, known_skin = f.skin.empty();
      for (const auto& x : c.ft_sensors) known_ft = known_ft || x.name == f.ft;
      for (const auto& x : c.skin) known_skin = known_skin || x.name == f.skin;
      if (!known_ft) p.fail(fl["ft"], w + ".ft", "no F/T sensor named '" + f.ft + "' in ft_sensors");
      if (!known_skin) p.fail(fl["skin"], w + ".skin", "no skin patch named '" + f.skin + "' in skin");
      if (const YAML::Node j = fl["joints"]) {
        if (!j.IsSequence() || j.size() == 0) p.fail(j, w + ".joints", "expected a list of joint names");
        f.joints.clear();
        for (std::size_t k = 0; k < j.size(); ++k) f.joints.push_back(p.text(j[k], at(w + ".joints", k)));
      }
      if (fl["contact_frame"]) f.contact_frame = p.text(fl["contact_frame"], w + ".contact_frame");
      if (fl["end_effector"]) f.end_effector = p.text(fl["end_effector"], w + ".end_effector");
      if (const YAML::Node a = fl["push_axis"]) {
        if (!a.IsSequence() || a.size() != 3) p.fail(a, w + ".push_axis", "expected [x, y, z]");
        for (std::size_t k = 0; k < 3; ++k) f.push_axis[k] = p.number(a[k], at(w + ".push_axis", k), -1, 1);
        if (f.push_axis[0] == 0 && f.push_axis[1] == 0 && f.push_axis[2] == 0) p.fail(a, w + ".push_axis", "must not be zero");
      }
      f.force_N = f.parallel ? 3 : 5;
      if (fl["force_N"]) f.force_N = p.number(fl["force_N"], w + ".force_N", 0.01, 1000);
      if (fl["k_d"]) f.k_d = p.number(fl["k_d"], w + ".k_d", 0, 1e3);
      if (fl["amplitude_m"]) f.amplitude_m = p.number(fl["amplitude_m"], w + ".amplitude_m", 0, 1);
      if (fl["k_f"]) f.k_f = p.number(fl["k_f"], w + ".k_f", 0, 100);
      if (fl["k_i"]) f.k_i = p.number(fl["k_i"], w + ".k_i", 0, 100);
      if (fl["direction"]) f.fixed_direction = p.choice<bool>(fl["direction"], w + ".direction", {{"measured", false}, {"normal", true}});
      if (fl["period_s"]) f.period_s = p.number(fl["period_s"], w + ".period_s", 0.1, 1e3);
      if (const YAML::Node h = fl["hold"]) {
        p.keys(h, w + ".hold", {"kp", "kd"});
        if (h["kp"]) f.hold_kp = p.number(h["kp"], w + ".hold.kp", 0, 1e4);
        if (h["kd"]) f.hold_kd = p.number(h["kd"], w + ".hold.kd", 0, 1e4);
      }
    }
    if (ctl["solver"])
      c.solver = p.choice<SolverKind>(ctl["solver"], "control.solver", {{"tsid", SolverKind::tsid}, {"uf", SolverKind::uf}, {"wbcf", SolverKind::wbcf}});
    if (const YAML::Node post = ctl["posture"]) {
      p.keys(post, "control.posture", {"kp", "kd"});
      if (post["kp"]) c.posture_kp = p.number(post["kp"], "control.posture.kp", 0, 1e4);
      if (post["kd"]) c.posture_kd = p.number(post["kd"], "control.posture.kd", 0, 1e4);
    }
    if (const YAML::Node tasks = ctl["tasks"]) {
      if (!tasks.IsSequence()) p.fail(tasks, "control.tasks", "expected a list");
      for (std::size_t i = 0; i < tasks.size(); ++i) {
        const YAML::Node t = tasks[i];
        const std::string w = at("control.tasks", i);
        p.keys(t, w, {"name", "type", "frame", "priority", "axes", "kp", "kd", "k_s"}, {"name", "type", "priority"});
        TaskConfig tc;
        tc.name = p.text(t["name"], w + ".name");
        if (tc.name.size() >= sizeof(TaskReference::task)) p.fail(t["name"], w + ".name", "longer than 31 characters");
        if (c.task(tc.name)) p.fail(t["name"], w + ".name", "a second task named '" + tc.name + "'");
        tc.kind = p.choice<TaskKind>(t["type"], w + ".type",
                                     {{"frame", TaskKind::frame}, {"com", TaskKind::com}, {"force_rigid", TaskKind::force_rigid}, {"force_soft", TaskKind::force_soft}});
        if (tc.kind != TaskKind::com) {
          if (!t["frame"]) p.fail(t, w + ".frame", "missing");
          tc.frame = p.text(t["frame"], w + ".frame");
        } else if (t["frame"]) {
          p.fail(t["frame"], w + ".frame", "a COM task has no frame");
        }
        tc.priority = p.integer(t["priority"], w + ".priority", 0, 100);
        if (const YAML::Node ax = t["axes"]) {
          if (!ax.IsSequence() || ax.size() == 0) p.fail(ax, w + ".axes", "expected a list such as [x, y, z]");
          tc.axes = {};
          const bool rot_ok = tc.kind == TaskKind::frame;
          for (std::size_t k = 0; k < ax.size(); ++k) {
            const int a = p.choice<int>(ax[k], at(w + ".axes", k), {{"x", 0}, {"y", 1}, {"z", 2}, {"rx", 3}, {"ry", 4}, {"rz", 5}});
            if (a >= 3 && !rot_ok) p.fail(ax[k], at(w + ".axes", k), "this task has linear axes only");
            tc.axes[static_cast<std::size_t>(a)] = true;
          }
        }
        if (t["kp"]) tc.kp = p.number(t["kp"], w + ".kp", 0, 1e4);
        if (t["kd"]) tc.kd = p.number(t["kd"], w + ".kd", 0, 1e4);
        if (t["k_s"]) tc.k_s = p.number(t["k_s"], w + ".k_s", 1, 1e8);
        c.tasks.push_back(tc);
      }
      // A rigid contact sits alone at the top.
      int top = -1;
      for (const auto& t : c.tasks) top = std::max(top, t.priority);
      for (std::size_t i = 0; i < c.tasks.size(); ++i)
        if (c.tasks[i].kind == TaskKind::force_rigid)
          for (const auto& o : c.tasks)
            if (&o != &c.tasks[i] && o.kind != TaskKind::force_rigid && o.priority >= c.tasks[i].priority)
              p.fail(tasks[i]["priority"], at("control.tasks", i) + ".priority", "a rigid force task needs the top priority alone");
    }
  }
  auto axes_of = [&](const YAML::Node& ax, const std::string& key, std::array<bool, 6>& out) {
    if (!ax.IsSequence() || ax.size() == 0) p.fail(ax, key, "expected a list such as [x, y, z]");
    out = {};
    for (std::size_t k = 0; k < ax.size(); ++k)
      out[static_cast<std::size_t>(p.choice<int>(ax[k], at(key, k), {{"x", 0}, {"y", 1}, {"z", 2}, {"rx", 3}, {"ry", 4}, {"rz", 5}}))] = true;
  };
  const YAML::Node ctl = root["control"];
  if (ctl && ctl["floating"]) {
    const YAML::Node fl = ctl["floating"];
    const std::string w = "control.floating";
    if (!c.floating_base) p.fail(fl, w, "needs robot.floating_base: true");
    if (c.force_law.enabled) p.fail(fl, w, "control.force_law is for a fixed base");
    p.keys(fl, w, {"anchor", "anchor_position", "contacts", "inequalities"}, {"contacts"});
    FloatingConfig& f = c.floating;
    if (fl["anchor"]) f.anchor = p.text(fl["anchor"], w + ".anchor");
    if (const YAML::Node a = fl["anchor_position"]) {
      if (!a.IsSequence() || a.size() != 3) p.fail(a, w + ".anchor_position", "expected [x, y, z]");
      for (std::size_t k = 0; k < 3; ++k) f.anchor_position[k] = p.number(a[k], at(w + ".anchor_position", k), -100, 100);
    }
    if (fl["inequalities"]) f.inequalities = p.scalar<bool>(fl["inequalities"], w + ".inequalities");
    const YAML::Node cs = fl["contacts"];
    if (!cs.IsSequence() || cs.size() == 0) p.fail(cs, w + ".contacts", "expected a list of contacts");
    if (cs.size() > 8) p.fail(cs, w + ".contacts", "at most 8");
    int rows = 0;
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const std::string wi = at(w + ".contacts", i);
      p.keys(cs[i], wi, {"name", "frame", "axes", "mode", "corners", "mu"}, {"name", "frame", "axes", "mode"});
      ContactConfig cc;
      cc.name = p.text(cs[i]["name"], wi + ".name");
      for (const auto& o : f.contacts)
        if (o.name == cc.name) p.fail(cs[i]["name"], wi + ".name", "a second contact named '" + cc.name + "'");
      cc.frame = p.text(cs[i]["frame"], wi + ".frame");
      axes_of(cs[i]["axes"], wi + ".axes", cc.axes);
      for (bool a : cc.axes) rows += a;
      cc.support = p.choice<bool>(cs[i]["mode"], wi + ".mode", {{"support", true}, {"force", false}});
      if (const YAML::Node cr = cs[i]["corners"]) {
        if (!cr.IsSequence()) p.fail(cr, wi + ".corners", "expected a list of [x, y, z]");
        for (std::size_t k = 0; k < cr.size(); ++k) {
          if (!cr[k].IsSequence() || cr[k].size() != 3) p.fail(cr[k], at(wi + ".corners", k), "expected [x, y, z]");
          std::array<double, 3> v{};
          for (std::size_t j = 0; j < 3; ++j) v[j] = p.number(cr[k][j], at(at(wi + ".corners", k), j), -10, 10);
          cc.corners.push_back(v);
        }
        if (cc.corners.size() > 8) p.fail(cr, wi + ".corners", "at most 8");
      }
      if (cs[i]["mu"]) cc.mu = p.number(cs[i]["mu"], wi + ".mu", 0.01, 10);
      f.contacts.push_back(cc);
    }
    if (rows > 24) p.fail(cs, w + ".contacts", "more than 24 constrained axes in all");
  } else if (c.floating_base) {
    p.fail(robot, "control.floating", "a floating base needs its contacts (control.floating)");
  }
  if (ctl && ctl["script"]) {
    const YAML::Node sc = ctl["script"];
    const std::string w = "control.script";
    if (!sc.IsSequence()) p.fail(sc, w, "expected a list");
    for (std::size_t i = 0; i < sc.size(); ++i) {
      const std::string wi = at(w, i);
      p.keys(sc[i], wi, {"at_s", "task", "contact", "offset", "force", "filter_s", "release_s", "engage_s"}, {"at_s"});
      ScriptStep st;
      st.at_s = p.number(sc[i]["at_s"], wi + ".at_s", 0, 1e6);
      if (sc[i]["filter_s"]) st.filter_s = p.number(sc[i]["filter_s"], wi + ".filter_s", 0.01, 100);
      if (!sc[i]["task"] == !sc[i]["contact"]) p.fail(sc[i], wi, "names a task or a contact (one of them)");
      if (sc[i]["release_s"] || sc[i]["engage_s"]) {  // a contact's switch (§6.4.5)
        const bool rel = static_cast<bool>(sc[i]["release_s"]);
        const std::string k = rel ? "release_s" : "engage_s";
        if (sc[i]["release_s"] && sc[i]["engage_s"]) p.fail(sc[i], wi, "releases or engages (one of them)");
        if (!sc[i]["contact"]) p.fail(sc[i], wi + "." + k, "switches a contact, not a task");
        for (const char* other : {"force", "offset", "filter_s"})
          if (sc[i][other]) p.fail(sc[i][other], wi + "." + other, "a switch takes no " + std::string(other));
        st.contact = p.text(sc[i]["contact"], wi + ".contact");
        const ContactConfig* cc = nullptr;
        for (const auto& o : c.floating.contacts)
          if (o.name == st.contact) cc = &o;
        if (!cc) p.fail(sc[i]["contact"], wi + ".contact", "no contact named '" + st.contact + "' in control.floating.contacts");
        if (!cc->support) p.fail(sc[i]["contact"], wi + ".contact", "'" + st.contact + "' is force-controlled: only a support switches");
        if (cc->frame == c.floating.anchor)
          p.fail(sc[i]["contact"], wi + ".contact", "'" + st.contact + "' holds the base estimate (control.floating.anchor: " + c.floating.anchor + "): it stays a support");
        st.switch_kind = rel ? ScriptStep::Switch::release : ScriptStep::Switch::engage;
        st.switch_s = p.number(sc[i][k], wi + "." + k, 0, 100);
        // In time order, a support's switches alternate: release, engage, release, ...
        bool supporting = true;
        for (const auto& o : c.script)
          if (o.contact == st.contact && o.switch_kind != ScriptStep::Switch::none && o.at_s <= st.at_s)
            supporting = o.switch_kind == ScriptStep::Switch::engage;
        if (rel != supporting)
          p.fail(sc[i], wi, rel ? "'" + st.contact + "' is not a support then (released before, not engaged again)"
                                : "'" + st.contact + "' is a support then: release it first");
        for (const auto& o : c.script)
          if (o.contact == st.contact && o.switch_kind != ScriptStep::Switch::none && o.at_s > st.at_s)
            p.fail(sc[i], wi + ".at_s", "a contact's switches in time order");
        c.script.push_back(st);
        continue;
      }
      int dim = 0;
      const char* values_key = "offset";
      if (sc[i]["task"]) {
        st.task = p.text(sc[i]["task"], wi + ".task");
        const TaskConfig* t = c.task(st.task);
        if (!t) p.fail(sc[i]["task"], wi + ".task", "no task named '" + st.task + "' in control.tasks");
        if (t->kind != TaskKind::frame && t->kind != TaskKind::com) p.fail(sc[i]["task"], wi + ".task", "a script moves frame and COM tasks");
        for (int a = 0; a < 3; ++a) dim += t->axes[static_cast<std::size_t>(a)];
        if (sc[i]["force"]) p.fail(sc[i]["force"], wi + ".force", "a task takes an offset");
      } else {
        st.contact = p.text(sc[i]["contact"], wi + ".contact");
        const ContactConfig* cc = nullptr;
        for (const auto& o : c.floating.contacts)
          if (o.name == st.contact) cc = &o;
        if (!cc) p.fail(sc[i]["contact"], wi + ".contact", "no contact named '" + st.contact + "' in control.floating.contacts");
        if (cc->support) p.fail(sc[i]["contact"], wi + ".contact", "'" + st.contact + "' is a support: its force is the dynamics'");
        for (bool a : cc->axes) dim += a;
        values_key = "force";
        if (sc[i]["offset"]) p.fail(sc[i]["offset"], wi + ".offset", "a contact takes a force");
      }
      const YAML::Node v = sc[i][values_key];
      if (!v) p.fail(sc[i], wi + "." + values_key, "missing");
      if (!v.IsSequence() || static_cast<int>(v.size()) != dim)
        p.fail(v, wi + "." + values_key, "expected " + std::to_string(dim) + " values (the target's axes)");
      for (std::size_t k = 0; k < v.size(); ++k) st.values.push_back(p.number(v[k], at(wi + "." + values_key, k), st.task.empty() ? -500 : -10, st.task.empty() ? 500 : 10));
      for (const auto& o : c.script)
        if (o.task == st.task && o.contact == st.contact && o.filter_s != st.filter_s)
          p.fail(sc[i], wi + ".filter_s", "one filter_s per target (" + std::to_string(o.filter_s) + " before)");
      c.script.push_back(st);
    }
  }
  if (const YAML::Node n = root["dds"]) {
    p.keys(n, "dds", {"enabled", "domain", "rate_hz"});
    if (n["enabled"]) c.dds.enabled = p.scalar<bool>(n["enabled"], "dds.enabled");
    if (n["domain"]) c.dds.domain = p.integer(n["domain"], "dds.domain", 0, 232);
    if (n["rate_hz"]) c.dds.rate_hz = p.number(n["rate_hz"], "dds.rate_hz", 1, 1000);
  }
  if (const YAML::Node s = root["safety"]) {
    p.keys(s, "safety", {"stale_ft_ms", "stale_board_ms", "safe_mode", "damping", "torque_limit", "torque_rate_limit", "motor_watchdog_ms"});
    if (s["stale_ft_ms"]) c.safety.stale_ft_ms = p.number(s["stale_ft_ms"], "safety.stale_ft_ms", 0.1, 1000);
    if (s["stale_board_ms"]) c.safety.stale_board_ms = p.number(s["stale_board_ms"], "safety.stale_board_ms", 0.1, 10000);
    if (s["safe_mode"])
    {
      c.safety.safe_mode = p.choice<SafeMode>(s["safe_mode"], "safety.safe_mode",
                                              {{"gravity_damping", SafeMode::gravity_damping}, {"zero_torque", SafeMode::zero_torque}, {"stand", SafeMode::stand}});
      if (c.safety.safe_mode == SafeMode::stand && !c.floating_base) p.fail(s["safe_mode"], "safety.safe_mode", "stand needs robot.floating_base: true");
    }
    if (s["damping"]) c.safety.damping = p.number(s["damping"], "safety.damping", 0, 1e3);
    if (s["torque_limit"]) c.safety.torque_limit = p.number(s["torque_limit"], "safety.torque_limit", 0.01, 1e4);
    if (s["torque_rate_limit"]) c.safety.torque_rate_limit = p.number(s["torque_rate_limit"], "safety.torque_rate_limit", 0.01, 1e7);
    if (s["motor_watchdog_ms"]) c.safety.motor_watchdog_ms = p.number(s["motor_watchdog_ms"], "safety.motor_watchdog_ms", 1, 10000);
  }
  // The motor boards zero their torques when commands stop for motor_watchdog_ms: a cycle that may
  // wait longer (a lock step's SYNC timeout, or a period) would trip them in normal running.
  const YAML::Node at = root["safety"] && root["safety"]["motor_watchdog_ms"] ? root["safety"]["motor_watchdog_ms"] : root;
  const double cycle_ms = c.rt.mode == LoopMode::periodic ? 1000.0 / c.rt.rate_hz : c.rt.sync_timeout_ms;
  if (cycle_ms >= c.safety.motor_watchdog_ms) {
    char why[256];
    std::snprintf(why, sizeof why, "%g ms: the motor boards would zero their torques while a cycle %s %g ms); give the boards' watchdog, longer than that",
                  c.safety.motor_watchdog_ms, c.rt.mode == LoopMode::periodic ? "runs (the period," : "waits for their answers (rt.sync_timeout_ms,",
                  cycle_ms);
    p.fail(at, "safety.motor_watchdog_ms", why);
  }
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

std::optional<std::string> validate_reference(const ControllerConfig& c, const TaskReference& r) {
  std::size_t len = 0;
  while (len < sizeof r.task && r.task[len]) ++len;
  if (len == sizeof r.task) return "task name not terminated";
  const std::string name(r.task, len);
  const TaskConfig* t = c.task(name);
  if (!t) return "unknown task '" + name + "'";
  int dim = 0;
  for (bool a : t->axes) dim += a;
  if (t->kind == TaskKind::com || t->kind == TaskKind::force_rigid || t->kind == TaskKind::force_soft) dim = std::min(dim, 3);
  using F = TaskReference::Field;
  const bool force = t->kind == TaskKind::force_rigid || t->kind == TaskKind::force_soft;
  int want = dim;
  double lo = -1, hi = 1;
  switch (r.field) {
    case F::position: lo = -10, hi = 10; if (force) return "'" + name + "' is a force task: set its force"; break;
    case F::velocity: lo = -10, hi = 10; if (force) return "'" + name + "' is a force task: set its force"; break;
    case F::acceleration: lo = -100, hi = 100; if (force) return "'" + name + "' is a force task: set its force"; break;
    case F::gains: want = 2, lo = 0, hi = 1e4; break;
    case F::force: lo = -500, hi = 500; if (!force) return "'" + name + "' is not a force task"; break;
    case F::enable: want = 1, lo = 0, hi = 1; break;
    default: return "unknown field";
  }
  if (r.count != want) return "'" + name + "' takes " + std::to_string(want) + " values, got " + std::to_string(r.count);
  for (int i = 0; i < r.count; ++i) {
    if (!std::isfinite(r.values[i])) return "value " + std::to_string(i) + " is not finite";
    if (r.values[i] < lo || r.values[i] > hi) {
      std::ostringstream s;
      s << "value " << i << " = " << r.values[i] << " is outside [" << lo << ", " << hi << "]";
      return s.str();
    }
  }
  if (r.field == F::enable && r.values[0] != 0 && r.values[0] != 1) return "enable takes 0 or 1";
  return std::nullopt;
}

std::optional<std::string> references_from_message(const ControllerConfig& c, const ReferenceMessage& m, ReferenceBatch& out) {
  out.count = 0;
  if (m.task.size() >= sizeof(TaskReference{}.task)) return "task name longer than 31 characters";
  const TaskConfig* t = c.task(std::string(m.task));
  if (!t) return "unknown task '" + std::string(m.task) + "'";
  const bool force = t->kind == TaskKind::force_rigid || t->kind == TaskKind::force_soft;
  auto add = [&](TaskReference::Field f, std::span<const double> v) -> std::optional<std::string> {
    TaskReference& r = out.items[static_cast<std::size_t>(out.count)];
    r = TaskReference{};
    std::memcpy(r.task, m.task.data(), m.task.size());
    r.field = f;
    if (v.size() > std::size(r.values)) return "'" + t->name + "': " + std::to_string(v.size()) + " values, at most 6";
    r.count = static_cast<std::uint8_t>(v.size());
    std::copy(v.begin(), v.end(), r.values);
    if (auto e = validate_reference(c, r)) return e;
    ++out.count;
    return std::nullopt;
  };
  using F = TaskReference::Field;
  if (m.action == 1 || m.action == 2) {
    if (!m.position.empty() || !m.velocity.empty() || !m.acceleration.empty() || !m.kp.empty() || !m.kd.empty())
      return "enable/disable carries no values";
    const double on = m.action == 1 ? 1.0 : 0.0;
    auto e = add(F::enable, {&on, 1});
    if (e) out.count = 0;
    return e;
  }
  if (m.action != 0) return "unknown action " + std::to_string(m.action) + " (0 set, 1 enable, 2 disable)";
  if (m.kp.size() != m.kd.size() || m.kp.size() > 1) return "gains: one kp and one kd, or neither";
  if (m.position.empty() && m.velocity.empty() && m.acceleration.empty() && m.kp.empty()) return "nothing to set";
  std::optional<std::string> e;
  if (!e && !m.position.empty()) e = add(force ? F::force : F::position, m.position);  // a force task's set point is its force
  if (!e && !m.velocity.empty()) e = add(F::velocity, m.velocity);
  if (!e && !m.acceleration.empty()) e = add(F::acceleration, m.acceleration);
  if (!e && !m.kp.empty()) {
    const double g[2] = {m.kp[0], m.kd[0]};
    e = add(F::gains, g);
  }
  if (e) out.count = 0;  // all or nothing
  return e;
}

}  // namespace skinwbc::rt
