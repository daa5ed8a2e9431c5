// libFuzzer: the controller configuration parser and the DDS reference validator. Any input must
// end in a config, a ConfigError, or a verdict; never a crash, a hang or another exception.
#include <cstdint>
#include <cstring>
#include <string>

#include "skinwbc/rt/config.hpp"

using namespace skinwbc::rt;

namespace {
const ControllerConfig& example() {
  static const ControllerConfig c = parse_config(R"(robot: {urdf: r.urdf}
buses: [{interface: vcan0, boards: [{address: 5, type: ft}]}]
control:
  tasks:
    - {name: hand, type: frame, frame: r_hand, priority: 1}
    - {name: push, type: force_soft, frame: r_hand, priority: 2, axes: [z]}
)",
                                                 "example", ".", false);
  return c;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  if (data[0] & 1) {  // a configuration
    try {
      const ControllerConfig c = parse_config(std::string(reinterpret_cast<const char*>(data + 1), size - 1), "fuzz", ".", false);
      for (const auto& t : c.tasks)
        if (t.name.empty() || t.priority < 0) __builtin_trap();
    } catch (const ConfigError&) {
    }
    return 0;
  }
  TaskReference r;  // a reference
  std::memcpy(&r, data + 1, std::min(size - 1, sizeof r));
  r.field = static_cast<TaskReference::Field>(static_cast<std::uint8_t>(r.field) % 8);
  (void)validate_reference(example(), r);
  return 0;
}
