// The plant the bench's simulator drives, one face over two: our own dynamics (sim::Simulator,
// fixed base, no sensors) or MuJoCo's robot in a scene (SimRobot: the sensors' physics and the
// truth too). One control period is 1 ms under the commanded torques.
#pragma once
#include <cstdint>
#include <memory>

#include "skinwbc/model/model.hpp"
#include "skinwbc/sim/sim_robot.hpp"

namespace skinwbc::sim {

class Plant {
 public:
  virtual ~Plant() = default;
  // One control period (1 ms) under `tau`; the sensor readings of the step carry `sync_cycle` (0: the step count).
  virtual void advance(const VectorX& tau, std::uint32_t sync_cycle) = 0;
  // One control period with the robot held still where it is (on its stand, its motor boards not
  // yet driven): time passes, nothing moves; the sensors read the robot at rest.
  virtual void hold(std::uint32_t sync_cycle) = 0;
  virtual const VectorX& q() const = 0;
  virtual const VectorX& v() const = 0;
  virtual double time() const = 0;
};

// MuJoCo's robot in `mujoco`'s scene when given, else ours; both start at q at rest.
std::unique_ptr<Plant> make_plant(const model::Model& m, const VectorX& q, const SimRobotOptions* mujoco);

}  // namespace skinwbc::sim
