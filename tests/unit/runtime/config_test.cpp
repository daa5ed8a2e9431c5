// The controller configuration: a full example parses; every kind of mistake is an error naming
// the line and the key; references from DDS are validated.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "skinwbc/rt/config.hpp"

using namespace skinwbc::rt;

namespace {
const std::string kGood = R"(robot:
  urdf: humanoid23.urdf
rt:
  rate_hz: 1000
  priority: 80
  mode: sync
buses:
  - interface: vcan0
    boards:
      - {address: 2, type: skin}
      - {address: 3, type: skin}
      - {address: 5, type: ft}
      - {address: 9, type: motor}
ft_sensors:
  - {name: r_arm, frame: r_upper_arm_ft, bus: vcan0, address: 5}
skin:
  - {name: r_forearm, frame: r_forearm, taxels: forearm.txt, bus: vcan0, addresses: [2, 3], threshold: 12}
control:
  solver: tsid
  posture: {kp: 10, kd: 5}
  tasks:
    - {name: wall, type: force_rigid, frame: r_hand, priority: 3}
    - {name: circle, type: frame, frame: l_hand, priority: 2, axes: [x, y, z]}
    - {name: neck, type: frame, frame: neck_base, priority: 1, axes: [x], kp: 20}
    - {name: com, type: com, priority: 0, axes: [x, y]}
safety:
  stale_ft_ms: 3
  safe_mode: zero_torque
  torque_limit: 25
)";

std::string error_of(const std::string& yaml) {
  try {
    parse_config(yaml, "c.yaml", ".", false);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}
std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto k = s.find(from);
  EXPECT_NE(k, std::string::npos) << from;
  return s.replace(k, from.size(), to);
}
}  // namespace

TEST(Config, TheExampleParses) {
  const ControllerConfig c = parse_config(kGood, "c.yaml", "/robot", false);
  EXPECT_EQ(c.urdf, "/robot/humanoid23.urdf");
  EXPECT_EQ(c.rt.mode, LoopMode::sync);
  ASSERT_EQ(c.buses.size(), 1u);
  EXPECT_EQ(c.buses[0].boards.size(), 4u);
  ASSERT_EQ(c.skin.size(), 1u);
  EXPECT_EQ(c.skin[0].addresses, (std::vector<std::uint8_t>{2, 3}));
  EXPECT_EQ(c.skin[0].threshold, 12);
  EXPECT_EQ(c.skin[0].taxels, "/robot/forearm.txt");
  ASSERT_EQ(c.tasks.size(), 4u);
  EXPECT_EQ(c.task("neck")->kp, 20);
  EXPECT_EQ(c.task("neck")->axes, (std::array<bool, 6>{true, false, false, false, false, false}));
  EXPECT_EQ(c.task("wall")->kind, TaskKind::force_rigid);
  EXPECT_EQ(c.safety.safe_mode, SafeMode::zero_torque);
  EXPECT_EQ(c.safety.torque_limit, 25);
}

// control.force_law: parsed with the thesis's defaults, its sensor and patch checked by name.
TEST(Config, ForceLawParsesAndNamesItsErrors) {
  const std::string with = replace(kGood, "control:\n",
                                   "control:\n  force_law: {law: parallel, contact: skin, skin: r_forearm, ft: r_arm, joints: [r_shoulder_pitch, "
                                   "r_shoulder_roll, r_elbow], end_effector: r_hand}\n");
  const ControllerConfig c = parse_config(with, "c.yaml", ".", false);
  EXPECT_TRUE(c.force_law.enabled && c.force_law.parallel && c.force_law.use_skin);
  EXPECT_EQ(c.force_law.force_N, 3);  // §4.3.2.2
  EXPECT_EQ(c.force_law.joints.size(), 3u);
  // No robot's names by default: the joints and the end-effector are the config's; the contact
  // frame is the skin patch's unless named.
  EXPECT_EQ(c.force_law.contact_frame, "r_forearm");
  EXPECT_EQ(c.force_law.end_effector, "r_hand");
  EXPECT_NE(error_of(replace(with, ", end_effector: r_hand}", "}")).find("control.force_law.end_effector: missing"), std::string::npos);
  EXPECT_NE(error_of(replace(with, " joints: [r_shoulder_pitch, r_shoulder_roll, r_elbow],", "")).find("control.force_law.joints: missing"),
            std::string::npos);
  EXPECT_NE(error_of(replace(with, "contact: skin, skin: r_forearm,", "contact: end_effector,")).find("needs the contact frame"), std::string::npos);
  EXPECT_EQ(parse_config(replace(with, "end_effector: r_hand}", "end_effector: r_hand, contact_frame: r_hand}"), "c.yaml", ".", false)
                .force_law.contact_frame,
            "r_hand");
  EXPECT_FALSE(c.force_law.fixed_direction);  // §4.3.2.2: along the measured force
  EXPECT_TRUE(parse_config(replace(with, "end_effector: r_hand}", "end_effector: r_hand, direction: normal}"), "c.yaml", ".", false)
                  .force_law.fixed_direction);
  EXPECT_FALSE(parse_config(kGood, "c.yaml", ".", false).force_law.enabled);
  EXPECT_NE(error_of(replace(with, "ft: r_arm,", "ft: l_arm,")).find("control.force_law.ft: no F/T sensor named 'l_arm'"), std::string::npos);
  EXPECT_NE(error_of(replace(with, "skin: r_forearm,", "skin: chest,")).find("control.force_law.skin: no skin patch named 'chest'"),
            std::string::npos);
  EXPECT_NE(error_of(replace(with, "skin: r_forearm,", "")).find("contact: skin needs the skin patch"), std::string::npos);
  EXPECT_NE(error_of(replace(with, "law: parallel", "law: hybrid")).find("must be one of feedforward, parallel"), std::string::npos);
  const ControllerConfig ee =
      parse_config(replace(with, "contact: skin, skin: r_forearm,", "contact: end_effector, contact_frame: r_forearm,"), "c.yaml", ".", false);
  EXPECT_FALSE(ee.force_law.use_skin);
}

