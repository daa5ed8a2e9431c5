// libFuzzer: the controller configuration parser, the DDS reference validator and the reference
// message conversion (all or nothing; only valid references out). Any input must
// end in a config, a ConfigError, or a verdict; never a crash, a hang or another exception.
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <utility>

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
    } catch (const ConfigError&) {}
    return 0;
  }
  if (data[0] & 2) {  // a reference message: task name, action, then five sequences of doubles
    const std::uint8_t* p = data + 1;
    std::size_t left = size - 1;
    auto take = [&](std::size_t n) {
      n = std::min(n, left);
      const std::uint8_t* q = p;
      p += n, left -= n;
      return std::pair{q, n};
    };
    static double values[5][8];
    ReferenceMessage m;
    const auto [name, nlen] = take(left ? 1 + p[0] % 40 : 0);
    m.task = std::string_view(reinterpret_cast<const char*>(name), nlen);
    m.action = left ? *take(1).first : 0;
    std::span<const double>* seqs[5] = {&m.position, &m.velocity, &m.acceleration, &m.kp, &m.kd};
    for (int s = 0; s < 5; ++s) {
      const std::size_t n = left ? p[0] % 9 : 0;
      take(1);
      const auto [bytes, got] = take(n * sizeof(double));
      std::memcpy(values[s], bytes, got);
      *seqs[s] = std::span<const double>(values[s], got / sizeof(double));
    }
    ReferenceBatch b;
    const auto e = references_from_message(example(), m, b);
    if ((e && b.count != 0) || (!e && b.count == 0)) __builtin_trap();  // all or nothing
    for (int i = 0; i < b.count; ++i)
      if (validate_reference(example(), b.items[static_cast<std::size_t>(i)])) __builtin_trap();  // only valid ones
    return 0;
  }
  TaskReference r;  // a reference
  std::memcpy(&r, data + 1, std::min(size - 1, sizeof r));
  r.field = static_cast<TaskReference::Field>(static_cast<std::uint8_t>(r.field) % 8);
  (void)validate_reference(example(), r);
  return 0;
}
