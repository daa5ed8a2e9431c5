// control:, control.floating and control.script of the controller's configuration.
#include <algorithm>

#include "config_sections.hpp"

namespace skinwbc::rt::config_detail {

namespace {
// control.force_law: §4.3.2's law, its sensor and patch among those configured.
void parse_force_law(const Parser& p, const YAML::Node& fl, ControllerConfig& c) {
  const std::string w = "control.force_law";
  p.keys(fl, w,
         {"law", "contact", "skin", "ft", "joints", "contact_frame", "end_effector", "push_axis", "force_N", "k_d", "amplitude_m", "period_s", "hold",
          "k_f", "k_i", "direction"},
         {"law", "contact", "ft", "joints", "end_effector"});
  ForceLawConfig& f = c.force_law;
  f.enabled = true;
  f.parallel = p.choice<bool>(fl["law"], w + ".law", {{"feedforward", false}, {"parallel", true}});
  f.use_skin = p.choice<bool>(fl["contact"], w + ".contact", {{"skin", true}, {"end_effector", false}});
  if (fl["skin"]) f.skin = p.nonempty_text(fl["skin"], w + ".skin");
  if (f.use_skin && f.skin.empty()) p.fail(fl, w + ".skin", "contact: skin needs the skin patch's name");
  f.ft = p.nonempty_text(fl["ft"], w + ".ft");
  bool known_ft = false, known_skin = f.skin.empty();
  for (const auto& x : c.ft_sensors) known_ft = known_ft || x.name == f.ft;
  for (const auto& x : c.skin) known_skin = known_skin || x.name == f.skin;
  if (!known_ft) p.fail(fl["ft"], w + ".ft", "no F/T sensor named '" + f.ft + "' in ft_sensors");
  if (!known_skin) p.fail(fl["skin"], w + ".skin", "no skin patch named '" + f.skin + "' in skin");
  if (const YAML::Node j = fl["joints"]) {
    if (!j.IsSequence() || j.size() == 0) p.fail(j, w + ".joints", "expected a list of joint names");
    f.joints.clear();
    for (std::size_t k = 0; k < j.size(); ++k) f.joints.push_back(p.nonempty_text(j[k], at(w + ".joints", k)));
  }
  // The contact frame: the skin patch's, unless named; the end-effector and the joints are the robot's to name.
  for (const auto& x : c.skin)
    if (x.name == f.skin) f.contact_frame = x.frame;
  if (fl["contact_frame"]) f.contact_frame = p.nonempty_text(fl["contact_frame"], w + ".contact_frame");
  if (f.contact_frame.empty()) p.fail(fl, w + ".contact_frame", "contact: end_effector without a skin patch needs the contact frame");
  f.end_effector = p.nonempty_text(fl["end_effector"], w + ".end_effector");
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

// control.tasks: names once, axes for the type, a rigid contact alone at the top.
void parse_tasks(const Parser& p, const YAML::Node& tasks, ControllerConfig& c) {
  if (!tasks.IsSequence()) p.fail(tasks, "control.tasks", "expected a list");
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const YAML::Node t = tasks[i];
    const std::string w = at("control.tasks", i);
    p.keys(t, w, {"name", "type", "frame", "priority", "axes", "kp", "kd", "k_s"}, {"name", "type", "priority"});
    TaskConfig tc;
    tc.name = p.nonempty_text(t["name"], w + ".name");
    if (tc.name.size() >= sizeof(TaskReference::task)) p.fail(t["name"], w + ".name", "longer than 31 characters");
    if (c.task(tc.name)) p.fail(t["name"], w + ".name", "a second task named '" + tc.name + "'");
    tc.kind = p.choice<TaskKind>(
        t["type"], w + ".type",
        {{"frame", TaskKind::frame}, {"com", TaskKind::com}, {"force_rigid", TaskKind::force_rigid}, {"force_soft", TaskKind::force_soft}});
    if (tc.kind != TaskKind::com) {
      if (!t["frame"]) p.fail(t, w + ".frame", "missing");
      tc.frame = p.nonempty_text(t["frame"], w + ".frame");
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

// A list of axes names (x y z rx ry rz) into a mask.
void parse_axes(const Parser& p, const YAML::Node& ax, const std::string& key, std::array<bool, 6>& out) {
  if (!ax.IsSequence() || ax.size() == 0) p.fail(ax, key, "expected a list such as [x, y, z]");
  out = {};
  for (std::size_t k = 0; k < ax.size(); ++k)
    out[static_cast<std::size_t>(p.choice<int>(ax[k], at(key, k), {{"x", 0}, {"y", 1}, {"z", 2}, {"rx", 3}, {"ry", 4}, {"rz", 5}}))] = true;
}
}  // namespace

// control: the solver, the posture, the tasks, the force law (control.floating and control.script
// follow, once the base is known).
void parse_control(const Parser& p, const YAML::Node& root, ControllerConfig& c) {
  const YAML::Node ctl = root["control"];
  if (!ctl) return;
  p.keys(ctl, "control", {"solver", "tasks", "posture", "force_law", "floating", "script"});
  if (const YAML::Node fl = ctl["force_law"]) parse_force_law(p, fl, c);
  if (ctl["solver"])
    c.solver =
        p.choice<SolverKind>(ctl["solver"], "control.solver", {{"tsid", SolverKind::tsid}, {"uf", SolverKind::uf}, {"wbcf", SolverKind::wbcf}});
  if (const YAML::Node post = ctl["posture"]) {
    p.keys(post, "control.posture", {"kp", "kd"});
    if (post["kp"]) c.posture_kp = p.number(post["kp"], "control.posture.kp", 0, 1e4);
    if (post["kd"]) c.posture_kd = p.number(post["kd"], "control.posture.kd", 0, 1e4);
  }
  if (const YAML::Node tasks = ctl["tasks"]) parse_tasks(p, tasks, c);
}

// control.floating: its contacts (a floating base needs them).
void parse_floating(const Parser& p, const YAML::Node& root, ControllerConfig& c) {
  const YAML::Node ctl = root["control"];
  if (ctl && ctl["floating"]) {
    const YAML::Node fl = ctl["floating"];
    const std::string w = "control.floating";
    if (!c.floating_base) p.fail(fl, w, "needs robot.floating_base: true");
    if (c.force_law.enabled) p.fail(fl, w, "control.force_law is for a fixed base");
    p.keys(fl, w, {"anchor", "anchor_position", "anchor_yaw", "contacts", "inequalities"}, {"contacts"});
    FloatingConfig& f = c.floating;
    if (fl["anchor"]) f.anchor = p.nonempty_text(fl["anchor"], w + ".anchor");
    if (const YAML::Node a = fl["anchor_position"]) {
      if (!a.IsSequence() || a.size() != 3) p.fail(a, w + ".anchor_position", "expected [x, y, z]");
      for (std::size_t k = 0; k < 3; ++k) f.anchor_position[k] = p.number(a[k], at(w + ".anchor_position", k), -100, 100);
    }
    if (fl["anchor_yaw"]) f.anchor_yaw = p.number(fl["anchor_yaw"], w + ".anchor_yaw", -7, 7);
    if (fl["inequalities"]) f.inequalities = p.boolean(fl["inequalities"], w + ".inequalities");
    const YAML::Node cs = fl["contacts"];
    if (!cs.IsSequence() || cs.size() == 0) p.fail(cs, w + ".contacts", "expected a list of contacts");
    if (cs.size() > 8) p.fail(cs, w + ".contacts", "at most 8");
    int rows = 0;
    for (std::size_t i = 0; i < cs.size(); ++i) {
      const std::string wi = at(w + ".contacts", i);
      p.keys(cs[i], wi, {"name", "frame", "axes", "mode", "corners", "mu"}, {"name", "frame", "axes", "mode"});
      ContactConfig cc;
      cc.name = p.nonempty_text(cs[i]["name"], wi + ".name");
      for (const auto& o : f.contacts)
        if (o.name == cc.name) p.fail(cs[i]["name"], wi + ".name", "a second contact named '" + cc.name + "'");
      cc.frame = p.nonempty_text(cs[i]["frame"], wi + ".frame");
      parse_axes(p, cs[i]["axes"], wi + ".axes", cc.axes);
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
    if (f.anchor.empty()) {  // the first support's frame holds the base estimate
      for (const auto& cc : f.contacts)
        if (cc.support && f.anchor.empty()) f.anchor = cc.frame;
      if (f.anchor.empty()) p.fail(cs, w + ".anchor", "no support among the contacts to hold the base estimate: name its frame");
    }
  } else if (c.floating_base) {
    p.fail(root["robot"], "control.floating", "a floating base needs its contacts (control.floating)");
  }
}

// control.script: targets' steps and supports' switches, each checked against the tasks and contacts.
void parse_script(const Parser& p, const YAML::Node& root, ControllerConfig& c) {
  const YAML::Node ctl = root["control"];
  if (!ctl || !ctl["script"]) return;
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
      st.contact = p.nonempty_text(sc[i]["contact"], wi + ".contact");
      const ContactConfig* cc = nullptr;
      for (const auto& o : c.floating.contacts)
        if (o.name == st.contact) cc = &o;
      if (!cc) p.fail(sc[i]["contact"], wi + ".contact", "no contact named '" + st.contact + "' in control.floating.contacts");
      if (!cc->support) p.fail(sc[i]["contact"], wi + ".contact", "'" + st.contact + "' is force-controlled: only a support switches");
      if (cc->frame == c.floating.anchor)
        p.fail(sc[i]["contact"], wi + ".contact",
               "'" + st.contact + "' holds the base estimate (control.floating.anchor: " + c.floating.anchor + "): it stays a support");
      st.switch_kind = rel ? ScriptStep::Switch::release : ScriptStep::Switch::engage;
      st.switch_s = p.number(sc[i][k], wi + "." + k, 0, 100);
      // In time order, a support's switches alternate: release, engage, release, ...
      bool supporting = true;
      for (const auto& o : c.script)
        if (o.contact == st.contact && o.switch_kind != ScriptStep::Switch::none && o.at_s <= st.at_s)
          supporting = o.switch_kind == ScriptStep::Switch::engage;
      if (rel != supporting)
        p.fail(sc[i], wi,
               rel ? "'" + st.contact + "' is not a support then (released before, not engaged again)"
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
      st.task = p.nonempty_text(sc[i]["task"], wi + ".task");
      const TaskConfig* t = c.task(st.task);
      if (!t) p.fail(sc[i]["task"], wi + ".task", "no task named '" + st.task + "' in control.tasks");
      if (t->kind != TaskKind::frame && t->kind != TaskKind::com) p.fail(sc[i]["task"], wi + ".task", "a script moves frame and COM tasks");
      for (int a = 0; a < 3; ++a) dim += t->axes[static_cast<std::size_t>(a)];
      if (sc[i]["force"]) p.fail(sc[i]["force"], wi + ".force", "a task takes an offset");
    } else {
      st.contact = p.nonempty_text(sc[i]["contact"], wi + ".contact");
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
    for (std::size_t k = 0; k < v.size(); ++k)
      st.values.push_back(p.number(v[k], at(wi + "." + values_key, k), st.task.empty() ? -500 : -10, st.task.empty() ? 500 : 10));
    for (const auto& o : c.script)
      if (o.task == st.task && o.contact == st.contact && o.filter_s != st.filter_s)
        p.fail(sc[i], wi + ".filter_s", "one filter_s per target (" + std::to_string(o.filter_s) + " before)");
    c.script.push_back(st);
  }
}

}  // namespace skinwbc::rt::config_detail
