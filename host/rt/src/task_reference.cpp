// Task references from outside (DDS): checked against the configuration before they reach the loop.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "skinwbc/rt/config.hpp"

namespace skinwbc::rt {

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
    case F::position:
      lo = -10, hi = 10;
      if (force) return "'" + name + "' is a force task: set its force";
      break;
    case F::velocity:
      lo = -10, hi = 10;
      if (force) return "'" + name + "' is a force task: set its force";
      break;
    case F::acceleration:
      lo = -100, hi = 100;
      if (force) return "'" + name + "' is a force task: set its force";
      break;
    case F::gains: want = 2, lo = 0, hi = 1e4; break;
    case F::force:
      lo = -500, hi = 500;
      if (!force) return "'" + name + "' is not a force task";
      break;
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
