// One configuration schema, two robots (issue [icub] 7): humanoid23's forearm-force config and
// iCub's (its F/T sensor named by the URDF, its skin boards by skinGui's .ini) go through the same
// code: bound to the model, the loop built, a press on one triangle of the patch becomes one
// contact at that triangle's taxels' centroid (the oracle: the taxel file; iCub's empty slots,
// its thermal pads, read but are no taxels), and the F/T change after the tare becomes its force.
// Nothing in the code names either robot.
#include <gtest/gtest.h>

#include "feed.hpp"
#include "skinwbc/estimation/skin_geometry.hpp"
#include "skinwbc/model/algorithms.hpp"
#include "skinwbc/model/urdf.hpp"
#include "skinwbc/runtime/control_loop.hpp"
#include "skinwbc/runtime/model_binding.hpp"
#include "skinwbc/sim/stance.hpp"

using namespace skinwbc;
using namespace skinwbc::test;

namespace {
struct Case {
  const char* config;
  const char* ft_frame;  // the F/T sensor's frame: the config's, or the URDF's (r_arm_ft_sensor's child link)
  int boards, taxel_slots;
};

// Every joint at 0, or its nearest limit.
model::VectorX within_limits(const model::Model& m) {
  model::VectorX q = m.neutral();
  for (int i = 1; i <= m.nbodies(); ++i) {
    const model::Joint& j = m.joints[static_cast<std::size_t>(i)];
    if (j.lower < j.upper) q[j.idx_q] = std::min(std::max(0.0, j.lower), j.upper);
  }
  return q;
}
}  // namespace

TEST(ConfigSchema, TheSameSchemaRunsOnHumanoid23AndOnIcub) {
  const Case cases[] = {{SKINWBC_SCENARIOS_DIR "/controllers/controller-forearm-force.yaml", "r_upper_arm_ft", 1, 84},
                        {SKINWBC_SCENARIOS_DIR "/controllers/controller-icub-forearm-force.yaml", "r_upper_arm", 2, 384}};
  for (const Case& k : cases) {
    SCOPED_TRACE(k.config);
    rt::ControllerConfig cfg = rt::load_config(k.config);
    const model::Model m = model::model_from_urdf_file(cfg.urdf);
    runtime::bind_to_model(cfg, m);
    ASSERT_EQ(cfg.ft_sensors.size(), 1u);
    ASSERT_EQ(cfg.skin.size(), 1u);
    EXPECT_EQ(cfg.ft_sensors[0].frame, k.ft_frame);
    ASSERT_EQ(static_cast<int>(cfg.skin[0].addresses.size()), k.boards);
    runtime::ControlLoop loop(cfg, m);
    EXPECT_EQ(static_cast<int>(loop.hub().motors().size()), (m.nv + 2) / 3);

    // The first triangle whose slots hold taxels (iCub's 10-pad triangles leave 2 slots empty).
    const auto taxels = estimation::read_taxel_file(cfg.skin[0].taxels);
    ASSERT_EQ(static_cast<int>(taxels.size()), k.taxel_slots);
    int tri = -1, present = 0;
    model::Vector3 c = model::Vector3::Zero(), nrm = model::Vector3::Zero();
    for (int t = 0; t * 12 < k.taxel_slots && tri < 0; ++t) {
      present = 0;
      for (int i = 0; i < 12; ++i) present += taxels[static_cast<std::size_t>(12 * t + i)].n.norm() > 0.5;
      if (present >= 8) tri = t;
    }
    ASSERT_GE(tri, 0);
    for (int i = 0; i < 12; ++i)
      if (const auto& x = taxels[static_cast<std::size_t>(12 * tri + i)]; x.n.norm() > 0.5) c += x.p / present, nrm += x.n;
    nrm.normalize();
    const std::uint8_t board = cfg.skin[0].addresses[static_cast<std::size_t>(tri / 16)], ft = cfg.ft_sensors[0].address;

    const model::VectorX q = within_limits(m);
    constexpr std::int64_t ms = 1'000'000;
    const model::Vector6 raw0 = (model::Vector6() << 1.5, -2.0, 8.0, 0.1, 0.05, -0.2).finished();
    std::int64_t t = 0;
    std::uint32_t n = 0;
    auto cycle = [&](const model::Vector6& w, std::uint8_t value) {
      t += ms, ++n;
      feed(loop, q, n, t);
      feed_ft(loop, w, static_cast<std::uint8_t>(n), t, ft);
      for (const std::uint8_t a : cfg.skin[0].addresses)
        for (int s = 0; s < 16; ++s) feed_triangle(loop, a, s, a == board && s == tri % 16 ? value : 0, static_cast<std::uint8_t>(n & 63), t);
      loop.step(t);
    };
    for (int i = 0; i < runtime::Estimator::kSettleCycles + runtime::Estimator::kTareCycles + 5; ++i) cycle(raw0, 0);
    ASSERT_TRUE(loop.estimator().tared(0));
    EXPECT_EQ(loop.estimator().contacts().size(), 0u);

    model::Data d(m);
    model::forward_kinematics(m, d, q);
    const model::SE3 Xs = model::frame_placement(m, d, m.frame_id(cfg.ft_sensors[0].frame));
    const model::SE3 Xsc = Xs.inverse() * model::frame_placement(m, d, m.frame_id(cfg.skin[0].frame));
    const model::Vector3 p = Xsc.act(c), f = -6.0 * (Xsc.R * nrm) + model::Vector3(0.5, -0.3, 0.2);
    model::Vector6 w_ext;
    w_ext << f, p.cross(f);
    for (int i = 0; i < 3; ++i) cycle(raw0 - w_ext, 120);
    const auto contacts = loop.estimator().contacts();
    ASSERT_EQ(contacts.size(), 1u);
    EXPECT_EQ(contacts[0].skin.ntaxels, present);
    EXPECT_LT((contacts[0].skin.cop - c).norm(), 1e-9);
    ASSERT_TRUE(contacts[0].has_wrench);
    EXPECT_LT((contacts[0].wrench.head<3>() - Xs.R * f).norm(), 0.02);  // Q15 of 100 N: 3 mN a step
  }
}

