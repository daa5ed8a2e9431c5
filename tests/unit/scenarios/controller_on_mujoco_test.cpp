// skinwbc-controller's cycle (runtime::ControlLoop) closed on MuJoCo without a bus: the joint states
// go in as the motor boards' frames (their quantisation), the torque frames come out decoded, as
// skinwbc-motor-sim applies them. wall-push (host/sim/scenarios/controllers/controller-wall-push.yaml): the base comes
// from the joints only, and the run must score as direct mode's (run_wall_push_mujoco) does.
#include <gtest/gtest.h>

#include <cmath>

#include "../count_allocations.hpp"
#include "skinwbc/runtime/control_loop.hpp"
#include "skinwbc/sim/floating_experiments.hpp"
#include "skinwbc/control/trajectory.hpp"
#include "skinwbc/model/urdf.hpp"
#include "skinwbc/sim/floating_scenarios.hpp"
#include "skinwbc/sim/mujoco_plant.hpp"

using namespace skinwbc;

namespace {
const sim::Stance& humanoid_stance() {
  static const sim::Stance s = sim::stance_for(SKINWBC_ROBOTS_DIR "/humanoid23.urdf");  // humanoid23.stance.yaml
  return s;
}
// The motor boards' frames of cycle k at the plant's state (joints only).
// Every motor board's states for cycle k, but board `silent`'s (-1: none).
void feed(runtime::ControlLoop& loop, const model::VectorX& q, const model::VectorX& v, int nq0, int nv0, int nj, std::uint32_t k, std::int64_t t,
          int silent = -1) {
  auto& hub = loop.hub();
  for (int b = 0; b < static_cast<int>(hub.motors().size()); ++b) {
    if (b == silent) continue;
    proto::JointPosition p;
    proto::JointVelocity w;
    proto::JointTorque tq;
    p.cycle = w.cycle = tq.cycle = static_cast<std::uint8_t>(k);
    for (int j = 0; j < 3; ++j) {
      const int i = 3 * b + j;
      if (i >= nj) continue;
      p.value[static_cast<std::size_t>(j)] = static_cast<std::int16_t>(std::lround(q[nq0 + i] / 1e-4));
      w.value[static_cast<std::size_t>(j)] = static_cast<std::int16_t>(std::lround(v[nv0 + i] / 1e-3));
      p.valid_mask = w.valid_mask = tq.valid_mask = static_cast<std::uint8_t>(p.valid_mask | (1u << j));
    }
    hub.on_frame(0, *proto::encode(p, hub.motor_address(b)), t);
    hub.on_frame(0, *proto::encode(w, hub.motor_address(b)), t);
    hub.on_frame(0, *proto::encode(tq, hub.motor_address(b)), t);
  }
}
// The cycle's torque frames, decoded as skinwbc-motor-sim applies them (0.01 N m).
void read_torques(const runtime::ControlLoop& loop, int nj, model::VectorX& tau) {
  for (std::size_t b = 0; b < loop.frames().size(); ++b) {
    const auto c = proto::decode<proto::TorqueCommand>(loop.frames()[b]);
    ASSERT_TRUE(c);
    for (int j = 0; j < 3; ++j)
      if (3 * static_cast<int>(b) + j < nj) tau[3 * static_cast<int>(b) + j] = c->msg.torque[static_cast<std::size_t>(j)] * 1e-2;
  }
}
}  // namespace

