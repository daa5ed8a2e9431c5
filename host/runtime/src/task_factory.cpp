#include "skinwbc/runtime/task_factory.hpp"

#include <array>
#include <utility>

namespace skinwbc::runtime {

namespace {
using Builder = std::unique_ptr<control::Task> (*)(const rt::TaskConfig&, const model::Model&);

std::unique_ptr<control::Task> frame_task(const rt::TaskConfig& t, const model::Model& m) {
  return std::make_unique<control::FrameTask>(t.name, m, m.frame_id(t.frame), t.axes);
}
std::unique_ptr<control::Task> com_task(const rt::TaskConfig& t, const model::Model& m) {
  return std::make_unique<control::ComTask>(t.name, m, std::array<bool, 3>{t.axes[0], t.axes[1], t.axes[2]});
}

// The registry. Force tasks have none yet: control.force_law controls a contact force.
constexpr std::array<std::pair<rt::TaskKind, Builder>, 2> kBuilders{{{rt::TaskKind::frame, frame_task}, {rt::TaskKind::com, com_task}}};
}  // namespace

std::unique_ptr<control::Task> make_task(const rt::TaskConfig& t, const model::Model& m, const std::string& where) {
  for (const auto& [kind, build] : kBuilders)
    if (kind == t.kind) {
      auto task = build(t, m);
      task->kp = t.kp, task->kd = t.kd;
      return task;
    }
  throw rt::ConfigError(where + ": task '" + t.name + "': force tasks are not in the controller yet (control.force_law controls a contact force)");
}

}  // namespace skinwbc::runtime
