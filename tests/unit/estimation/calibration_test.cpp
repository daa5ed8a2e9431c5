// Skin spatial calibration (ch. 2) on the generated forearm: the simulator's physics against a
// closed form, (2.9) against brute force, and the error of (a)-(e) on fixed-seed datasets.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "robots.hpp"
#include "skinwbc/estimation/skin_calibration.hpp"
#include "skinwbc/model/urdf.hpp"

using namespace skinwbc;
using namespace skinwbc::estimation;

// The poking rig on humanoid23's right arm (its stance file's forearm: section, as a test names it).
inline PokeSimulatorOptions humanoid_pokes() {
  PokeSimulatorOptions o;
  o.sensor_frame = "r_upper_arm_ft";
  o.joints = {"r_shoulder_pitch", "r_shoulder_roll", "r_shoulder_yaw", "r_elbow"};
  o.joint_signs = {1, 1, 1, -1};  // the elbow flexes negative
  return o;
}

namespace {
const model::Model& humanoid() {
  static const model::Model m = model::model_from_urdf_file(robot_path("humanoid23"));
  return m;
}
// run_calibration's EstimationError on d, or "no error".
std::string calibration_error(const model::Model& m, const PokeDataset& d, const SkinPatch& patch) {
  try {
    run_calibration(m, d, patch.mesh, &patch.taxels);
  } catch (const EstimationError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(PokeSimulator, WrenchIsTheSubChainWeightMinusTheContactAtTheSensor) {
  // Closed form for a static pose: w = w_model - [f; c_s x f + mu], c_s the contact point in the
  // sensor frame by forward kinematics (not RNEA's external-wrench path).
  const auto& m = humanoid();
  SkinPatch patch = make_forearm_patch("r_forearm");
  PokeSimulatorOptions o = humanoid_pokes();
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
    const model::SE3 sMw =
        model::frame_placement(m, data, m.frame_id(d.sensor_frame)).inverse() * model::frame_placement(m, data, m.frame_id(d.skin_frame));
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
  const PokeDataset d = simulate_pokes(humanoid(), make_forearm_patch("r_forearm"), humanoid_pokes());
  double sum = 0;
  int n = 0;
  for (const auto& e : d.events)
    if (!e.taxels.empty()) sum += static_cast<double>(e.taxels.size()), ++n;
  EXPECT_GT(sum / n, 2.5);  // §2.3: "on average activates just three taxels"
  EXPECT_LT(sum / n, 4.5);
}

TEST(PokeDataset, FileRoundTripAndErrors) {
  PokeSimulatorOptions o = humanoid_pokes();
  o.pokes_per_minute = 3;
  const PokeDataset d = simulate_pokes(humanoid(), make_forearm_patch("r_forearm"), o);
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
      for (int b = 0; a + b <= 300; ++b) best = std::min(best, ne.cost(t.v[0] + a / 300.0 * (t.v[1] - t.v[0]) + b / 300.0 * (t.v[2] - t.v[0])));
    EXPECT_LE(c, best + 1e-9);
    EXPECT_GT(c, best - 1e-2 * (1 + std::abs(best)));
  }
}

// A recording with no events (the bench's skin board died in one CI run) is an error, not an
// empty table or a crash.
TEST(SkinCalibration, AnEmptyDatasetIsAClearError) {
  const auto& m = humanoid();
  const SkinPatch patch = make_forearm_patch("r_forearm");
  PokeDataset d = simulate_pokes(m, patch, humanoid_pokes());
  d.events.clear();
  const std::string e = calibration_error(m, d, patch);
  EXPECT_NE(e.find("no poking events"), std::string::npos) << e;
}

TEST(SkinCalibration, NoiseFreePokesLocateEveryTaxelWithinTheTipsSpread) {
  PokeSimulatorOptions o = humanoid_pokes();
  o.force_noise = o.torque_noise = o.encoder_noise_deg = o.moment_arm = o.taxel_noise = 0;
  o.double_contact_rate = 0;
  o.pokes_per_minute = 20;
  const auto& m = humanoid();
  const SkinPatch patch = make_forearm_patch("r_forearm");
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
  PokeSimulatorOptions o = humanoid_pokes();
  o.seed = 11;
  o.pokes_per_minute = 40;
  const auto& m = humanoid();
  const SkinPatch patch = make_forearm_patch("r_forearm");
  const PokeDataset d = simulate_pokes(m, patch, o);
  const auto rep = run_calibration(m, d, patch.mesh, &patch.taxels, &patch.taxels);  // the design as the layout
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
  PokeSimulatorOptions o = humanoid_pokes();
  o.pokes_per_minute = 5;
  o.force_noise = o.torque_noise = o.encoder_noise_deg = 0;
  const PokeDataset d = simulate_pokes(m, make_forearm_patch("r_forearm"), o);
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

TEST(SkinCalibration, ADatasetWithoutRestSamplesIsAnErrorNotAZeroTare) {
  const auto& m = humanoid();
  const SkinPatch patch = make_forearm_patch("r_forearm");
  PokeSimulatorOptions o = humanoid_pokes();
  o.pokes_per_minute = 5;
  PokeDataset d = simulate_pokes(m, patch, o);
  std::erase_if(d.events, [](const PokeEvent& e) { return e.dataset == 2 && e.taxels.empty(); });
  const std::string e = calibration_error(m, d, patch);
  EXPECT_NE(e.find("dataset 3 has no rest samples"), std::string::npos) << e;
}

TEST(SkinCalibration, MethodsThatDidNotRunAreReportedNotRun) {
  const auto& m = humanoid();
  const SkinPatch patch = make_forearm_patch("r_forearm");
  PokeSimulatorOptions o = humanoid_pokes();
  o.pokes_per_minute = 10;
  const PokeDataset d = simulate_pokes(m, patch, o);
  const auto rep = run_calibration(m, d, {}, &patch.taxels);  // no mesh, no layout
  ASSERT_FALSE(rep.rows.empty());
  EXPECT_TRUE(rep.rows.back().cumulative_unconstrained.run);
  EXPECT_GT(rep.rows.back().cumulative_unconstrained.n, 0);
  EXPECT_FALSE(rep.rows.back().cumulative_mesh.run);
  EXPECT_FALSE(rep.pooled_mesh_error.run);
  EXPECT_FALSE(rep.neighbour_constrained_error.run);
  EXPECT_TRUE(rep.neighbour_constrained.empty());
}

TEST(SkinCalibration, AMeshInAnotherFrameIsWarnedAbout) {
  const auto& m = humanoid();
  const SkinPatch patch = make_forearm_patch("r_forearm");
  PokeSimulatorOptions o = humanoid_pokes();
  o.pokes_per_minute = 10;
  const PokeDataset d = simulate_pokes(m, patch, o);
  EXPECT_TRUE(run_calibration(m, d, patch.mesh, &patch.taxels).warnings.empty());
  std::vector<MeshTriangle> moved = patch.mesh;
  for (auto& t : moved)
    for (auto& v : t.v) v += Vector3(0.040, 0, 0);  // 40 mm off the surface (the patch faces +x)
  const auto rep = run_calibration(m, d, moved, &patch.taxels);
  ASSERT_EQ(rep.warnings.size(), 1u);
  EXPECT_NE(rep.warnings[0].find("off the mesh: is the mesh in the skin frame 'r_forearm'?"), std::string::npos) << rep.warnings[0];
}

TEST(NeighbourGraph, FindsEveryModulesLatticePairFromTheGeometryAlone) {
  const SkinPatch patch = make_forearm_patch("r_forearm");
  const NeighbourGraph g = neighbours_from_layout(patch.taxels);
  EXPECT_NEAR(g.spacing, 0.0048, 0.0008);  // the nearest pairs: edge taxels of neighbouring modules, 4.8 mm
  // The oracle: the module's own lattice (module_layout), one pitch apart.
  const auto L = module_layout();
  int expected = 0, found = 0;
  for (int mod = 0; mod < patch.modules(); ++mod)
    for (int i = 0; i < kTaxelsPerModule; ++i)
      for (int k = i + 1; k < kTaxelsPerModule; ++k)
        if (std::abs((L[static_cast<std::size_t>(i)] - L[static_cast<std::size_t>(k)]).norm() - kTaxelPitch) < 1e-9) {
          ++expected;
          for (const auto& p : g.pairs) found += p.i == mod * kTaxelsPerModule + i && p.k == mod * kTaxelsPerModule + k;
        }
  EXPECT_EQ(found, expected);
  EXPECT_GT(expected, 0);
  EXPECT_FALSE(g.lines.empty());
}

TEST(NeighbourConstrained, RenumberingTheTaxelsRenumbersTheEstimates) {
  const auto& m = humanoid();
  const SkinPatch patch = make_forearm_patch("r_forearm");
  PokeSimulatorOptions o = humanoid_pokes();
  o.pokes_per_minute = 20;
  const PokeDataset d = simulate_pokes(m, patch, o);
  const int n = d.ntaxels;
  std::vector<int> perm(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) perm[static_cast<std::size_t>(i)] = (37 * i + 11) % n;  // 37 is prime to 84
  PokeDataset dp = d;
  for (auto& e : dp.events)
    for (auto& [id, v] : e.taxels) id = static_cast<std::uint16_t>(perm[id]);
  std::vector<Taxel> layout_p(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) layout_p[static_cast<std::size_t>(perm[static_cast<std::size_t>(i)])] = patch.taxels[static_cast<std::size_t>(i)];
  const auto a = run_calibration(m, d, {}, nullptr, &patch.taxels), b = run_calibration(m, dp, {}, nullptr, &layout_p);
  ASSERT_EQ(a.neighbour_constrained.size(), b.neighbour_constrained.size());
  double moved = 0;
  for (int i = 0; i < n; ++i) {
    const auto &x = a.neighbour_constrained[static_cast<std::size_t>(i)],
               &y = b.neighbour_constrained[static_cast<std::size_t>(perm[static_cast<std::size_t>(i)])];
    ASSERT_EQ(x.valid, y.valid);
    EXPECT_LT((x.p - y.p).norm(), 1e-7) << "taxel " << i;
    moved += (x.p - a.pooled_unconstrained[static_cast<std::size_t>(i)].p).norm();
  }
  EXPECT_GT(moved / n, 1e-4);  // the constraint did something
}

// iCub's real forearm (host/model/robots/icub/skin): its 23 modules' geometry, not our generated one. The
// neighbours come from a nominal layout, here the true positions with each module moved by about
// 1.5 mm and turned by about 2 degrees (a design that knows the modules, not their placement).
TEST(NeighbourConstrained, OnIcubsRealForearmGeometryIsNoWorseThanWithout) {
  const auto& m = humanoid();
  std::vector<std::string> warnings;
  SkinPatch patch;
  patch.frame = "r_forearm";
  patch.taxels = read_taxel_file(SKINWBC_ROBOTS_DIR "/icub/skin/positions/right_forearm_mesh.txt", &warnings);
  ASSERT_EQ(patch.taxels.size(), 384u);
  ASSERT_EQ(warnings.size(), 1u);  // its normals are 0.61-1.0 long
  // Our humanoid's forearm frame is not iCub's DH frame: put the patch where our forearm is (a
  // rigid move keeps the geometry), centred on the link's -z axis at the cylinder's radius.
  Vector3 centre = Vector3::Zero();
  int present = 0;
  for (const auto& t : patch.taxels)
    if (!t.n.isZero(0)) centre += t.p, ++present;
  centre /= present;
  for (auto& t : patch.taxels)
    if (!t.n.isZero(0)) t.p += Vector3(0.032, 0, -0.10) - centre;
  std::mt19937 rng(3);
  std::normal_distribution<double> N(0, 1);
  std::vector<Taxel> layout = patch.taxels;
  for (std::size_t mod = 0; mod * kTaxelsPerModule < layout.size(); ++mod) {
    const Vector3 shift = 0.0015 / std::sqrt(3.0) * Vector3(N(rng), N(rng), N(rng));
    const Matrix3 R = Eigen::AngleAxisd(2.0 * M_PI / 180 * N(rng), Vector3(N(rng), N(rng), N(rng)).normalized()).toRotationMatrix();
    Vector3 c = Vector3::Zero();
    int k = 0;
    for (std::size_t i = mod * kTaxelsPerModule; i < (mod + 1) * kTaxelsPerModule; ++i)
      if (!layout[i].n.isZero(0)) c += layout[i].p, ++k;
    if (k == 0) continue;
    c /= k;
    for (std::size_t i = mod * kTaxelsPerModule; i < (mod + 1) * kTaxelsPerModule; ++i)
      if (!layout[i].n.isZero(0)) layout[i].p = c + shift + R * (layout[i].p - c);
  }
  const NeighbourGraph g = neighbours_from_layout(layout);
  std::printf("  iCub forearm layout: spacing %.1f mm, %zu pairs, %zu lines\n", 1e3 * g.spacing, g.pairs.size(), g.lines.size());
  PokeSimulatorOptions o = humanoid_pokes();
  o.seed = 5;
  o.pokes_per_minute = 150;  // ~ the generated forearm's events per taxel (276 taxels against 84)
  const PokeDataset d = simulate_pokes(m, patch, o);
  const auto rep = run_calibration(m, d, {}, &patch.taxels, &layout);
  const auto &without = rep.pooled_unconstrained_error, &with = rep.neighbour_constrained_error;
  std::printf(
      "  iCub forearm, all events in one solve: unconstrained %.2f mm (max %.1f), neighbour-constrained %.2f mm (max %.1f); "
      "the issue saw 4.6 and 7.0 with index neighbours\n",
      1e3 * without.mean, 1e3 * without.max, 1e3 * with.mean, 1e3 * with.max);
  EXPECT_EQ(with.n, without.n);
  EXPECT_GT(with.n, 250);
  EXPECT_LE(with.mean, without.mean);
}
