// Taxels -> contacts: clustering, centre of pressure, thresholds, the capacity limit.
#include <gtest/gtest.h>

#include "skinwbc/estimation/skin_contacts.hpp"

using namespace skinwbc::estimation;

namespace {
// Activations of a Gaussian bump of `peak` counts at point c (sigma 2.2 mm, as the simulator).
void bump(const SkinPatch& p, const Vector3& c, double peak, std::vector<std::uint8_t>& act) {
  for (std::size_t j = 0; j < p.taxels.size(); ++j) {
    const double v = act[j] + peak * std::exp(-(p.taxels[j].p - c).squaredNorm() / (2 * 0.0022 * 0.0022));
    act[j] = static_cast<std::uint8_t>(std::min(255.0, v));
  }
}
}  // namespace

TEST(SkinContacts, OnePokeIsOneContactAtItsCentreOfPressure) {
  const SkinPatch p = make_forearm_patch("r_forearm");
  SkinContactDetector det(p, 7);
  std::vector<std::uint8_t> act(p.taxels.size(), 0);
  const Vector3 c = p.taxels[30].p;
  bump(p, c, 200, act);
  ContactList out;
  det.detect(act, out);
  ASSERT_EQ(out.count, 1);
  const auto& k = out.items[0];
  EXPECT_EQ(k.frame, 7);
  EXPECT_LT((k.cop - c).norm(), 0.0015);
  EXPECT_GT(k.normal.dot(p.taxels[30].n), 0.99);
  EXPECT_GE(k.ntaxels, 1);
  EXPECT_EQ(k.taxels[0], 30);  // the flood starts at the first active taxel: here, the peak
  double sum = 0;
  for (int i = 0; i < k.ntaxels; ++i) sum += act[k.taxels[static_cast<std::size_t>(i)]];
  EXPECT_DOUBLE_EQ(k.activation, sum);
  EXPECT_DOUBLE_EQ(k.pressure, sum / k.ntaxels);
}

TEST(SkinContacts, DistantPokesAreSeparateAndNeighboursMerge) {
  const SkinPatch p = make_forearm_patch("r_forearm");
  SkinContactDetector det(p, 0);
  std::vector<std::uint8_t> act(p.taxels.size(), 0);
  bump(p, p.taxels[5].p, 150, act);
  bump(p, p.taxels[80].p, 150, act);  // another module, > 12 mm away
  ASSERT_GT((p.taxels[5].p - p.taxels[80].p).norm(), 0.03);
  ContactList out;
  det.detect(act, out);
  EXPECT_EQ(out.count, 2);
  // A line of active taxels 5.5 mm apart is one contact (neighbours within 12 mm).
  std::vector<std::uint8_t> line(p.taxels.size(), 0);
  for (int j = 0; j < 12; ++j) line[static_cast<std::size_t>(j)] = 50;
  ContactList one;
  det.detect(line, one);
  EXPECT_EQ(one.count, 1);
  EXPECT_EQ(one.items[0].ntaxels, 12);
}

TEST(SkinContacts, PerTaxelThresholds) {
  const SkinPatch p = make_forearm_patch("r_forearm");
  std::vector<std::uint8_t> thr(p.taxels.size(), 10);
  thr[40] = 100;  // a noisy taxel
  SkinContactDetector det(p, 0, thr);
  std::vector<std::uint8_t> act(p.taxels.size(), 0);
  act[40] = 60;
  ContactList out;
  det.detect(act, out);
  EXPECT_EQ(out.count, 0);
  act[40] = 120;
  det.detect(act, out);
  EXPECT_EQ(out.count, 1);
  EXPECT_THROW(SkinContactDetector(p, 0, std::vector<std::uint8_t>(3, 10)), EstimationError);
}

TEST(SkinContacts, KeepsTheLargestWhenFull) {
  const SkinPatch p = make_forearm_patch("r_forearm");
  SkinContactDetector det(p, 0, 10, 0.001);  // radius below the pitch: every taxel its own contact
  std::vector<std::uint8_t> act(p.taxels.size(), 0);
  for (std::size_t j = 0; j < act.size(); ++j) act[j] = static_cast<std::uint8_t>(20 + j);
  ContactList out;
  det.detect(act, out);
  ASSERT_EQ(out.count, kMaxContacts);
  for (const auto& c : out.items) EXPECT_GE(c.activation, 20 + 84 - kMaxContacts);
}

// A slot with no taxel (iCub's all-zero lines: its thermal pads, unused slots) reads, but is no
// taxel: it neither makes a contact nor joins one, and the centre of pressure is the real taxels'.
TEST(SkinContacts, EmptySlotsAreNoTaxels) {
  SkinPatch p = make_forearm_patch("r_forearm");
  for (const int i : {3, 7})
    p.taxels[static_cast<std::size_t>(i)] = Taxel{Vector3::Zero(), Vector3::Zero()};  // module 0's two thermal pads, as iCub's files give them
  SkinContactDetector det(p, 0);
  std::vector<std::uint8_t> act(p.taxels.size(), 0);
  Vector3 c = Vector3::Zero();
  for (int i = 0; i < 12; ++i)
    act[static_cast<std::size_t>(i)] = 100, c += i == 3 || i == 7 ? Vector3::Zero() : Vector3(p.taxels[static_cast<std::size_t>(i)].p / 10);
  ContactList out;
  det.detect(act, out);
  ASSERT_EQ(out.count, 1);
  EXPECT_EQ(out.items[0].ntaxels, 10);
  EXPECT_LT((out.items[0].cop - c).norm(), 1e-12);
  std::fill(act.begin(), act.end(), 0);
  act[3] = 200;  // an empty slot alone
  out.count = 0;
  det.detect(act, out);
  EXPECT_EQ(out.count, 0);
}
