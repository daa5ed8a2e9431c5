// §4.3.2's contact force experiments as one law, shared by the direct scenario (MuJoCo in process)
// and skinwbc-controller (over CAN): a chain of joints (the thesis's shoulder pitch, roll and
// elbow) is force-controlled at the contact point, by feedforward (4.4) or by parallel
// force/position control (4.10) with the end-effector on a back-and-forth path; the other joints
// hold their posture by computed torque, τ_h = (M (K_p (q_h - q) - K_d q̇) + h)_h.
// The contact point is where the skin locates the contact, or the end-effector when the skin is
// not used. Nothing allocates after construction.
#pragma once
#include <string>
#include <vector>

#include "skinwbc/control/force_control.hpp"

namespace skinwbc::control {

struct ContactForceLawOptions {
  enum class Law { feedforward, parallel } law = Law::feedforward;
  std::vector<std::string> joints;          // force-controlled (the thesis's: shoulder pitch, roll, elbow); required
  std::string contact_frame, end_effector;  // the skin patch's frame and the hand; required
  Vector3 push_local = Vector3::UnitX();    // feedforward: the robot pushes along this axis of the contact frame
  double force_N = 5;                       // feedforward |f_d| (§4.3.2.1: 5 N); parallel f_N (§4.3.2.2: 3 N)
  double k_d = 0.5;                         // feedforward joint damping
  double amplitude_m = 0.05, period_s = 8;  // parallel: the end-effector goes amplitude_m along `path` and back
  Vector3 path = -Vector3::UnitX();         // parallel: world
  double hold_kp = 100, hold_kd = 20;       // the held joints: 1/s², 1/s
  bool use_skin = true;                     // false: the contact is assumed at the end-effector
  double k_f = 0.5, k_i = 0.02;             // parallel: §4.3.2.2's force gains
  bool fixed_direction = false;             // parallel: f_d along -push (the contact normal), not along the measured f
};

class ContactForceLaw {
 public:
  ContactForceLaw(const model::Model& m, const ContactForceLawOptions& o);
  // Latch the posture and the end-effector's start where the robot is; time restarts.
  void start(model::Data& d, const model::VectorX& q);
  // Where the skin locates the contact (contact frame); kept until the next. Until the skin has
  // seen it, and without the skin, the contact is taken at the end-effector.
  void set_skin_contact(const Vector3& cop_local) { cop_local_ = cop_local, skin_seen_ = true; }
  // τ for the measured contact force f (environment on robot, world). forward_kinematics is run here.
  const model::VectorX& update(model::Data& d, const model::VectorX& q, const model::VectorX& v, const Vector3& f, double dt);
  const Vector3& contact_point() const { return p_c_; }  // world, as the last update used it
  const Vector3& f_d() const { return f_d_; }            // the desired contact force (environment on robot)
  const Vector3& x_d() const { return x_d_; }            // parallel: the end-effector's desired position
  const Vector3& x_hand() const { return x_hand_; }      // the end-effector's position

 private:
  const model::Model& m_;
  ContactForceLawOptions o_;
  int contact_, hand_;
  std::vector<int> controlled_;
  std::vector<bool> is_controlled_;
  ParallelForcePositionControl pc_;
  model::VectorX q_hold_, tau_, a_, th_;
  Vector3 cop_local_ = Vector3::Zero(), p_c_ = Vector3::Zero(), path_ = -Vector3::UnitX();
  bool skin_seen_ = false;
  Vector3 x0_ = Vector3::Zero(), x_d_ = Vector3::Zero(), x_hand_ = Vector3::Zero(), f_d_ = Vector3::Zero();
  double t_ = 0;
};

}  // namespace skinwbc::control