TEST(Config, ErrorsNameTheLineAndTheKey) {
  struct Case {
    std::string from, to, expect;
  };
  const Case cases[] = {
      {"rate_hz: 1000", "rate_hz: 0", "c.yaml:4: rt.rate_hz: must be in [1, 10000], got 0"},
      {"rate_hz: 1000", "rate_hz: fast", "c.yaml:4: rt.rate_hz: expected a number, got 'fast'"},
      {"  priority: 80", "  priorty: 80", "c.yaml:5: rt.priorty: unknown key"},
      {"mode: sync", "mode: lockstep", "c.yaml:6: rt.mode: must be one of periodic, sync, follow, got 'lockstep'"},
      {"{address: 3, type: skin}", "{address: 2, type: skin}", "c.yaml:11: buses[0].boards[1].address: two boards at address 2"},
      {"{address: 9, type: motor}", "{address: 15, type: motor}", "c.yaml:13: buses[0].boards[3].address: must be in [1, 14], got 15"},
      {"{address: 9, type: motor}", "{address: 9, type: servo}", "buses[0].boards[3].type: must be one of skin, ft, motor"},
      {"bus: vcan0, address: 5}", "bus: vcan0, address: 2}", "c.yaml:15: ft_sensors[0].address: board 2 on vcan0 is not of this type"},
      {"bus: vcan0, address: 5}", "bus: can1, address: 5}", "ft_sensors[0].address: no bus 'can1'"},
      {"addresses: [2, 3]", "addresses: [2, 4]", "skin[0].addresses[1]: no board 4 on bus vcan0"},
      // The URDF's sensor or a frame, one of the two; skinGui's layout or the addresses, one of the two.
      {"{name: r_arm, frame: r_upper_arm_ft,", "{name: r_arm, frame: r_upper_arm_ft, sensor: r_arm_ft,",
       "ft_sensors[0]: give the frame or the URDF's sensor"},
      {"{name: r_arm, frame: r_upper_arm_ft,", "{frame: r_upper_arm_ft,", "ft_sensors[0].name: missing (with a frame"},
      {"bus: vcan0, addresses: [2, 3],", "bus: vcan0,", "skin[0]: give the addresses or skinGui's layout"},
      {"  - {name: r_arm, frame: r_upper_arm_ft, bus: vcan0, address: 5}",
       "  - {name: r_arm, frame: r_upper_arm_ft, bus: vcan0, address: 5}\n  - {sensor: r_arm, bus: vcan0, address: 5}",
       "a second F/T sensor named 'r_arm'"},
      {"{name: neck, type: frame", "{name: circle, type: frame", "c.yaml:24: control.tasks[2].name: a second task named 'circle'"},
      {"axes: [x, y]}", "axes: [x, rz]}", "control.tasks[3].axes[1]: this task has linear axes only"},
      {"frame: r_hand, priority: 3}", "frame: r_hand, priority: 2}", "control.tasks[0].priority: a rigid force task needs the top priority alone"},
      {"safe_mode: zero_torque", "safe_mode: off", "safety.safe_mode: must be one of gravity_damping, zero_torque, stand"},
      {"safe_mode: zero_torque", "safe_mode: stand", "safety.safe_mode: stand needs robot.floating_base: true"},
      {"robot:\n  urdf: humanoid23.urdf\n", "robot:\n  floating_base: true\n", "c.yaml:2: robot.urdf: missing"},
      {"  - interface: vcan0", "  - interface: a_very_long_interface0", "buses[0].interface: longer than an interface name can be"},
      {"torque_limit: 25", "torque_limit: [1, 2]", "c.yaml:29: safety.torque_limit: expected a number"},
      {"torque_limit: 25", "torque_limit: .nan", "c.yaml:29: safety.torque_limit: not finite"},
      {"  priority: 80", "  priority: 80.5", "c.yaml:5: rt.priority: expected a whole number, got 80.5"},
      {"  mode: sync", "  mode: sync\n  lock_memory: maybe", "c.yaml:7: rt.lock_memory: expected true or false"},
  };
  for (const auto& c : cases) {
    const std::string e = error_of(replace(kGood, c.from, c.to));
    EXPECT_NE(e.find(c.expect), std::string::npos) << "got: " << e << "\nwanted: " << c.expect;
  }
  EXPECT_NE(error_of("robot: [1, 2").find("c.yaml:1"), std::string::npos);  // not YAML
  EXPECT_NE(error_of("").find("empty configuration"), std::string::npos);
  EXPECT_NE(error_of("- 1\n- 2\n").find("expected a map"), std::string::npos);
}

