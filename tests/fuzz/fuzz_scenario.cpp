// libFuzzer: scenario files (host/sim/scenarios/*.yaml) through their loader. Any input must end
// in a scenario or a ScenarioError; never a crash, a hang or another exception.
#include <cstdint>
#include <string>

#include "skinwbc/sim/scenario_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return 0;
  try {
    skinwbc::sim::parse_scenario(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const skinwbc::sim::ScenarioError&) {}
  return 0;
}
