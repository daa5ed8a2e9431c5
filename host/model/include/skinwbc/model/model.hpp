// The kinematic tree: an immutable Model and a preallocated Data workspace (Pinocchio's split).
#pragma once
#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <vector>

#include "skinwbc/model/spatial.hpp"

namespace skinwbc::model {

using VectorX = Eigen::VectorXd;
using MatrixX = Eigen::MatrixXd;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Revolute and continuous joints share a type (q is the angle; continuous has no limits).
// The free flyer's q is [x y z qx qy qz qw] (position, unit quaternion of the base in the world) and
// its velocity is [v; w] of the base in the base frame.
enum class JointType { revolute, prismatic, free_flyer };

struct Joint {
  std::string name;
  JointType type = JointType::revolute;
  Vector3 axis = Vector3::UnitZ();  // in the joint frame
  int principal_axis = -1;          // 0/1/2 when axis is +-x/y/z (fast path), else -1
  double axis_sign = 1.0;
  // Rodrigues, for a revolute joint about any axis: R(q) = placement.R (I + sin q [axis]x + (1 - cos q) [axis]x^2).
  Matrix3 R_axis = Matrix3::Zero(), R_axis2 = Matrix3::Zero();  // placement.R [axis]x, placement.R [axis]x^2
  int parent = 0;                                               // parent body (0 = world)
  SE3 placement;                                                // joint frame in the parent body frame, at q = 0
  int idx_q = 0, idx_v = 0, nq = 1, nv = 1;
  int idx_sc = -1;  // a revolute joint: its place in Data::sin_q/cos_q (the sine of axis_sign q on a principal axis, else of q)
  double lower = -1e30, upper = 1e30, velocity_limit = 1e30, effort_limit = 1e30;
};

enum class FrameKind { body, fixed };  // a moving link, or a link (or sensor) merged by a fixed joint

struct Frame {
  std::string name;
  int body = 0;   // the moving body the frame is attached to (0 = world)
  SE3 placement;  // in that body's frame
  FrameKind kind = FrameKind::body;
  // For a fixed-joint frame (an F/T sensor splitting a link): what lies beyond the cut. The inertia
  // of the links merged into `body` below it (in the body frame) and the bodies that hang from them.
  Inertia distal;
  std::vector<int> distal_bodies;
  std::string joint;  // a fixed-joint frame: the URDF's fixed joint that made it (e.g. r_arm_ft_sensor)
  // The frame whose joint's wrench frame_transmitted_wrench reports here: itself for a moving link
  // or a cut with something beyond it; the cut, for a massless leaf welded to a cut's child link
  // (iCub's l_leg_ft on l_hip_3); -1 when no wrench crosses the frame (refused).
  int cut = -1;
};

// A sensor the URDF declares at its top level (iDynTree's <sensor> elements; those inside
// <gazebo> are Gazebo's copies). A force_torque sensor sits on a fixed joint that splits a link:
// `frame` is that joint's child-link frame (the cut) and `joint` the joint's name. An
// accelerometer or gyroscope sits on a link: `frame` is the link's. `placement`: the sensor's
// frame in `frame`'s.
enum class SensorType { force_torque, accelerometer, gyroscope };
struct Sensor {
  std::string name;
  SensorType type = SensorType::force_torque;
  std::string joint;
  int frame = -1;
  SE3 placement;
};

// Body i (1..nbodies) moves with joint i; index 0 is the world.
class Model {
 public:
  std::string name;
  int nq = 0, nv = 0;
  std::vector<Joint> joints;      // [0] is a placeholder for the world
  std::vector<Inertia> inertias;  // per body, in the body frame (fixed children merged)
  std::vector<std::string> body_names;
  std::vector<Frame> frames;
  std::vector<Sensor> sensors;
  std::vector<int> subtree_end;           // bodies i..subtree_end[i]-1 are i's subtree (depth-first order)
  std::vector<int> parents, idx_vs, nvs;  // compact copies of joints[i].parent/idx_v/nv for the hot loops
  std::vector<int> sc_q;                  // the revolute joints' idx_q, by idx_sc
  std::vector<double> sc_sign;            // and the sign their angle takes (axis_sign on a principal axis)
  Vector3 gravity{0, 0, -9.81};

  int nbodies() const { return static_cast<int>(joints.size()) - 1; }
  bool floating() const { return nbodies() > 0 && joints[1].type == JointType::free_flyer; }
  int frame_id(const std::string& n) const;          // throws ModelError when absent
  int body_id(const std::string& n) const;           // throws ModelError when absent
  const Joint& joint(const std::string& n) const;    // throws ModelError when absent
  const Sensor& sensor(const std::string& n) const;  // throws ModelError when absent
  // An F/T sensor by its name (r_arm_ft) or its joint's (r_arm_ft_sensor), as iCub's tools name it
  // both ways; throws ModelError when neither names one.
  const Sensor& ft_sensor(const std::string& name_or_joint) const;
  double total_mass() const;
  VectorX neutral() const;  // q with identity base orientation and zero joints

  // Builder: bodies must be added parent first.
  int add_body(const Joint& j, const Inertia& inertia, const std::string& body_name);
  void add_frame(const Frame& f) { frames.push_back(f); }
  void finalize();  // computes subtree_end; call after the last add_body
};

// Preallocated workspace for every algorithm; sized once from the model.
struct Data {
  explicit Data(const Model& m);

  std::vector<SE3> liMi, oMi;               // body placement in parent / world
  std::vector<double> angle, sin_q, cos_q;  // the revolute joints' signed angles and their sines and cosines (Joint::idx_sc)
  std::vector<Vector6> v, a, f;             // body velocity, acceleration, transmitted wrench (body frame)
  std::vector<InertiaO> Ycrb;               // composite inertias about the world origin (crba)
  std::vector<Matrix6> S;                   // joint motion subspace columns (body frame), nv_i used
  std::vector<double> subtree_mass;
  std::vector<Vector3> subtree_moment;  // sum of m * com over the subtree, world frame
  VectorX tau, nle, g;
  VectorX zero;  // nv zeros, for the algorithms' own calls
  MatrixX M;
  Matrix6X J;     // frame Jacobian (frame_jacobian)
  Matrix3X Jcom;  // COM Jacobian
  Vector3 com = Vector3::Zero();
};

}  // namespace skinwbc::model
