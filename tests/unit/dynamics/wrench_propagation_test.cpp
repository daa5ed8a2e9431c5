// Ch. 3 wrench propagation: the wrench at an F/T sensor that splits a link, against the same robot
// with the sensor's fixed joint made a revolute joint held still (RNEA then gives that joint's
// transmitted wrench directly).
#include <gtest/gtest.h>

#include <random>

#include "robots.hpp"
#include "skinwbc/model/algorithms.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc::model;

namespace {
std::string unlock_sensor(std::string urdf, const std::string& joint) {
  const std::string from = "<joint name=\"" + joint + "\" type=\"fixed\">";
  const auto at = urdf.find(from);
  EXPECT_NE(at, std::string::npos);
  urdf.replace(at, from.size(), "<joint name=\"" + joint + "\" type=\"continuous\"><axis xyz=\"0 0 1\"/>");
  return urdf;
}

class WrenchPropagation : public ::testing::TestWithParam<const char*> {};
}  // namespace

TEST_P(WrenchPropagation, SensorWrenchEqualsJointWrenchOfTheUnlockedModel) {
  const std::string sensor = GetParam();
  const std::string urdf = floating_variant(read_text(robot_path("humanoid23")), "pelvis");
  const Model m = model_from_urdf_string(urdf);
  const Model u = model_from_urdf_string(unlock_sensor(urdf, sensor));
  Data dm(m), du(u);
  const int fs = m.frame_id(sensor == std::string("r_arm_ft_sensor") ? "r_upper_arm_ft" : "l_thigh_ft");
  const int js = u.body_id(sensor == std::string("r_arm_ft_sensor") ? "r_upper_arm_ft" : "l_thigh_ft");
  ASSERT_EQ(u.nv, m.nv + 1);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int t = 0; t < 200; ++t) {
    VectorX q = m.neutral(), v(m.nv), a(m.nv);
    for (int k = 0; k < m.nq; ++k) q[k] = U(rng);
    q.segment<4>(3).normalize();
    for (int k = 0; k < m.nv; ++k) v[k] = U(rng), a[k] = 3 * U(rng);
    // External wrenches on bodies beyond the sensor and elsewhere.
    std::vector<Vector6> fm(static_cast<std::size_t>(m.nbodies() + 1), Vector6::Zero());
    std::vector<Vector6> fu(static_cast<std::size_t>(u.nbodies() + 1), Vector6::Zero());
    for (const char* b : {"r_forearm", "l_shank", "chest"}) {
      Vector6 w;
      for (int k = 0; k < 6; ++k) w[k] = 10 * U(rng);
      fm[static_cast<std::size_t>(m.body_id(b))] = w;
      fu[static_cast<std::size_t>(u.body_id(b))] = w;
    }
    // Same state; the unlocked joint sits at 0 with zero velocity and acceleration.
    VectorX qu(u.nq), vu(u.nv), au(u.nv);
    const Joint& ju = u.joints[static_cast<std::size_t>(js)];
    for (int i = 1; i <= m.nbodies(); ++i) {
      const Joint& jm = m.joints[static_cast<std::size_t>(i)];
      const Joint& jj = u.joints[static_cast<std::size_t>(u.body_id(m.body_names[static_cast<std::size_t>(i)]))];
      qu.segment(jj.idx_q, jj.nq) = q.segment(jm.idx_q, jm.nq);
      vu.segment(jj.idx_v, jj.nv) = v.segment(jm.idx_v, jm.nv);
      au.segment(jj.idx_v, jj.nv) = a.segment(jm.idx_v, jm.nv);
    }
    qu[ju.idx_q] = 0, vu[ju.idx_v] = 0, au[ju.idx_v] = 0;
    const VectorX tau_m = rnea(m, dm, q, v, a, fm);
    rnea(u, du, qu, vu, au, fu);
    const Vector6 expect = du.f[static_cast<std::size_t>(js)];  // joint frame = sensor frame at q = 0
    const Vector6 got = frame_transmitted_wrench(m, dm, fs);
    EXPECT_LE((got - expect).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, expect.norm()));
    // and every other joint's torque agrees
    for (int i = 1; i <= m.nbodies(); ++i) {
      const Joint& jm = m.joints[static_cast<std::size_t>(i)];
      const Joint& jj = u.joints[static_cast<std::size_t>(u.body_id(m.body_names[static_cast<std::size_t>(i)]))];
      EXPECT_LE((tau_m.segment(jm.idx_v, jm.nv) - du.tau.segment(jj.idx_v, jj.nv)).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Humanoid, WrenchPropagation, ::testing::Values("r_arm_ft_sensor", "l_leg_ft_sensor"));