TEST(ControllerOnMujoco, WallPushWithTheBaseFromTheJointsScoresAsDirectMode) {
  const rt::ControllerConfig cfg = rt::load_config(SKINWBC_SCENARIOS_DIR "/controllers/controller-wall-push.yaml");
  model::UrdfOptions uo;
  uo.floating_base = true;
  const model::Model m = model::model_from_urdf_file(cfg.urdf, uo);
  const int nj = m.nv - 6;
  const model::VectorX q0 = sim::standing_posture(m, humanoid_stance(), 0, true);
  sim::PlantOptions po;
  po.motor_cutoff_hz = 0, po.ft_cutoff_hz = 0;
  sim::MujocoPlant plant(sim::wall_push_scene(m, SKINWBC_ROBOTS_DIR "/humanoid23_floating.xml", q0, humanoid_stance()), m, po);
  plant.reset(q0, model::VectorX::Zero(m.nv));
  runtime::ControlLoop loop(cfg, m);
  std::vector<sim::WallPushTruthRow> rows, est_rows;
  model::Data d(m);
  model::VectorX tau = model::VectorX::Zero(nj);
  double worst_base = 0;
  for (std::uint32_t k = 0; k < 9000; ++k) {
    const std::int64_t t = static_cast<std::int64_t>(k) * 1'000'000;
    feed(loop, plant.q(), plant.v(), 7, 6, nj, k, t);
    loop.step(t);
    ASSERT_EQ(loop.state(), rt::LoopState::normal) << "cycle " << k;
    ASSERT_NO_FATAL_FAILURE(read_torques(loop, nj, tau));
    worst_base = std::max(worst_base, (loop.q_model().head<3>() - plant.q().head<3>()).norm());
    plant.step(tau), plant.step(tau);  // 2 x 0.5 ms
    ASSERT_TRUE(plant.q().allFinite());
    if ((k + 1) % 10 == 0) {
      double f = 0;
      for (const auto& c : plant.contacts("hand")) f -= c.force.y();
      model::forward_kinematics(m, d, plant.q());
      rows.push_back({(k + 1) * 1e-3, model::center_of_mass(m, d), f});
      model::forward_kinematics(m, d, loop.q_model());  // the controller's own view
      est_rows.push_back({k * 1e-3, model::center_of_mass(m, d), f});
    }
  }
  const sim::WallPushScore s = sim::score_wall_push(rows);
  const double est_com = sim::score_wall_push(est_rows).com_rmse_mm;
  sim::FloatingOptions o;
  o.stance = humanoid_stance();
  const auto direct = sim::run_wall_push_mujoco(m, SKINWBC_ROBOTS_DIR "/humanoid23_floating.xml", o);
  const double df = direct.metrics.at("force_rmse_N"), dc = direct.metrics.at("com_rmse_mm");
  std::printf(
      "controller on MuJoCo: force RMSE %.4f N, COM RMSE %.3f mm (its estimate's %.3f mm), final %.2f N, base error up to %.2f mm; direct %.4f N, %.3f mm\n",
      s.force_rmse_N, s.com_rmse_mm, est_com, s.final_force_N, 1e3 * worst_base, df, dc);
  EXPECT_LT(worst_base, 0.005);            // the soles sink and tilt in MuJoCo's soft ground: leg odometry's error
  EXPECT_NEAR(s.final_force_N, -20, 0.5);  // the robot on the wall, -y
  // docs/results.md: the tolerances of the joints-only controller against direct mode (true base).
  EXPECT_LT(std::abs(s.force_rmse_N - df), 0.05);
  EXPECT_LT(std::abs(s.com_rmse_mm - dc), 3.0);
}

