#include "skinwbc/sim/plant.hpp"

#include "skinwbc/sim/simulator.hpp"

namespace skinwbc::sim {
namespace {

class OurPlant final : public Plant {
 public:
  OurPlant(const model::Model& m, const VectorX& q) : sim_(m, 1e-4) { sim_.reset(q, VectorX::Zero(m.nv)); }
  void advance(const VectorX& tau, std::uint32_t) override { sim_.advance(tau, 1e-3); }
  void hold(std::uint32_t) override { sim_.hold(1e-3); }
  const VectorX& q() const override { return sim_.q(); }
  const VectorX& v() const override { return sim_.v(); }
  double time() const override { return sim_.time(); }

 private:
  sim::Simulator sim_;
};

class MujocoRobotPlant final : public Plant {
 public:
  MujocoRobotPlant(const model::Model& m, const VectorX& q, const SimRobotOptions& o) : robot_(m, q, o) {}
  void advance(const VectorX& tau, std::uint32_t sync_cycle) override { robot_.step(tau, sync_cycle); }
  void hold(std::uint32_t sync_cycle) override { robot_.hold(sync_cycle); }
  const VectorX& q() const override { return robot_.q(); }
  const VectorX& v() const override { return robot_.v(); }
  double time() const override { return robot_.time(); }

 private:
  SimRobot robot_;
};

}  // namespace

std::unique_ptr<Plant> make_plant(const model::Model& m, const VectorX& q, const SimRobotOptions* mujoco) {
  if (mujoco) return std::make_unique<MujocoRobotPlant>(m, q, *mujoco);
  return std::make_unique<OurPlant>(m, q);
}

}  // namespace skinwbc::sim
