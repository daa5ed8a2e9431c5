// The controller's one configuration file (YAML): the robot, its buses and boards, the F/T sensors
// and skin patches, the task set, the real-time and safety settings. Every error names the file,
// the line and the key; unknown keys are errors (a typo never silently falls back to a default).
// The model and the skin files complete it: runtime::bind_to_model resolves an F/T sensor named by
// the URDF (`sensor:`) to its frame, a skin patch's boards from skinGui's .ini (`layout:`), and
// checks every frame against the model.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "skinwbc/proto/message_constants.hpp"

namespace skinwbc::rt {

struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class LoopMode { periodic, sync, follow };  // follow: lock step on an outside SYNC master (the simulator)
// stand (a floating base only): the floating controller keeps running with its references frozen
// where safe mode began (control.script paused), so that a standing humanoid stays up.
enum class SafeMode { gravity_damping, zero_torque, stand };
enum class SolverKind { tsid, uf, wbcf };
enum class TaskKind { frame, com, force_rigid, force_soft };

struct BoardConfig {
  std::uint8_t address = 0;
  proto::BoardType kind = proto::BoardType::skin;
};
struct BusConfig {
  std::string interface;
  bool fd = false;
  std::vector<BoardConfig> boards;
};
struct FtSensorConfig {
  std::string name, frame, bus;
  std::string sensor;  // the URDF's <sensor> (its name or its joint's), in place of frame: bound to the model
  std::uint8_t address = 0;
  std::array<double, 6> full_scale = {100, 100, 100, 100, 100, 100};  // N, N m: the board's Q15 full scale
};
struct SkinPatchConfig {
  std::string name, frame, taxels, bus;  // taxels: a taxel file (ours or iCub's positions file), resolved against the config's folder
  std::string layout;                    // skinGui's .ini, in place of addresses: its cardid are the boards (bound to the model)
  std::vector<std::uint8_t> addresses;
  int threshold = 10;
  double cluster_radius = 0.012;
};
struct TaskConfig {
  std::string name, frame;
  TaskKind kind = TaskKind::frame;
  int priority = 0;
  std::array<bool, 6> axes = {true, true, true, false, false, false};
  double kp = 10, kd = 5, k_s = 1e3;
};
// control.force_law: §4.3.2's contact force control (control::ContactForceLaw) in place of the
// task solver. The skin patch locates the contact (or the end-effector is assumed); the F/T
// sensor whose sub-chain holds it measures its force.
struct ForceLawConfig {
  bool enabled = false;
  bool parallel = false;                        // law: feedforward (4.4) or parallel (4.10)
  bool use_skin = true;                         // contact: skin or end_effector
  std::string skin, ft;                         // the patch and the sensor, by name
  std::vector<std::string> joints;              // force-controlled (the thesis's shoulder pitch, roll and elbow)
  std::string contact_frame, end_effector;      // contact_frame: the skin patch's unless named
  std::array<double, 3> push_axis = {1, 0, 0};  // contact frame
  double force_N = 5, k_d = 0.5, amplitude_m = 0.05, period_s = 8, hold_kp = 100, hold_kd = 20;
  double k_f = 0.5, k_i = 0.02;  // parallel: §4.3.2.2's force gains
  bool fixed_direction = false;  // parallel direction: normal (along -push_axis) or measured (f/|f|, §4.3.2.2)
};
// control.floating (robot.floating_base: true): chapter 6's FloatingTsid. Its contacts (supports
// or force-controlled, §6.3); the base from the joints, with the `anchor` frame (a sole) held at
// anchor_position in the world, level and turned by anchor_yaw about the world's z (leg odometry:
// estimation::AnchoredBase).
struct ContactConfig {
  std::string name, frame;
  std::array<bool, 6> axes{};                  // world axes [x y z rx ry rz]
  bool support = true;                         // mode: support, or force (f* from control.script, else 0)
  std::vector<std::array<double, 3>> corners;  // a support's corners in its frame (the QP's friction cones)
  double mu = 0.5;
};
struct FloatingConfig {
  std::string anchor;  // the first support's frame unless named
  std::array<double, 3> anchor_position = {0, 0, 0};
  double anchor_yaw = 0;  // rad (iCub's soles face its root link's -x: pi, for the world in the root link's axes)
  std::vector<ContactConfig> contacts;
  bool inequalities = false;  // FloatingTsid's QP (§6.5.1)
};
// control.script: references against time from the start of normal control, each through a
// minimum-jerk filter (§5.6.2) of filter_s: a task's position `offset` from where it was latched
// (on its linear axes), or a contact's force (on its axes; robot on the environment).
// Or a contact's switch (§6.4.5): `release_s` turns a support into a force-controlled contact
// whose force goes to zero in that time; `engage_s` ramps a released contact's force to what it
// would carry as a support, then makes it one.
struct ScriptStep {
  double at_s = 0, filter_s = 1;
  std::string task, contact;  // one of the two
  std::vector<double> values;
  enum class Switch { none, release, engage } switch_kind = Switch::none;
  double switch_s = 0;  // the ramp's duration
};
struct SafetyConfig {
  double stale_ft_ms = 3, stale_board_ms = 50;
  SafeMode safe_mode = SafeMode::gravity_damping;
  double damping = 1.0;                                // N m s/rad, in safe mode
  double torque_limit = 30, torque_rate_limit = 3000;  // N m, N m/s
  double motor_watchdog_ms = 50;
};
struct RtConfig {
  double rate_hz = 1000;
  int priority = 80, cpu = -1;
  bool lock_memory = true;
  LoopMode mode = LoopMode::periodic;
  // Lock step: how long a cycle waits for every motor board's answer to its SYNC (a slow plant,
  // e.g. MuJoCo in UML, takes tens of ms); past it the cycle runs on what it has.
  double sync_timeout_ms = 20;  // below safety.motor_watchdog_ms (a config error otherwise)
};
struct DdsConfig {
  bool enabled = true;
  int domain = 0;
  double rate_hz = 100;  // publishing rate of the streams (the loop's latest sample each time)
};
struct ControllerConfig {
  std::string path;  // the file it came from
  std::string urdf;  // resolved
  bool floating_base = false;
  RtConfig rt;
  std::vector<BusConfig> buses;
  std::vector<FtSensorConfig> ft_sensors;
  std::vector<SkinPatchConfig> skin;
  SolverKind solver = SolverKind::tsid;
  std::vector<TaskConfig> tasks;
  double posture_kp = 10, posture_kd = 5;
  ForceLawConfig force_law;
  FloatingConfig floating;
  std::vector<ScriptStep> script;
  SafetyConfig safety;
  DdsConfig dds;
  const TaskConfig* task(const std::string& name) const;
};

// Parses and validates. `origin` names the text in errors; relative paths resolve against
// `base_dir`; with check_files, the URDF and taxel files must exist.
ControllerConfig parse_config(const std::string& yaml, const std::string& origin, const std::string& base_dir = ".", bool check_files = true);
ControllerConfig load_config(const std::string& path);

// A task reference from outside (DDS): checked before it can reach the loop.
struct TaskReference {
  enum class Field : std::uint8_t { position, velocity, acceleration, gains, force, enable };
  char task[32] = {};
  Field field = Field::position;
  std::uint8_t count = 0;  // values used
  double values[6] = {};
};
// nullopt when acceptable, else why not: unknown task, wrong count for the task, not finite, or
// out of range (|x| <= 10 m, |v| <= 10 m/s, |a| <= 100 m/s², gains 0..1e4, |f| <= 500 N).
std::optional<std::string> validate_reference(const ControllerConfig& c, const TaskReference& r);

// A task reference message (the DDS TaskReference topic) without its transport. action: 0 set,
// 1 enable, 2 disable. A set carries any of position (a force task: its force), velocity,
// acceleration, and one kp with one kd.
struct ReferenceMessage {
  std::string_view task;
  std::uint8_t action = 0;
  std::span<const double> position, velocity, acceleration, kp, kd;
};
struct ReferenceBatch {
  int count = 0;
  std::array<TaskReference, 4> items{};
};
// The references a message makes, each validated: all of them, or none and why.
std::optional<std::string> references_from_message(const ControllerConfig& c, const ReferenceMessage& m, ReferenceBatch& out);

}  // namespace skinwbc::rt
