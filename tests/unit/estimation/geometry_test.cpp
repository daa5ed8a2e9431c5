// Skin geometry: taxel files, the forearm patch, the mesh helpers.
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "skinwbc/estimation/skin_geometry.hpp"

using namespace skinwbc::estimation;

TEST(TaxelFile, RoundTripsAndKeepsMissingTaxels) {
  const std::vector<Taxel> in = {{{0.01, -0.02, 0.03}, {0, 0, 1}}, {{0, 0, 0}, {0, 0, 0}}, {{1e-3, 2e-3, -3e-3}, Vector3(1, 1, 0).normalized()}};
  std::stringstream s;
  write_taxels(s, in);
  const auto out = parse_taxels(s, "mem");
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_LT((out[i].p - in[i].p).norm(), 1e-12);
    EXPECT_LT((out[i].n - in[i].n).norm(), 1e-8);
  }
}

TEST(TaxelFile, BadLinesNameTheLine) {
  auto error_of = [](const std::string& text) {
    std::istringstream s(text);
    try {
      parse_taxels(s, "f.txt");
    } catch (const EstimationError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(parse_taxels(*std::make_unique<std::istringstream>("# comment\n\n0 0 0 0 0 1 # a taxel\n"), "f").size(), 1u);
  EXPECT_NE(error_of("0 0 0 0 0 1\n0 0 0 0 1\n").find("f.txt:2: expected"), std::string::npos);
  EXPECT_NE(error_of("0 0 0 0 0 1 7\n").find("f.txt:1"), std::string::npos);
  EXPECT_NE(error_of("0 0 x 0 0 1\n").find("f.txt:1"), std::string::npos);
  EXPECT_EQ(error_of("0 0 0 0 0 2\n"), "no error");  // normalised, with a warning (input_test.cpp)
  EXPECT_NE(error_of("nan 0 0 0 0 1\n").find("f.txt:1"), std::string::npos);
}

TEST(MeshFile, RoundTripsThePatchAndNamesBadLines) {
  const SkinPatch p = make_forearm_patch("r_forearm");
  std::stringstream s;
  write_mesh(s, p.mesh);
  const auto back = parse_mesh(s, "mem");
  ASSERT_EQ(back.size(), p.mesh.size());
  for (std::size_t i = 0; i < back.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) EXPECT_LT((back[i].v[k] - p.mesh[i].v[k]).norm(), 1e-9);
  auto error_of = [](const std::string& text) {
    std::istringstream in(text);
    try {
      parse_mesh(in, "m.txt");
    } catch (const EstimationError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("# a mesh\n\n0 0 0 1 0 0 0 1 0 # one triangle\n"), "no error");
  EXPECT_NE(error_of("0 0 0 1 0 0 0 1 0\n0 0 0 1 0 0 0 1\n").find("m.txt:2: expected 9"), std::string::npos);
  EXPECT_NE(error_of("0 0 0 1 0 0 0 1 0 5\n").find("m.txt:1: more than 9"), std::string::npos);
  EXPECT_NE(error_of("0 0 0 1 0 0 0 1 inf\n").find("m.txt:1"), std::string::npos);
  EXPECT_THROW(read_mesh_file("/nonexistent/mesh.txt"), EstimationError);
}

TEST(ForearmPatch, SevenModulesOfTwelveTaxelsAtTheThesisPitch) {
  const SkinPatch p = make_forearm_patch("r_forearm");
  ASSERT_EQ(p.taxels.size(), 84u);
  EXPECT_EQ(p.modules(), 7);
  // Every taxel's nearest neighbour is 4-6 mm away (§2.4); inside a module exactly the pitch.
  for (std::size_t i = 0; i < p.taxels.size(); ++i) {
    double nearest = 1;
    for (std::size_t j = 0; j < p.taxels.size(); ++j)
      if (i != j) nearest = std::min(nearest, (p.taxels[i].p - p.taxels[j].p).norm());
    EXPECT_GT(nearest, 0.004) << i;
    EXPECT_LT(nearest, 0.006) << i;
  }
  // On the cover: within 0.1 mm of the mesh (chords of a 32 mm cylinder), normals radial.
  for (const auto& t : p.taxels) {
    EXPECT_LT((project_to_mesh(p.mesh, t.p) - t.p).norm(), 1e-4);
    EXPECT_NEAR(std::hypot(t.p.x(), t.p.y()), 0.032, 1e-12);
    EXPECT_NEAR(t.n.dot(Vector3(t.p.x(), t.p.y(), 0).normalized()), 1.0, 1e-12);
  }
  const auto layout = module_layout();
  int pitch_pairs = 0;
  for (std::size_t i = 0; i < layout.size(); ++i)
    for (std::size_t j = i + 1; j < layout.size(); ++j) pitch_pairs += std::abs((layout[i] - layout[j]).norm() - kTaxelPitch) < 1e-12;
  EXPECT_EQ(pitch_pairs, 24);  // the 30 lattice edges of a 4-pitch triangle, less the 6 at its corners
}

TEST(Mesh, ClosestPointMatchesADenseSearch) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int k = 0; k < 200; ++k) {
    MeshTriangle t{{Vector3(U(rng), U(rng), U(rng)), Vector3(U(rng), U(rng), U(rng)), Vector3(U(rng), U(rng), U(rng))}};
    const Vector3 x(2 * U(rng), 2 * U(rng), 2 * U(rng));
    const double d = (closest_point(t, x) - x).norm();
    double best = 1e9;
    for (int a = 0; a <= 200; ++a)
      for (int b = 0; a + b <= 200; ++b) {
        const Vector3 p = t.v[0] + a / 200.0 * (t.v[1] - t.v[0]) + b / 200.0 * (t.v[2] - t.v[0]);
        best = std::min(best, (p - x).norm());
      }
    EXPECT_LE(d, best + 1e-12);
    EXPECT_GT(d, best - 0.02);
  }
}
