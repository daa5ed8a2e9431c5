// Our dynamics against MuJoCo 2.2 on every robot, fixed and floating base, at 1000 random states.
// MuJoCo reads the same URDF with its own parser. Conventions: MuJoCo's free joint has qpos
// [p, w x y z] and qvel [linear velocity in world axes, angular velocity in body axes]; ours has
// q [p, x y z w] and v [v, w] both in body axes. With T = diag(R, I, I...), v_mj = T v.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cstdio>
#include <memory>
#include <random>

#include "robots.hpp"
#include "skinwbc/model/algorithms.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc::model;

namespace {
constexpr double kTol = 1e-9;

struct MjDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
  void operator()(mjData* d) const { mj_deleteData(d); }
};

std::unique_ptr<mjModel, MjDeleter> load_mujoco(const std::string& urdf) {
  char tmpl[] = "/tmp/skinwbc_mjXXXXXX.urdf";
  const int fd = mkstemps(tmpl, 5);
  if (fd < 0) return nullptr;
  if (write(fd, urdf.data(), urdf.size()) != static_cast<ssize_t>(urdf.size())) return nullptr;
  close(fd);
  char err[1000] = "";
  mjModel* m = mj_loadXML(tmpl, nullptr, err, sizeof err);
  std::remove(tmpl);
  if (!m) ADD_FAILURE() << "MuJoCo: " << err;
  return std::unique_ptr<mjModel, MjDeleter>(m);
}

double rel_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff()); }

struct Case {
  const char* robot;
  const char* root;
  bool floating;
};

struct Errors {
  double tau = 0, M = 0, J = 0, com = 0;
};

// Worst relative errors of our RNEA, M, frame Jacobians and placements, and COM against MuJoCo.
Errors compare(const Model& model, Data& data, const mjModel* mjm, int trials) {
  std::unique_ptr<mjData, MjDeleter> mjd(mj_makeData(mjm));
  // Joint maps by name.
  std::vector<int> qadr(static_cast<std::size_t>(model.nbodies() + 1)), vadr(qadr.size());
  for (int i = 1; i <= model.nbodies(); ++i) {
    const int jid = mj_name2id(mjm, mjOBJ_JOINT, model.joints[static_cast<std::size_t>(i)].name.c_str());
    EXPECT_GE(jid, 0) << model.joints[static_cast<std::size_t>(i)].name;
    if (jid < 0) return {1, 1, 1, 1};
    qadr[static_cast<std::size_t>(i)] = mjm->jnt_qposadr[jid];
    vadr[static_cast<std::size_t>(i)] = mjm->jnt_dofadr[jid];
  }
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double worst_tau = 0, worst_M = 0, worst_J = 0, worst_com = 0;
  const int nv = model.nv;
  for (int trial = 0; trial < trials; ++trial) {
    VectorX q(model.nq), v(nv), a(nv);
    for (int k = 0; k < model.nq; ++k) q[k] = 2.0 * U(rng);
    for (int k = 0; k < nv; ++k) v[k] = 2.0 * U(rng), a[k] = 5.0 * U(rng);
    Matrix3 R = Matrix3::Identity();
    if (model.floating()) {
      Eigen::Quaterniond quat(U(rng), U(rng), U(rng), U(rng));
      quat.normalize();
      q.segment<4>(3) << quat.x(), quat.y(), quat.z(), quat.w();
      R = quat.toRotationMatrix();
    }
    // Our state -> MuJoCo's.
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(nv, nv);  // v_mj = T v (dof order of MuJoCo)
    for (int i = 1; i <= model.nbodies(); ++i) {
      const Joint& j = model.joints[static_cast<std::size_t>(i)];
      const int qa = qadr[static_cast<std::size_t>(i)], va = vadr[static_cast<std::size_t>(i)];
      if (j.type == JointType::free_flyer) {
        for (int k = 0; k < 3; ++k) mjd->qpos[qa + k] = q[j.idx_q + k];
        mjd->qpos[qa + 3] = q[j.idx_q + 6];
        for (int k = 0; k < 3; ++k) mjd->qpos[qa + 4 + k] = q[j.idx_q + 3 + k];
        T.block(va, j.idx_v, 3, 3) = R;
        T.block(va + 3, j.idx_v + 3, 3, 3).setIdentity();
      } else {
        mjd->qpos[qa] = q[j.idx_q];
        T(va, j.idx_v) = 1.0;
      }
    }
    Eigen::VectorXd vmj = T * v;
    Eigen::VectorXd amj = T * a;
    if (model.floating()) {  // d/dt (R v_lin) = R (v̇ + w x v)
      const int va = vadr[1];
      amj.segment<3>(va) = R * (a.segment<3>(0) + v.segment<3>(3).cross(v.segment<3>(0)));
    }
    for (int k = 0; k < nv; ++k) mjd->qvel[k] = vmj[k];
    mj_forward(mjm, mjd.get());
    for (int k = 0; k < nv; ++k) mjd->qacc[k] = amj[k];
    Eigen::VectorXd tau_mj(nv);
    mj_rne(mjm, mjd.get(), 1, tau_mj.data());
    // Power: tau^T v = tau_mj^T v_mj  =>  tau = T^T tau_mj.
    const Eigen::VectorXd tau_expect = T.transpose() * tau_mj;
    worst_tau = std::max(worst_tau, rel_err(rnea(model, data, q, v, a), tau_expect));

    Eigen::MatrixXd Mmj(nv, nv);
    mj_fullM(mjm, Mmj.data(), mjd->qM);  // symmetric: row/column order does not matter
    worst_M = std::max(worst_M, rel_err(crba(model, data, q), T.transpose() * Mmj * T));

    forward_kinematics(model, data, q);
    for (std::size_t f = 0; f < model.frames.size(); ++f) {
      const int bid = mj_name2id(mjm, mjOBJ_BODY, model.frames[f].name.c_str());
      if (bid <= 0) continue;
      const SE3 oMf = frame_placement(model, data, static_cast<int>(f));
      Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jp(3, nv), jr(3, nv);
      mj_jac(mjm, mjd.get(), jp.data(), jr.data(), oMf.p.data(), bid);
      Eigen::MatrixXd Jmj(6, nv);
      Jmj << jp, jr;
      const auto& J = frame_jacobian(model, data, static_cast<int>(f), ReferenceFrame::local_world_aligned);
      worst_J = std::max(worst_J, rel_err(J, Jmj * T));
      // and the placement itself
      Eigen::Map<const Eigen::Vector3d> xpos(mjd->xpos + 3 * bid);
      worst_J = std::max(worst_J, (oMf.p - xpos).cwiseAbs().maxCoeff());
    }
    Eigen::Map<const Eigen::Vector3d> com_mj(mjd->subtree_com);  // body 0: the whole robot
    worst_com = std::max(worst_com, (center_of_mass(model, data) - com_mj).cwiseAbs().maxCoeff());
  }
  return {worst_tau, worst_M, worst_J, worst_com};
}

