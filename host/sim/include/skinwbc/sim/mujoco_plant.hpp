// The simulated robot for the scenarios ([scenarios]): MuJoCo 2.2 as the plant, our model as the
// controller's. The plant takes joint torques through the actuator model of §4.3.1 (a first-order
// low-pass, 40 Hz) and applies them as generalized forces; it reports the joint state, the
// contacts on a geom, and an F/T site's wrench through the sensor model (20 Hz low-pass).
// MuJoCo is a simulation and test dependency only: nothing in the controller links it.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "skinwbc/model/model.hpp"

struct mjModel_;
struct mjData_;

namespace skinwbc::sim {

using model::Vector3;
using model::Vector6;
using model::VectorX;

struct PlantOptions {
  double motor_cutoff_hz = 40;  // §4.3.1; <= 0: ideal motors
  double ft_cutoff_hz = 20;     // §4.3.1; <= 0: ideal sensor
};

// A contact on a geom: where (world), and the force on the geom's body (world), normal part.
struct PlantContact {
  Vector3 position = Vector3::Zero();
  Vector3 force = Vector3::Zero();  // the environment's on the robot
  double normal_force = 0;          // >= 0
};

class MujocoPlant {
 public:
  // `mjcf` is the scene's MJCF text; `m` the controller's model, whose joints are matched by name.
  MujocoPlant(const std::string& mjcf, const model::Model& m, PlantOptions o = {});
  ~MujocoPlant();
  MujocoPlant(const MujocoPlant&) = delete;
  MujocoPlant& operator=(const MujocoPlant&) = delete;

  void reset(const VectorX& q, const VectorX& v);
  // One MuJoCo step (its timestep) under the commanded torques of the actuated joints (model
  // order; n = nv - 6 for a floating base, whose q and v follow our conventions).
  void step(const VectorX& tau_cmd);
  // `dt` passes with the robot held still where it is (no step; contacts and F/T as they were).
  void hold(double dt);
  double timestep() const;
  double time() const;
  const VectorX& q() const { return q_; }
  const VectorX& v() const { return v_; }
  const VectorX& tau_applied() const { return tau_; }

  // Contacts between geom `geom` and any other geom, after the last step.
  std::vector<PlantContact> contacts(const std::string& geom) const;
  // The F/T sensor at a site: the force and torque sensors named NAME_force and NAME_torque, in
  // the site frame, as the child's side receives them (low-passed as PlantOptions says).
  Vector6 ft(const std::string& name) const;
  void update_ft(const std::string& name);  // once a step, for the filter
  // The F/T readings of the robot held still by these torques (no step): after reset(), whose
  // MuJoCo state has no torques and so reads the arm falling. Their filters restart there.
  void prime_ft(const VectorX& tau_hold);
  // Turns a geom's collisions on or off (a scene object appearing).
  void set_collides(const std::string& geom, bool on);
  // Moves a world geom (its local z axis along `axis`).
  void place_geom(const std::string& geom, const Vector3& pos, const Vector3& axis);

 private:
  struct Ft {
    std::string name;
    int force_adr = -1, torque_adr = -1;
    Vector6 filtered = Vector6::Zero();
    bool primed = false;
  };
  void read_state();
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  PlantOptions o_;
  std::vector<int> qadr_, vadr_;  // per actuated model joint
  int free_qadr_ = -1, free_vadr_ = -1, base_ = 0;
  VectorX q_, v_, tau_;
  bool tau_primed_ = false;
  std::vector<Ft> fts_;
};

// The MJCF twin's text with additions: `body_geoms` are (body, geom XML) pairs put inside that
// body, `world` goes into the worldbody, `sensors` into a <sensor> block.
std::string edit_mjcf(const std::string& twin, const std::vector<std::pair<std::string, std::string>>& body_geoms, const std::string& world,
                      const std::string& sensors);
std::string read_text(const std::string& path);

}  // namespace skinwbc::sim
