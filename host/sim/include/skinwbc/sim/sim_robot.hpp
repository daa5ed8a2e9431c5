// The simulated robot the HIL bench drives ([scenarios] §1): the MuJoCo plant in a scene, the
// sensor physics written to the posix boards' shared-memory channel, and the ground truth to CSV.
// Scenes: "empty" (the robot alone), "forearm-press" (a rigid bar pressed `press_depth` into the
// generated forearm patch at its centre; the F/T site "ft" on the arm's F/T frame), "forearm-rope",
// "forearm-bar" and "forearm-tripod" (forearm-force's objects, sim::forearm_scene: on a real
// patch's fitted cover with skin_taxels), "wall-push" (the floating robot
// standing, its hand on a wall: chapter 6's Test 3; no sensor physics, the truth is the COM and
// the wall's force), "stand". The arm (its patch's frame, hand and F/T frame) and the soles come
// from the stance (ROBOT.stance.yaml); a scene whose arm or soles the stance lacks is refused.
#pragma once
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "skinwbc/sim/mujoco_plant.hpp"
#include "skinwbc/sim/sensors.hpp"
#include "skinwbc/sim/stance.hpp"

namespace skinwbc::sim {

struct SimRobotOptions {
  std::string twin;                     // the MJCF twin (the floating one for wall-push)
  Stance stance;                        // the robot's arm with the skin, soles and wall hand (ROBOT.stance.yaml)
  std::string scene = "forearm-press";  // empty, forearm-press, forearm-rope, forearm-bar, forearm-tripod; floating: wall-push, stand
  double press_depth = 0.003;           // m
  double press_at = 0.5;                // s: the bar arrives then, at the forearm (after the skin baselines and the F/T tare)
  std::string sensors;                  // shared-memory channel name; empty: none
  // The forearm's patch: a positions file (iCub's skinGui format; its taxels in the stance's
  // forearm frame, the cover fitted to them) or, empty, the generated forearm patch and cylinder.
  std::string skin_taxels;
  // The skin boards whose readings are written: taxel slot s on skin_boards[s / 192] (16
  // triangles of 12 a board, as skinGui's .ini lists them); empty: none.
  std::vector<int> skin_boards;
  int ft_board = -1;  // the F/T board's address (-1: none)
  std::string truth;  // CSV of the ground truth every 10 ms; empty: none
  PlantOptions plant;
};

class SimRobot {
 public:
  SimRobot(const model::Model& m, const VectorX& q0, const SimRobotOptions& o);
  // 1 ms under the commanded torques (MuJoCo substeps), then the sensors and the truth. The
  // sensor readings carry `sync_cycle` (lock step: the SYNC this step answers), or when 0 the step count.
  void step(const VectorX& tau, std::uint32_t sync_cycle = 0);
  // 1 ms with the robot held still where it is (MujocoPlant::hold), then the sensors and the truth.
  void hold(std::uint32_t sync_cycle = 0);
  const VectorX& q() const { return plant_.q(); }
  const VectorX& v() const { return plant_.v(); }
  double time() const { return plant_.time(); }
  // The true contact on the forearm (world; force on the robot), after the last step.
  Vector3 contact_position() const { return p_; }
  Vector3 contact_force() const { return f_; }

 private:
  void observe(std::uint32_t sync_cycle);  // the sensors and the truth after a period
  void write_skin(simshm::Reading& r);
  const model::Model& m_;
  model::Data d_;
  SimRobotOptions o_;
  estimation::SkinPatch patch_;  // the forearm's (read once: the scene's cover is fitted to it)
  MujocoPlant plant_;
  SkinModel skin_;
  FtModel ft_;
  std::unique_ptr<SensorWriter> writer_;
  std::ofstream truth_;
  std::uint32_t cycle_ = 0;
  Vector3 p_ = Vector3::Zero(), f_ = Vector3::Zero();
  std::vector<std::uint16_t> raw_;
  int forearm_ = -1, hand_ = -1;
  bool has_object_ = false, pressed_ = false, wall_ = false, stand_ = false;
};

// The forearm's patch: o.skin_taxels' positions file, or the generated one (no forearm: empty).
estimation::SkinPatch forearm_patch(const SimRobotOptions& o);
// The scene's MJCF for the robot at q0, the forearm's cover fitted to `patch` (forearm_patch(o)).
std::string build_scene(const model::Model& m, const VectorX& q0, const SimRobotOptions& o, const estimation::SkinPatch& patch);

}  // namespace skinwbc::sim
