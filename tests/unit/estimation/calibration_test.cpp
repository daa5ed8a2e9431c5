// Skin spatial calibration (ch. 2) on the generated forearm: the simulator's physics against a
// closed form, (2.9) against brute force, and the error of (a)-(e) on fixed-seed datasets.
#include <gtest/gtest.h>

#include <random>

#include "robots.hpp"
#include "skinwbc/estimation/skin_calibration.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc;
using namespace skinwbc::estimation;

namespace {
const model::Model& humanoid() {
  static const model::Model m = model::model_from_urdf_file(robot_path("humanoid23"));
  return m;
}
}  // namespace

TEST(PokeSimulator, WrenchIsTheSubChainWeightMinusTheContactAtTheSensor) {
  // Closed form for a static pose: w = w_model - [f; c_s x f + mu], c_s the contact point in the
  // sensor frame by forward kinematics (not RNEA's external-wrench path).
  const auto& m = humanoid();
  SkinPatch patch = make_forearm_patch();
  PokeSimulatorOptions o;
  o.force_noise = o.torque_noise = o.encoder_noise_deg = o.force_offset = o.torque_offset = o.moment_arm = 0;
  o.double_contact_rate = 0;
  o.pokes_per_minute = 2;
  o.rest_samples = 1;
  const PokeDataset d = simulate_pokes(m, patch, o);
  model::Data data(m);
  FtCompensator ft(m, m.frame_id(d.sensor_frame));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.nv);
  int checked = 0;
  for (const auto& e : d.events) {
    const Eigen::VectorXd q = event_configuration(m, d, e);
    const Vector6 w_ext = ft.external(e.wrench, ft.model_wrench(data, q, zero, zero));
    if (e.taxels.empty()) {
      EXPECT_LT(w_ext.norm(), 1e-9);  // rest: the sensor reads the arm's weight only
      continue;
    }
    // Single pure force: (2.3) f.m = 0, and the force axis passes within 2.75 mm + the cover's
    // chord error of the most active taxel, in the forearm frame.
    const Vector3 f = w_ext.head<3>(), mo = w_ext.tail<3>();
    EXPECT_LT(std::abs(f.dot(mo)), 1e-9);
    model::forward_kinematics(m, data, q);
    const model::SE3 sMw = model::frame_placement(m, data, m.frame_id(d.sensor_frame)).inverse() *
                           model::frame_placement(m, data, m.frame_id(d.skin_frame));
    const Vector3 axis_point_s = f.cross(mo) / f.squaredNorm();  // the axis point nearest the sensor
    const Vector3 axis_point_w = sMw.inverse().act(axis_point_s), dir_w = sMw.R.transpose() * f.normalized();
    auto best = *std::max_element(e.taxels.begin(), e.taxels.end(), [](auto a, auto b) { return a.second < b.second; });
    const Vector3 t = patch.taxels[best.first].p;
    const double dist = (t - axis_point_w).cross(dir_w).norm();
    EXPECT_LT(dist, 0.0045) << "taxel " << best.first;
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(PokeSimulator, TheTipActivatesAboutThreeTaxels) {
  const PokeDataset d = simulate_pokes(humanoid(), make_forearm_patch(), {});
  double sum = 0;
  int n = 0;
  for (const auto& e : d.events)
    if (!e.taxels.empty()) sum += static_cast<double>(e.taxels.size()), ++n;
  EXPECT_GT(sum / n, 2.5);  // §2.3: "on average activates just three taxels"
  EXPECT_LT(sum / n, 4.5);
}

TEST(PokeDataset, FileRoundTripAndErrors) {
  PokeSimulatorOptions o;
  o.pokes_per_minute = 3;
  const PokeDataset d = simulate_pokes(humanoid(), make_forearm_patch(), o);
  std::stringstream s;
  write_dataset(s, d);
  const PokeDataset r = read_dataset(s, "mem");
  ASSERT_EQ(r.events.size(), d.events.size());
  EXPECT_EQ(r.joints, d.joints);
  for (std::size_t k = 0; k < d.events.size(); ++k) {
    EXPECT_EQ(r.events[k].taxels, d.events[k].taxels);
    EXPECT_LT((r.events[k].wrench - d.events[k].wrench).norm(), 1e-7);
  }
  auto fails = [](const std::string& text, const std::string& what) {
    std::istringstream in(text);
    try {
      read_dataset(in, "p.txt");
    } catch (const EstimationError& e) {
      return std::string(e.what()).find(what) != std::string::npos;
    }
    return false;
  };
  const std::string head = "skinwbc-pokes 1\nrobot r\nsensor s\nskin k\ntaxels 4\njoints 1 j\n";
  EXPECT_TRUE(fails("nonsense\n", "p.txt:1"));
  EXPECT_TRUE(fails(head + "e 0 0.1 1 2 3 4 5 6 1 9:20\n", "p.txt:7: bad 'taxel:value'"));
  EXPECT_TRUE(fails(head + "e 0 0.1 1 2 3 4 5\n", "bad wrench"));
  EXPECT_TRUE(fails(head + "e 0 0.1 1 2 3 4 5 6 1 2:300\n", "bad 'taxel:value'"));
  EXPECT_TRUE(fails(head + "e 0 0.1 1 2 3 4 5 6 0 extra\n", "trailing"));
}

TEST(MeshConstrained, TriangleMinimiserMatchesBruteForce) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int k = 0; k < 100; ++k) {
    TaxelNormalEquations ne;
    for (int r = 0; r < 4; ++r) {
      Matrix3 A = Matrix3::Random();
      ne.add(A, Vector3::Random(), 0.5 + 0.5 * U(rng));
    }
    const MeshTriangle t{{Vector3::Random(), Vector3::Random(), Vector3::Random()}};
    const double c = ne.cost(minimise_on_triangle(ne, t));
    double best = 1e300;
    for (int a = 0; a <= 300; ++a)
      for (int b = 0; a + b <= 300; ++b)
        best = std::min(best, ne.cost(t.v[0] + a / 300.0 * (t.v[1] - t.v[0]) + b / 300.0 * (t.v[2] - t.v[0])));
    EXPECT_LE(c, best + 1e-9);
    EXPECT_GT(c, best - 1e-2 * (1 + std::abs(best)));
  }
}