// Safe mode on the floating base: wall-push's humanoid under normal control for 1 s (the script
// has not begun to push), then an F/T sensor falls silent and the controller stays in safe mode
// for 3 s. `stand` (the floating controller on, its references frozen) keeps it up;
// `gravity_damping` (the joints' gravity torques with the base held) lets it fall. Oracle:
// MuJoCo's dynamics: the base's height and the COM's travel over those 3 s.
TEST(ControllerOnMujoco, SafeModeStandKeepsTheHumanoidUpWhereGravityDampingFalls) {
  model::UrdfOptions uo;
  uo.floating_base = true;
  rt::ControllerConfig base_cfg = rt::load_config(SKINWBC_SCENARIOS_DIR "/controllers/controller-wall-push.yaml");
  const model::Model m = model::model_from_urdf_file(base_cfg.urdf, uo);
  const int nj = m.nv - 6;
  const model::VectorX q0 = sim::standing_posture(m, humanoid_stance(), 0, true);
  base_cfg.buses[0].boards.push_back({5, proto::BoardType::ft});
  rt::FtSensorConfig silent;
  silent.name = "r_arm", silent.frame = "r_upper_arm_ft", silent.bus = base_cfg.buses[0].interface, silent.address = 5;
  base_cfg.ft_sensors.push_back(silent);
  base_cfg.safety.stale_ft_ms = 5;
  struct Outcome {
    double base_drop_m = 0, com_travel_m = 0;
  };
  auto run = [&](rt::SafeMode mode) {
    rt::ControllerConfig cfg = base_cfg;
    cfg.safety.safe_mode = mode;
    sim::PlantOptions po;
    po.motor_cutoff_hz = 0, po.ft_cutoff_hz = 0;
    sim::MujocoPlant plant(sim::wall_push_scene(m, SKINWBC_ROBOTS_DIR "/humanoid23_floating.xml", q0, humanoid_stance()), m, po);
    plant.reset(q0, model::VectorX::Zero(m.nv));
    runtime::ControlLoop loop(cfg, m);
    model::Data d(m);
    model::VectorX tau = model::VectorX::Zero(nj);
    Outcome o;
    double z_safe = 0;
    Eigen::Vector3d com_safe = Eigen::Vector3d::Zero();
    for (std::uint32_t k = 0; k < 4000; ++k) {
      const std::int64_t t = static_cast<std::int64_t>(k) * 1'000'000;
      feed(loop, plant.q(), plant.v(), 7, 6, nj, k, t);
      if (k < 1000) {  // the F/T sensor's samples (their values unused), then silence
        proto::FtForce f;
        proto::FtTorque tq;
        f.seq = tq.seq = static_cast<std::uint8_t>(k);
        loop.hub().on_frame(0, *proto::encode(f, 5), t);
        loop.hub().on_frame(0, *proto::encode(tq, 5), t);
      }
      loop.step(t);
      if (k >= 1 && k < 1000) EXPECT_EQ(loop.state(), rt::LoopState::normal) << k;
      if (k >= 1010) EXPECT_EQ(loop.state(), rt::LoopState::safe) << k;
      read_torques(loop, nj, tau);
      plant.step(tau), plant.step(tau);
      model::forward_kinematics(m, d, plant.q());
      const Eigen::Vector3d com = model::center_of_mass(m, d);
      if (k == 999) z_safe = plant.q()[2], com_safe = com;
      if (k < 1000) continue;
      o.base_drop_m = std::max(o.base_drop_m, z_safe - plant.q()[2]);
      o.com_travel_m = std::max(o.com_travel_m, (com - com_safe).norm());
    }
    return o;
  };
  const Outcome stand = run(rt::SafeMode::stand), gd = run(rt::SafeMode::gravity_damping);
  std::printf(
      "3 s of safe mode after 1 s of control: stand: base down %.2f mm, COM moved %.2f mm; gravity_damping: base down %.0f mm, COM moved %.0f mm\n",
      1e3 * stand.base_drop_m, 1e3 * stand.com_travel_m, 1e3 * gd.base_drop_m, 1e3 * gd.com_travel_m);
  EXPECT_LT(stand.base_drop_m, 0.005);
  EXPECT_LT(stand.com_travel_m, 0.005);
  EXPECT_GT(gd.base_drop_m, 0.10);  // it falls: the case stand is for
}