TEST(Config, MissingFilesAreNamed) {
  try {
    parse_config(kGood, "c.yaml", "/nonexistent", true);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.urdf: no such file: /nonexistent/humanoid23.urdf"), std::string::npos) << e.what();
  }
}

TEST(References, OnlyValidOnesPass) {
  const ControllerConfig c = parse_config(kGood, "c.yaml", ".", false);
  auto ref = [](const char* task, TaskReference::Field f, std::initializer_list<double> v) {
    TaskReference r;
    std::snprintf(r.task, sizeof r.task, "%s", task);
    r.field = f;
    r.count = static_cast<std::uint8_t>(v.size());
    std::copy(v.begin(), v.end(), r.values);
    return r;
  };
  using F = TaskReference::Field;
  EXPECT_FALSE(validate_reference(c, ref("circle", F::position, {0.1, 0.2, 0.3})));
  EXPECT_FALSE(validate_reference(c, ref("neck", F::position, {0.05})));
  EXPECT_FALSE(validate_reference(c, ref("wall", F::force, {10, 0, 0})));
  EXPECT_FALSE(validate_reference(c, ref("neck", F::gains, {20, 8})));
  EXPECT_FALSE(validate_reference(c, ref("com", F::enable, {0})));
  EXPECT_EQ(*validate_reference(c, ref("elbow", F::position, {0})), "unknown task 'elbow'");
  EXPECT_EQ(*validate_reference(c, ref("circle", F::position, {0.1, 0.2})), "'circle' takes 3 values, got 2");
  EXPECT_EQ(*validate_reference(c, ref("circle", F::position, {0.1, std::nan(""), 0})), "value 1 is not finite");
  EXPECT_EQ(*validate_reference(c, ref("circle", F::position, {0.1, 50, 0})), "value 1 = 50 is outside [-10, 10]");
  EXPECT_EQ(*validate_reference(c, ref("wall", F::position, {0, 0, 0})), "'wall' is a force task: set its force");
  EXPECT_EQ(*validate_reference(c, ref("circle", F::force, {0, 0, 0})), "'circle' is not a force task");
  EXPECT_EQ(*validate_reference(c, ref("neck", F::gains, {-1, 5})), "value 0 = -1 is outside [0, 10000]");
  EXPECT_EQ(*validate_reference(c, ref("com", F::enable, {0.5})), "enable takes 0 or 1");
  TaskReference unterminated;
  std::memset(unterminated.task, 'a', sizeof unterminated.task);
  EXPECT_EQ(*validate_reference(c, unterminated), "task name not terminated");
}