// A recording with no events (the bench's skin board died in one CI run) is an error, not an
// empty table or a crash.
TEST(SkinCalibration, AnEmptyDatasetIsAClearError) {
  const auto& m = humanoid();
  const SkinPatch patch = make_forearm_patch();
  PokeDataset d = simulate_pokes(m, patch, PokeSimulatorOptions{});
  d.events.clear();
  try {
    run_calibration(m, d, patch.mesh, &patch.taxels);
    ADD_FAILURE() << "no error";
  } catch (const EstimationError& e) {
    EXPECT_NE(std::string(e.what()).find("no poking events"), std::string::npos) << e.what();
  }
}

TEST(SkinCalibration, NoiseFreePokesLocateEveryTaxelWithinTheTipsSpread) {
  PokeSimulatorOptions o;
  o.force_noise = o.torque_noise = o.encoder_noise_deg = o.moment_arm = o.taxel_noise = 0;
  o.double_contact_rate = 0;
  o.pokes_per_minute = 20;
  const auto& m = humanoid();
  const SkinPatch patch = make_forearm_patch();
  const PokeDataset d = simulate_pokes(m, patch, o);
  const auto rep = run_calibration(m, d, patch.mesh, &patch.taxels);
  const auto& last = rep.rows.back();
  EXPECT_EQ(last.cumulative_mesh.missing, 0);
  // The contact points scatter within half a pitch of a taxel: the estimate is their weighted mean.
  EXPECT_LT(last.cumulative_unconstrained.mean, 0.0015);
  EXPECT_LT(last.cumulative_mesh.mean, 0.0012);
  EXPECT_LT(last.cumulative_mesh.max, 0.004);
}

TEST(SkinCalibration, IcubLikeNoiseMeetsFigure29) {
  // Fig. 2.9: 7.2 mm unconstrained, 6.6 mm mesh-constrained, after all datasets. A smaller
  // fixed-seed recording than the default (make results has the full one).
  PokeSimulatorOptions o;
  o.seed = 11;
  o.pokes_per_minute = 40;
  const auto& m = humanoid();
  const SkinPatch patch = make_forearm_patch();
  const PokeDataset d = simulate_pokes(m, patch, o);
  const auto rep = run_calibration(m, d, patch.mesh, &patch.taxels);
  const auto& last = rep.rows.back();
  EXPECT_EQ(last.cumulative_unconstrained.missing, 0);
  EXPECT_LT(last.cumulative_unconstrained.mean, 0.0072);
  EXPECT_LT(last.cumulative_mesh.mean, 0.0066);
  EXPECT_LT(last.cumulative_mesh.mean, last.cumulative_unconstrained.mean);  // the surface helps
  // (e): the average beats the typical single dataset.
  double single = 0;
  for (const auto& r : rep.rows) single += r.unconstrained.mean / static_cast<double>(rep.rows.size());
  EXPECT_LT(last.cumulative_unconstrained.mean, single);
  // Beyond the thesis (§2.4): neighbour spacing and smoothness, no surface model. Its weights were
  // chosen on the default seed; this is another one.
  EXPECT_EQ(rep.neighbour_constrained_error.missing, 0);
  EXPECT_LT(rep.neighbour_constrained_error.mean, 0.8 * last.cumulative_unconstrained.mean);
  std::printf("  neighbour-constrained %.2f mm (max %.1f)\n", 1e3 * rep.neighbour_constrained_error.mean, 1e3 * rep.neighbour_constrained_error.max);
  std::printf("  cumulative: unconstrained %.2f mm (max %.1f), mesh %.2f mm (max %.1f)\n", 1e3 * last.cumulative_unconstrained.mean,
              1e3 * last.cumulative_unconstrained.max, 1e3 * last.cumulative_mesh.mean, 1e3 * last.cumulative_mesh.max);
}

TEST(SkinCalibration, TareRecoversTheOffset) {
  const auto& m = humanoid();
  PokeSimulatorOptions o;
  o.pokes_per_minute = 5;
  o.force_noise = o.torque_noise = o.encoder_noise_deg = 0;
  const PokeDataset d = simulate_pokes(m, make_forearm_patch(), o);
  SkinCalibrator cal(m, d, {});
  const auto r0 = cal.calibrate(d, 0), r1 = cal.calibrate(d, 1);
  EXPECT_GT(r0.offset.head<3>().norm(), 0.1);  // a real offset, different per pose
  EXPECT_GT((r0.offset - r1.offset).norm(), 0.05);
  // Rest samples minus the model leave exactly the offset (noise-free here).
  model::Data data(m);
  FtCompensator ft(m, m.frame_id(d.sensor_frame));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.nv);
  for (const auto& e : d.events)
    if (e.dataset == 0 && e.taxels.empty())
      EXPECT_LT((e.wrench - ft.model_wrench(data, event_configuration(m, d, e), zero, zero) - r0.offset).norm(), 1e-3);
}