// An F/T sensor the URDF lacks, and a skinGui layout naming a board the bus does not have, are
// refused by name.
TEST(ConfigSchema, UnboundNamesAreClearErrors) {
  rt::ControllerConfig cfg = rt::load_config(SKINWBC_SCENARIOS_DIR "/controllers/controller-icub-forearm-force.yaml");
  const model::Model m = model::model_from_urdf_file(cfg.urdf);
  EXPECT_THROW(runtime::ControlLoop(cfg, m), rt::ConfigError);  // not bound yet
  rt::ControllerConfig bad = cfg;
  bad.ft_sensors[0].sensor = "r_wrist_ft";
  try {
    runtime::bind_to_model(bad, m);
    ADD_FAILURE() << "bound";
  } catch (const rt::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("r_wrist_ft"), std::string::npos) << e.what();
  }
  bad = cfg;
  bad.buses[0].boards.pop_back(), bad.buses[0].boards.pop_back();  // the F/T board and skin board 13
  try {
    runtime::bind_to_model(bad, m);
    ADD_FAILURE() << "bound";
  } catch (const rt::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("board 13 (cardid)"), std::string::npos) << e.what();
  }
}

// The leg odometry's anchor (control.floating: anchor_position, anchor_yaw) is where the bench's
// simulator stands the robot (sim::standing_posture, from ROBOT.stance.yaml): the controller's
// world is the simulator's. On iCub the soles face the root link's -x (anchor_yaw pi); with the
// anchor level (yaw 0) its world was turned half round, and it pushed away from the wall.
TEST(ConfigSchema, TheAnchorIsWhereTheSimulatorStandsTheRobot) {
  for (const char* name : {"controller-wall-push", "controller-switch-support", "controller-icub-wall-push", "controller-icub-balance"}) {
    SCOPED_TRACE(name);
    const rt::ControllerConfig cfg = rt::load_config(std::string(SKINWBC_SCENARIOS_DIR "/controllers/") + name + ".yaml");
    ASSERT_TRUE(cfg.floating_base);
    model::UrdfOptions uo;
    uo.floating_base = true;
    const model::Model m = model::model_from_urdf_file(cfg.urdf, uo);
    bool pushes = false;
    for (const auto& c : cfg.floating.contacts) pushes = pushes || !c.support;
    const model::VectorX q = sim::standing_posture(m, sim::stance_for(cfg.urdf), 0, pushes);
    model::Data d(m);
    model::forward_kinematics(m, d, q);
    const std::string anchor = cfg.floating.anchor.empty() ? cfg.floating.contacts.front().frame : cfg.floating.anchor;
    const model::SE3 X = model::frame_placement(m, d, m.frame_id(anchor));
    const model::Vector3 want(cfg.floating.anchor_position[0], cfg.floating.anchor_position[1], cfg.floating.anchor_position[2]);
    EXPECT_LT((X.p - want).norm(), 2e-4) << X.p.transpose();
    const model::Matrix3 R = Eigen::AngleAxisd(cfg.floating.anchor_yaw, model::Vector3::UnitZ()).toRotationMatrix();
    EXPECT_LT((X.R - R).norm(), 1e-6) << X.R;
  }
}