TEST(References, FromAMessageAllOrNothing) {
  const ControllerConfig c = parse_config(kGood, "c.yaml", ".", false);
  using F = TaskReference::Field;
  const double p[3] = {0.1, 0.2, 0.3}, v[3] = {0, 0, 0.1}, bad[3] = {0.1, std::nan(""), 0}, kp[1] = {50}, kd[1] = {10}, f[3] = {0, 0, -5};
  ReferenceBatch b;
  ReferenceMessage m;
  m.task = "circle", m.position = p, m.velocity = v, m.kp = kp, m.kd = kd;
  ASSERT_FALSE(references_from_message(c, m, b));
  ASSERT_EQ(b.count, 3);
  EXPECT_EQ(b.items[0].field, F::position);
  EXPECT_EQ(b.items[0].values[2], 0.3);
  EXPECT_EQ(b.items[1].field, F::velocity);
  EXPECT_EQ(b.items[2].field, F::gains);
  EXPECT_EQ(b.items[2].values[1], 10);
  EXPECT_STREQ(b.items[2].task, "circle");
  // One bad value: nothing passes.
  m.velocity = bad;
  EXPECT_EQ(*references_from_message(c, m, b), "value 1 is not finite");
  EXPECT_EQ(b.count, 0);
  // A force task's set point is its force.
  ReferenceMessage w;
  w.task = "wall", w.position = f;
  ASSERT_FALSE(references_from_message(c, w, b));
  EXPECT_EQ(b.items[0].field, F::force);
  ReferenceMessage e;
  e.task = "com", e.action = 2;
  ASSERT_FALSE(references_from_message(c, e, b));
  EXPECT_EQ(b.items[0].field, F::enable);
  EXPECT_EQ(b.items[0].values[0], 0);
  e.position = p;
  EXPECT_EQ(*references_from_message(c, e, b), "enable/disable carries no values");
  e = ReferenceMessage{};
  e.task = "com", e.action = 7;
  EXPECT_EQ(*references_from_message(c, e, b), "unknown action 7 (0 set, 1 enable, 2 disable)");
  e.action = 0;
  EXPECT_EQ(*references_from_message(c, e, b), "nothing to set");
  e.kp = kp;
  EXPECT_EQ(*references_from_message(c, e, b), "gains: one kp and one kd, or neither");
  e = ReferenceMessage{};
  e.task = "a_task_name_that_is_far_too_long_to_fit";
  e.position = p;
  EXPECT_EQ(*references_from_message(c, e, b), "task name longer than 31 characters");
  e.task = "nobody";
  EXPECT_EQ(*references_from_message(c, e, b), "unknown task 'nobody'");
}