class MujocoOracle : public ::testing::TestWithParam<Case> {};

TEST_P(MujocoOracle, RneaMassMatrixJacobiansCom) {
  const Case c = GetParam();
  std::string urdf = mujoco_ready(read_text(robot_path(c.robot)));
  ASSERT_FALSE(urdf.empty());
  if (c.floating) urdf = floating_variant(urdf, c.root);
  const Model model = model_from_urdf_string(urdf, {}, c.robot);
  Data data(model);
  auto mjm = load_mujoco(principal_inertias(urdf));
  ASSERT_TRUE(mjm);
  ASSERT_EQ(mjm->nv, model.nv);
  ASSERT_EQ(mjm->nq, model.nq);
  ASSERT_EQ(model.floating(), c.floating);
  const Errors e = compare(model, data, mjm.get(), 1000);
  EXPECT_LE(e.tau, kTol);
  EXPECT_LE(e.M, kTol);
  EXPECT_LE(e.J, kTol);
  EXPECT_LE(e.com, kTol);
  std::printf("%s %s: rel err tau %.2e  M %.2e  J %.2e  com %.2e\n", c.robot, c.floating ? "floating" : "fixed", e.tau, e.M, e.J, e.com);
}

// The committed MJCF twins (make twins) describe the same robots. MuJoCo writes 6 significant
// digits, hence the looser tolerance.
TEST(MjcfTwin, CommittedTwinsMatchTheUrdf) {
  for (const Case c : {Case{"planar2", "", false}, Case{"puma560", "", false}, Case{"humanoid23", "", false}, Case{"humanoid23", "pelvis", true},
                       Case{"icub/iCubGazeboV2_7", "", false}, Case{"icub/iCubGazeboV2_7", "root_link", true}}) {
    SCOPED_TRACE(std::string(c.robot) + (c.floating ? " floating" : ""));
    std::string urdf = mujoco_ready(read_text(robot_path(c.robot)));  // as skinwbc-mjcf-twin --bare reads iCub's
    if (c.floating) urdf = floating_variant(urdf, c.root);
    const Model model = model_from_urdf_string(urdf);
    Data data(model);
    const std::string twin = std::string(SKINWBC_ROBOTS_DIR) + "/" + c.robot + (c.floating ? "_floating" : "") + ".xml";
    char err[1000] = "";
    std::unique_ptr<mjModel, MjDeleter> mjm(mj_loadXML(twin.c_str(), nullptr, err, sizeof err));
    ASSERT_TRUE(mjm) << twin << ": " << err;
    ASSERT_EQ(mjm->nv, model.nv);
    const Errors e = compare(model, data, mjm.get(), 100);
    EXPECT_LE(e.tau, 1e-5);
    EXPECT_LE(e.M, 1e-5);
    EXPECT_LE(e.J, 1e-5);
    EXPECT_LE(e.com, 1e-5);
  }
}

INSTANTIATE_TEST_SUITE_P(AllRobots, MujocoOracle,
                         ::testing::Values(Case{"planar2", "base_link", false}, Case{"planar2", "base_link", true},
                                           Case{"puma560", "base_link", false}, Case{"puma560", "base_link", true},
                                           Case{"humanoid23", "pelvis", false}, Case{"humanoid23", "pelvis", true},
                                           Case{"icub/iCubGazeboV2_7", "root_link", false}, Case{"icub/iCubGazeboV2_7", "root_link", true}),
                         [](const auto& info) {
                           std::string name = info.param.robot;
                           if (name.rfind("icub/", 0) == 0) name = "icub";  // the real iCub v2.7 (host/model/robots/icub)
                           return name + (info.param.floating ? "_floating" : "_fixed");
                         });
}  // namespace
