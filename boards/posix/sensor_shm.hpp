// The posix boards' side of the simulator's sensor channel (common/.../sim/sensor_shm.hpp): maps
// the shared-memory object read-only and reads this board's slot.
#pragma once
#include <string>

#include "skinwbc/sim/sensor_shm.hpp"

namespace skinwbc::posix {

class ShmSensors {
 public:
  // Waits up to wait_s for the object to appear; throws std::runtime_error when it is still
  // missing or not a sensor channel of our version.
  explicit ShmSensors(const std::string& name, double wait_s = 0);
  ~ShmSensors();
  ShmSensors(const ShmSensors&) = delete;
  ShmSensors& operator=(const ShmSensors&) = delete;
  // This address's latest reading; false until the simulator has written one.
  bool read(int address, simshm::Reading& out) const;
  // Lock step: the reading for SYNC `sync_cycle`, that of cycle sync_cycle - 1 (the latest when the
  // simulator did not write that one: it missed a SYNC, or runs free).
  bool read_for_sync(int address, std::uint32_t sync_cycle, simshm::Reading& out) const;
  // Waits up to wait_s for the simulator's first reading for this address (its resting one, which
  // a skin board takes its baselines from); throws std::runtime_error when none comes.
  void wait_for_reading(int address, double wait_s) const;

 private:
  const simshm::Layout* map_ = nullptr;
};

}  // namespace skinwbc::posix