std::string read_file(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// control.floating and control.script (host/sim/scenarios/controllers/controller-wall-push.yaml and its errors).
TEST(Config, FloatingAndScriptParseAndNameTheirErrors) {
  const ControllerConfig c = load_config(SKINWBC_SCENARIOS_DIR "/controllers/controller-wall-push.yaml");
  ASSERT_TRUE(c.floating_base);
  EXPECT_EQ(c.floating.anchor, "l_sole");
  ASSERT_EQ(c.floating.contacts.size(), 3u);
  EXPECT_TRUE(c.floating.contacts[0].support);
  EXPECT_EQ(c.floating.contacts[0].corners.size(), 4u);
  EXPECT_FALSE(c.floating.contacts[2].support);
  EXPECT_TRUE(c.floating.contacts[2].axes[1] && !c.floating.contacts[2].axes[0]);
  ASSERT_EQ(c.script.size(), 3u);
  EXPECT_EQ(c.script[0].contact, "r_hand");
  EXPECT_EQ(c.script[0].values, std::vector<double>{-20});
  EXPECT_EQ(c.script[1].values, (std::vector<double>{0, -0.03}));
  const std::string text = read_file(SKINWBC_SCENARIOS_DIR "/controllers/controller-wall-push.yaml");
  auto err = [&](const std::string& from, const std::string& to) { return error_of(replace(text, from, to)); };
  EXPECT_NE(err("  floating_base: true\n", "").find("control.floating: needs robot.floating_base: true"), std::string::npos);
  EXPECT_NE(err("{at_s: 0.5, contact: r_hand,", "{at_s: 0.5, contact: l_sole,").find("'l_sole' is a support"), std::string::npos);
  EXPECT_NE(err("task: com_xy, offset: [0, -0.03]", "task: com_z, offset: [0, -0.03]").find("no task named 'com_z'"), std::string::npos);
  EXPECT_NE(err("offset: [0, -0.03]", "offset: [-0.03]").find("expected 2 values"), std::string::npos);
  EXPECT_NE(err("offset: [0, 0], filter_s: 1.5", "offset: [0, 0], filter_s: 2").find("one filter_s per target"), std::string::npos);
  EXPECT_NE(err("{name: r_hand, frame: r_hand, axes: [y], mode: force}", "{name: r_hand, frame: r_hand, axes: [y], mode: push}")
                .find("must be one of support, force"),
            std::string::npos);
  EXPECT_NE(err("{at_s: 0.5, contact: r_hand,", "{at_s: 0.5, task: com_xy, contact: r_hand,").find("names a task or a contact"), std::string::npos);
  // Without an anchor, the first support's frame holds the base estimate; without a support, a clear error.
  EXPECT_EQ(parse_config(replace(text, "    anchor: l_sole\n", ""), "c.yaml", SKINWBC_SCENARIOS_DIR "/controllers", false).floating.anchor, "l_sole");
  EXPECT_EQ(
      parse_config(replace(replace(text, "    anchor: l_sole\n", ""), "frame: l_sole\n        axes: [x, y, z, rx, ry, rz]\n        mode: support",
                           "frame: l_sole\n        axes: [x, y, z, rx, ry, rz]\n        mode: force"),
                   "c.yaml", SKINWBC_SCENARIOS_DIR "/controllers", false)
          .floating.anchor,
      "r_sole");
}

TEST(Config, SupportSwitchesParseInTimeOrderAndNameTheirErrors) {
  const ControllerConfig c = load_config(SKINWBC_SCENARIOS_DIR "/controllers/controller-switch-support.yaml");
  ASSERT_EQ(c.script.size(), 4u);
  EXPECT_TRUE(c.floating.inequalities);
  EXPECT_EQ(c.script[1].contact, "r_sole");
  EXPECT_EQ(c.script[1].switch_kind, ScriptStep::Switch::release);
  EXPECT_DOUBLE_EQ(c.script[1].switch_s, 2.0);
  EXPECT_EQ(c.script[2].switch_kind, ScriptStep::Switch::engage);
  EXPECT_TRUE(c.script[2].values.empty());
  const std::string text = read_file(SKINWBC_SCENARIOS_DIR "/controllers/controller-switch-support.yaml");
  auto err = [&](const std::string& from, const std::string& to) { return error_of(replace(text, from, to)); };
  EXPECT_NE(
      err("{at_s: 4.0, contact: r_sole, release_s: 2.0}", "{at_s: 4.0, contact: r_sole, engage_s: 2.0}").find("is a support then: release it first"),
      std::string::npos);
  EXPECT_NE(err("{at_s: 6.0, contact: r_sole, engage_s: 2.0}", "{at_s: 6.0, contact: r_sole, release_s: 2.0}").find("is not a support then"),
            std::string::npos);
  EXPECT_NE(err("{at_s: 6.0, contact: r_sole, engage_s: 2.0}", "{at_s: 3.0, contact: r_sole, engage_s: 2.0}").find("is a support then"),
            std::string::npos);
  EXPECT_NE(err("{at_s: 4.0, contact: r_sole, release_s: 2.0}", "{at_s: 4.0, contact: r_sole, release_s: 2.0, engage_s: 1}").find("one of them"),
            std::string::npos);
  EXPECT_NE(err("{at_s: 4.0, contact: r_sole, release_s: 2.0}", "{at_s: 4.0, task: com_xy, release_s: 2.0}").find("switches a contact, not a task"),
            std::string::npos);
  EXPECT_NE(
      err("{at_s: 4.0, contact: r_sole, release_s: 2.0}", "{at_s: 4.0, contact: r_sole, release_s: 2.0, force: [1]}").find("a switch takes no force"),
      std::string::npos);
  EXPECT_NE(err("{at_s: 4.0, contact: r_sole, release_s: 2.0}", "{at_s: 4.0, contact: r_foot, release_s: 2.0}").find("no contact named 'r_foot'"),
            std::string::npos);
  EXPECT_NE(err("{at_s: 4.0, contact: r_sole, release_s: 2.0}", "{at_s: 4.0, contact: r_sole, release_s: -1}").find("release_s"), std::string::npos);
  // The anchor's sole carries the base estimate (leg odometry): it is not released.
  EXPECT_NE(err("{at_s: 4.0, contact: r_sole, release_s: 2.0}", "{at_s: 4.0, contact: l_sole, release_s: 2.0}").find("holds the base estimate"),
            std::string::npos);
  // A force-controlled contact does not switch.
  const std::string wall = read_file(SKINWBC_SCENARIOS_DIR "/controllers/controller-wall-push.yaml");
  EXPECT_NE(error_of(replace(wall, "{at_s: 0.5, contact: r_hand, force: [-20], filter_s: 1.0}", "{at_s: 0.5, contact: r_hand, release_s: 1}"))
                .find("only a support switches"),
            std::string::npos);
}