// Test 4's bench without the bus: controller-switch-support.yaml's ControlLoop on MuJoCo's ground
// (the floating humanoid standing), and the ground's normal force on the right sole.
struct SwitchSupportBench {
  rt::ControllerConfig cfg = rt::load_config(SKINWBC_SCENARIOS_DIR "/controllers/controller-switch-support.yaml");
  model::Model m = model::model_from_urdf_file(cfg.urdf, [] {
    model::UrdfOptions uo;
    uo.floating_base = true;
    return uo;
  }());
  int nj = m.nv - 6;
  model::VectorX q0 = sim::standing_posture(m, humanoid_stance());
  sim::MujocoPlant plant{sim::stand_scene(SKINWBC_ROBOTS_DIR "/humanoid23_floating.xml", humanoid_stance()), m, [] {
                           sim::PlantOptions po;
                           po.motor_cutoff_hz = 0, po.ft_cutoff_hz = 0;
                           return po;
                         }()};
  runtime::ControlLoop loop{cfg, m};
  SwitchSupportBench() { plant.reset(q0, model::VectorX::Zero(m.nv)); }
  double right_force() const {
    double f = 0;
    for (const auto& c : plant.contacts(sim::kRightSoleGeom)) f += c.normal_force;
    return f;
  }
};

// Test 4 (§6.4.5) from the controller's script (host/sim/scenarios/controllers/controller-switch-support.yaml): the COM
// over the left foot, the right foot released at 4 s and engaged again at 6 s, on MuJoCo's ground,
// with the base from the joints. Oracle: MuJoCo's contact forces on the right sole (about zero
// once released, a support's share again after the engage), the robot's height, and the COM
// against the script's reference (2x the thesis's 3 mm). The switching cycles allocate nothing.
TEST(ControllerOnMujoco, TheScriptSwitchesTheSupportingLeg) {
  SwitchSupportBench b;
  const rt::ControllerConfig& cfg = b.cfg;
  const model::Model& m = b.m;
  const int nj = b.nj;
  const model::VectorX& q0 = b.q0;
  sim::MujocoPlant& plant = b.plant;
  runtime::ControlLoop& loop = b.loop;
  auto right_force = [&] { return b.right_force(); };
  model::Data d(m);
  model::VectorX tau = model::VectorX::Zero(nj);
  control::MinJerkFilter<2> cref(1.5, 1e-3);  // the script's COM reference
  cref.reset(Eigen::Vector2d::Zero());
  Eigen::Vector2d com0 = Eigen::Vector2d::Zero();
  double ec = 0, z_drop = 0, f_released = 1e9, f_engaged = 0, f_start = 0;
  int nc = 0;
  long allocs = 0;
  for (std::uint32_t k = 0; k < 12000; ++k) {
    const std::int64_t t = static_cast<std::int64_t>(k) * 1'000'000;
    feed(loop, plant.q(), plant.v(), 7, 6, nj, k, t);
    const long a0 = g_allocs.load();
    loop.step(t);
    if (k >= 3900 && k < 8100) allocs += g_allocs.load() - a0;  // around both switches
    ASSERT_EQ(loop.state(), rt::LoopState::normal) << "cycle " << k;
    ASSERT_NO_FATAL_FAILURE(read_torques(loop, nj, tau));
    plant.step(tau), plant.step(tau);
    ASSERT_TRUE(plant.q().allFinite());
    const double ts = k * 1e-3;
    cref.step(Eigen::Vector2d(0, ts >= 0.5 && ts < 9 ? 0.06 : 0));
    model::forward_kinematics(m, d, plant.q());
    const Eigen::Vector2d com = model::center_of_mass(m, d).head<2>();
    if (k == 0) com0 = com;
    ec += (com - com0 - cref.x()).squaredNorm(), ++nc;
    z_drop = std::max(z_drop, q0[2] - plant.q()[2]);
    const double f = right_force();
    if (k == 3999) f_start = f;
    if (ts >= 5.95 && ts < 6.0) f_released = std::min(f_released, f);
    if (ts >= 7.95 && ts < 8.0) f_engaged = f;
  }
  const double com_rmse_mm = 1e3 * std::sqrt(ec / nc);
  const auto ours = sim::run_switch_support(m, [] {
    sim::FloatingOptions o;
    o.stance = humanoid_stance();
    o.inequalities = true;
    return o;
  }());
  std::printf(
      "switch-support from the script on MuJoCo: right sole %.1f N at the release, %.2f N released, %.1f N engaged; COM RMSE %.3f mm; "
      "base down %.2f mm at most; %ld allocations while switching; our simulator: right foot %.1f -> %.1f N, COM %.3f mm\n",
      f_start, f_released, f_engaged, com_rmse_mm, 1e3 * z_drop, allocs, ours.metrics.at("released_from_N"), ours.metrics.at("engaged_to_N"),
      ours.metrics.at("com_rmse_mm"));
  EXPECT_GT(f_start, 50);               // a support's share before: about a third of 32 kg with the COM over the left foot
  EXPECT_LT(f_released, 5);             // released: the sole barely touches
  EXPECT_GT(f_engaged, 0.5 * f_start);  // engaged again: it carries its share
  EXPECT_LT(com_rmse_mm, 6.0);          // 2x the thesis's 3 mm
  EXPECT_LT(z_drop, 0.02);
  EXPECT_EQ(allocs, 0);
}

