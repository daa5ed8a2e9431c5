// Scenario forearm-force (§4.3.2), direct mode: the robot (base fixed) in MuJoCo, the skin patch
// of its arm (the stance file's forearm: sim::SkinArm) touching an object near the end-effector. Taxel activations
// come from MuJoCo's contact forces on the forearm (a pressure kernel per taxel, 8-bit counts
// with noise); the skin contact detector locates the contact, or the controller assumes the
// end-effector. Controlled: the arm's joints (the thesis's shoulder pitch and roll and elbow);
// the other joints hold their posture.
//   feedforward (§4.3.2.1, (4.4)): 5 N pushed on a fixed rope above the forearm;
//   parallel    (§4.3.2.2, (4.10)): 3 N on a rigid bump while the end-effector moves 5 cm back
//               and forth along x (k_p = 150, k_d = 0.02, k_f = 0.5, k_i = 0.02).
#pragma once
#include <string>
#include <vector>

#include "skinwbc/estimation/skin_geometry.hpp"
#include "skinwbc/model/model.hpp"
#include "skinwbc/model/spatial.hpp"
#include "skinwbc/sim/stance.hpp"

namespace skinwbc::sim {

// The patch's cover as MuJoCo touches it, fitted to the taxels (patch frame): a capsule along the
// axis the taxels' normals turn about, its radius the least-squares circle of their positions
// across it, placed so that its surface passes through the touch taxel, and 2 cm longer than the
// patch at each end (the cover goes on where the taxels stop). The touch taxel faces `side`
// (patch frame; its normal's cosine to `side` within 0.15 of the best) and is the nearest such to
// the patch's middle moved by `shift` (m) along `toward` (patch frame). A flat patch, or fewer
// than 3 taxels, throws std::invalid_argument.
using model::Vector3;

struct SkinCover {
  Vector3 axis = Vector3::UnitZ();  // patch frame, unit
  double radius = 0;
  Vector3 from = Vector3::Zero(), to = Vector3::Zero();  // the capsule's segment, patch frame
  int touch = -1;                                        // the touch taxel's index in the patch
};
SkinCover fit_skin_cover(const estimation::SkinPatch& patch, const Vector3& side, const Vector3& toward = Vector3::Zero(), double shift = 0);

struct ForearmForceOptions {
  enum class Mode { feedforward, parallel } mode = Mode::feedforward;
  bool use_skin = true;
  double duration = 0;                                       // s; 0: 6 s feedforward, 2 cycles of 8 s parallel
  std::string twin;                                          // the fixed-base MJCF twin (ROBOT.xml)
  unsigned seed = 1;                                         // taxel noise
  double motor_cutoff_hz = 40, hold_kp = 100, hold_kd = 20;  // the held joints: 1/s², 1/s
  double k_f = 0.5, k_i = 0.02;                              // parallel: §4.3.2.2's force gains
  bool fixed_direction = false;                              // parallel: f_d along the contact normal, not the measured force
  double force_cutoff_hz = 0;                                // the measured force through a first-order low-pass (an F/T path's; 0: none)
  double force_N = 0;                                        // |f_d| (feedforward) or f_N (parallel); 0: §4.3.2's 5 N and 3 N
  double amplitude_m = 0.05, period_s = 8;                   // parallel: the end-effector's path back and forth
  enum class Object { by_law, rope, bar, tripod } object = Object::by_law;  // by_law: the rope for feedforward, the bar for parallel
  // The arm (required: frame, joints, hand; posture, the other joints at 0) and its patch, in
  // patch.frame (iCub's positions file, say; absent taxels, with no normal, are skipped). No
  // taxels: the generated forearm (estimation::make_forearm_patch) in arm.frame, its cover the
  // generated cylinder (generated_cover_geom); otherwise a cover fitted to the taxels.
  SkinArm arm;
  estimation::SkinPatch patch;
};

struct ForearmTruthRow {
  double t = 0;                                       // s since the law started
  model::Vector3 f_forearm = model::Vector3::Zero();  // the true contact force on the robot, forearm frame
  model::Vector3 x_hand = model::Vector3::Zero();     // world
};
struct ForearmForceResult {
  double force_error_N = 0;          // mean |f - f_d| over the measuring window
  double position_error_cm = 0;      // parallel: mean |x_d - x| of the end-effector
  double localisation_error_mm = 0;  // mean distance from the controller's contact point to the true one
  double mean_force_N = 0;           // mean |f|
  int skin_samples = 0;              // cycles the skin saw the contact
  double max_joint_travel_deg = 0;   // max |q - q0| over every joint
  bool finite = true;
  std::vector<std::array<double, 5>> trace;  // every 10 ms: t, |f|, |f_d|, |x_d - x| (m), localisation (m)
  std::vector<ForearmTruthRow> truth;        // every 10 ms, for score_forearm_force
};

ForearmForceResult run_forearm_force(const model::Model& m, const ForearmForceOptions& o);

// The object's MJCF geoms (the first named "object") for the robot at q0, touching the generated
// patch in `frame` on its cylinder (10 cm from the elbow, on +x): a rope (feedforward), a rigid bar across the forearm with friction
// (parallel), or a tripod's head (Fig. 4.7's irregular object): its pan bar slanted 30 deg across
// the forearm and tilted 10 deg, and a knob 2.5 cm towards the elbow, 4 mm proud of the bar. The
// forearm bears on the knob; sliding back, the knob runs off the patch's hand-side edge and the
// bar takes the contact over, 2.5 cm further along; sliding forth, the knob takes it back.
std::string forearm_force_object(const model::Model& m, const model::VectorX& q0, const std::string& frame, ForearmForceOptions::Object object);
// The generated patch's cover as MuJoCo touches it (geom "forearm_skin", in the patch's frame): a
// capsule on the patch's cylinder, 7 cm either side of its centre.
std::string generated_cover_geom();

// The forearm-force scene's parts for the robot at q0 and `patch`: its cover (geom "forearm_skin",
// in patch.frame) and the object (world geoms, the first "object"). `generated`: the generated
// patch, generated_cover_geom() and forearm_force_object(); otherwise the cover fitted to the
// taxels (fit_skin_cover), the object on the taxel facing up nearest the patch's middle moved
// shift_m towards the elbow (parallel: half its path, so that the contact runs over the patch).
struct ForearmScene {
  std::string cover_geom, object_xml;
  Vector3 push_local = Vector3::UnitX();  // out of the skin at the touch (patch frame)
  Vector3 path = -Vector3::UnitX();       // the hand's path back towards the elbow (world; generated: the patch frame's -x)
  int touch = -1;                         // the touch taxel (fitted covers)
};
ForearmScene forearm_scene(const model::Model& m, const model::VectorX& q0, const estimation::SkinPatch& patch, bool generated,
                           const std::string& hand_frame, ForearmForceOptions::Object object, double shift_m = 0);

// Scoring against the truth, as every mode does it (direct, and hil from the simulator's truth
// CSV): rows every 10 ms from the law's start. Force error: mean |f - f_d| over t >= 1 s, with
// f_d as the law sets it from the true force (feedforward 5 N into the skin, along -push_local, the
// outward normal at the touch in the forearm's frame: the generated patch's +x; parallel 3 N along
// f once |f| > 1.5 N, else along -push_local, or always so with fixed_direction); position error
// (parallel): mean |x_d - x_hand|.
struct ForearmScore {
  double force_error_N = 0, position_error_cm = 0;
  int rows = 0;
};
ForearmScore score_forearm_force(const std::vector<ForearmTruthRow>& rows, bool parallel, double amplitude_m = 0.05, double period_s = 8,
                                 double force_N = 0, bool fixed_direction = false, const Vector3& push_local = Vector3::UnitX());

}  // namespace skinwbc::sim
