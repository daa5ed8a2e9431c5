// The algorithms allocate nothing once Data exists: operator new is counted.
#include <gtest/gtest.h>

#include "../count_allocations.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

#include "robots.hpp"
#include "skinwbc/model/algorithms.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc::model;

TEST(NoAlloc, AlgorithmsAllocateNothing) {
  const Model m = model_from_urdf_string(floating_variant(read_text(robot_path("humanoid23")), "pelvis"));
  Data d(m);
  VectorX q = m.neutral(), v = VectorX::Constant(m.nv, 0.1), a = VectorX::Constant(m.nv, 0.2);
  std::vector<Vector6> fext(static_cast<std::size_t>(m.nbodies() + 1), Vector6::Zero());
  const int f = m.frame_id("r_hand");
  const long before = g_allocs.load();
  double sink = 0;
  for (int k = 0; k < 100; ++k) {
    sink += rnea(m, d, q, v, a)[0];
    sink += rnea(m, d, q, v, a, fext)[1];
    forward_kinematics(m, d, q, v, a);
    sink += rnea_at_kinematics(m, d, q, v, a)[4];
    sink += crba(m, d, q)(0, 0);
    sink += nonlinear_effects(m, d, q, v)[2];
    sink += gravity_torques(m, d, q)[3];
    forward_kinematics(m, d, q, v, a);
    sink += frame_jacobian(m, d, f, ReferenceFrame::local)(0, 0);
    sink += frame_jacobian(m, d, f, ReferenceFrame::world)(0, 0);
    sink += frame_jacobian(m, d, f, ReferenceFrame::local_world_aligned)(0, 0);
    sink += frame_classical_acceleration(m, d, f, ReferenceFrame::local_world_aligned)[0];
    sink += com_jacobian(m, d)(0, 0);
    sink += frame_placement(m, d, f).p[0];
  }
  EXPECT_EQ(g_allocs.load() - before, 0);
  EXPECT_TRUE(std::isfinite(sink));
  // The counter does count: a vector allocates.
  const long c0 = g_allocs.load();
  std::vector<int> x(10);
  EXPECT_GT(g_allocs.load(), c0);
}