// Safe mode `stand` in the middle of the script's release (a motor board of the left arm silent
// from 4.2 s to 6 s; safe after stale_board_ms, 1 s): the right sole is still down, so its release
// turns back into an engage (FloatingTsid::cancel_releases) and it carries its share again while
// still in safe mode, where the release running on would have left it at < 5 N by 6 s (the test
// above). Back in normal control, the script restarts from the configured supports.
TEST(ControllerOnMujoco, SafeModeStandEngagesASoleBeingReleased) {
  SwitchSupportBench b;
  ASSERT_EQ(b.cfg.safety.safe_mode, rt::SafeMode::stand);
  model::VectorX tau = model::VectorX::Zero(b.nj);
  double f_start = 0, f_safe = 0, f_safe_end = 0, z_drop = 0;
  bool was_safe = false, safe_at_end = false;
  const int arm_board = 5;  // l_shoulder_pitch..l_shoulder_yaw
  for (std::uint32_t k = 0; k < 7000; ++k) {
    const std::int64_t t = static_cast<std::int64_t>(k) * 1'000'000;
    feed(b.loop, b.plant.q(), b.plant.v(), 7, 6, b.nj, k, t, k >= 4200 && k < 6000 ? arm_board : -1);
    b.loop.step(t);
    ASSERT_NO_FATAL_FAILURE(read_torques(b.loop, b.nj, tau));
    b.plant.step(tau), b.plant.step(tau);
    ASSERT_TRUE(b.plant.q().allFinite());
    z_drop = std::max(z_drop, b.q0[2] - b.plant.q()[2]);
    if (k == 3999) f_start = b.right_force();
    if (b.loop.state() == rt::LoopState::safe && !was_safe) was_safe = true, f_safe = b.right_force();
    if (k == 5990) safe_at_end = b.loop.state() == rt::LoopState::safe, f_safe_end = b.right_force();
  }
  const control::Contact& rs = b.loop.controller().floating->contact("r_sole");
  std::printf(
      "safe mode stand mid-release: the right sole %.1f N at the release, %.1f N when safe mode began, %.1f N at its end (5.99 s), %.1f N at 7 s (%s)\n",
      f_start, f_safe, f_safe_end, b.right_force(), rs.mode == control::Contact::Mode::support ? "a support" : "not a support");
  EXPECT_TRUE(was_safe);
  EXPECT_TRUE(safe_at_end);
  EXPECT_GT(f_safe_end, 0.5 * f_start);              // engaged again in safe mode (the release alone: < 5 N by 6 s)
  EXPECT_EQ(b.loop.state(), rt::LoopState::normal);  // the board is back
  EXPECT_GT(f_start, 50);
  EXPECT_LT(f_safe, 0.9 * f_start);  // the release was under way
  EXPECT_EQ(rs.mode, control::Contact::Mode::support);
  EXPECT_GT(b.right_force(), 0.5 * f_start);
  EXPECT_LT(z_drop, 0.02);
}
