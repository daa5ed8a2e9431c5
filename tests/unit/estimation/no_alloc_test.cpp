// The real-time estimation step allocates nothing: operator new is counted over 10 000 cycles of
// F/T compensation, contact detection and wrench estimation (both solvers).
#include <gtest/gtest.h>

#include "../count_allocations.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

#include "robots.hpp"
#include "skinwbc/estimation/contact_wrench.hpp"
#include "skinwbc/estimation/ft_compensation.hpp"
#include "skinwbc/estimation/skin_contacts.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc;
using namespace skinwbc::estimation;

TEST(EstimationNoAlloc, TheCycleAllocatesNothing) {
  const model::Model m = model::model_from_urdf_file(robot_path("humanoid23"));
  model::Data d(m);
  const SkinPatch patch = make_forearm_patch("r_forearm");
  SkinContactDetector det(patch, m.frame_id("r_forearm"));
  FtCompensator ft(m, m.frame_id("r_upper_arm_ft"));
  ContactWrenchEstimator est;
  std::vector<Vector6> fext(static_cast<std::size_t>(m.nbodies() + 1), Vector6::Zero());
  std::vector<std::uint8_t> act(patch.taxels.size(), 0);
  Eigen::VectorXd q = m.neutral(), v = Eigen::VectorXd::Constant(m.nv, 0.1), a = Eigen::VectorXd::Constant(m.nv, 0.2);
  ContactList contacts;
  std::array<ContactPoint, 4> pts;
  std::array<ContactWrench, 4> out;
  const long before = g_allocs.load();
  double sink = 0;
  for (int k = 0; k < 10000; ++k) {
    act.assign(act.size(), 0);
    for (int c = 0; c < 4; ++c) act[static_cast<std::size_t>((k + 21 * c) % 84)] = static_cast<std::uint8_t>(40 + c);
    const Vector6 raw = Vector6::Constant(0.01 * (k % 7));
    const Vector6 w = ft.external(raw, ft.model_wrench(d, q, v, a));
    contacts.count = 0;
    det.detect(act, contacts);
    const int n = std::min(contacts.count, 4);
    for (int c = 0; c < n; ++c) {
      pts[static_cast<std::size_t>(c)].p = contacts.items[static_cast<std::size_t>(c)].cop;
      pts[static_cast<std::size_t>(c)].inward = -contacts.items[static_cast<std::size_t>(c)].normal;
    }
    std::span<ContactPoint> used(pts.data(), static_cast<std::size_t>(n));
    pick_contact_types(used);
    est.estimate(w, used, out, k % 2 ? WrenchSolver::cone : WrenchSolver::pseudoinverse);
    sink += out[0].force.x();
    sink += joint_torques_with_contacts(m, d, q, v, a, 3, model::SE3::identity(), used, out, fext)[0];
  }
  EXPECT_EQ(g_allocs.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
}
