// Tasks from the configuration, keyed by its `type` (tsid's way: one builder a type, one registry).
// A type with no builder in the controller is a ConfigError naming the task.
#pragma once
#include <memory>

#include "skinwbc/control/tasks.hpp"
#include "skinwbc/rt/config.hpp"

namespace skinwbc::runtime {

// The task for t (its frame, axes and gains); `where` prefixes an error (the config's path).
std::unique_ptr<control::Task> make_task(const rt::TaskConfig& t, const model::Model& m, const std::string& where);

}  // namespace skinwbc::runtime
