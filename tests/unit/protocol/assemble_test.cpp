#include <gtest/gtest.h>

#include "skinwbc/proto/assemble.hpp"

using namespace skinwbc::proto;

TEST(SkinAssembler, JoinsHalvesInEitherOrder) {
  SkinTriangleSample s;
  s.triangle = 9, s.seq = 33, s.out_of_range = 0x801, s.errors = kSkinNoAck;
  for (std::uint8_t i = 0; i < 12; ++i) s.taxel[i] = static_cast<std::uint8_t>(i * 20);
  const auto p = split(s);
  // Through the wire, both halves.
  const auto lo = decode<SkinTaxelsLo>(*encode(p.lo, 4));
  const auto hi = decode<SkinTaxelsHi>(*encode(p.hi, 4));
  ASSERT_TRUE(lo && hi);
  SkinAssembler a;
  SkinTriangleSample out;
  EXPECT_FALSE(a.push(hi->msg, out));
  ASSERT_TRUE(a.push(lo->msg, out));
  EXPECT_EQ(out.taxel, s.taxel);
  EXPECT_EQ(out.out_of_range, s.out_of_range);
  EXPECT_EQ(out.errors, s.errors);
  EXPECT_EQ(out.triangle, 9);
  EXPECT_EQ(a.lost_halves(), 0u);
}

TEST(SkinAssembler, CountsALostHalf) {
  SkinAssembler a;
  SkinTriangleSample s, out;
  s.triangle = 1;
  s.seq = 1;
  auto p1 = split(s);
  s.seq = 2;
  auto p2 = split(s);
  EXPECT_FALSE(a.push(p1.lo, out));  // p1.hi is lost
  EXPECT_FALSE(a.push(p2.lo, out));  // replaces an unpaired Lo
  EXPECT_EQ(a.lost_halves(), 1u);
  EXPECT_TRUE(a.push(p2.hi, out));
  EXPECT_EQ(out.seq, 2);
}

TEST(SkinAssembler, MismatchedSeqKeepsTheNewerHalf) {
  SkinAssembler a;
  SkinTriangleSample s, out;
  s.seq = 10;
  auto old_pair = split(s);
  s.seq = 11;
  auto new_pair = split(s);
  EXPECT_FALSE(a.push(old_pair.hi, out));
  EXPECT_FALSE(a.push(new_pair.lo, out));  // seq differs: old Hi dropped
  EXPECT_EQ(a.lost_halves(), 1u);
  EXPECT_TRUE(a.push(new_pair.hi, out));
  EXPECT_EQ(out.seq, 11);
}

TEST(FtAssembler, PairsAndCountsLoss) {
  FtAssembler a;
  FtSample s, out;
  s.q15 = {1, -2, 3, -4, 5, -6};
  s.saturated = 0b100001;
  for (int seq_i : {250, 251, 254, 255, 0, 3}) {
    const auto seq = static_cast<std::uint8_t>(seq_i);  // lost: 252, 253, 1, 2
    s.seq = seq;
    const auto p = split(s);
    EXPECT_FALSE(a.push(p.torque, out));
    ASSERT_TRUE(a.push(p.force, out));
    EXPECT_EQ(out.q15, s.q15);
    EXPECT_EQ(out.saturated, s.saturated);
    EXPECT_EQ(out.seq, seq);
  }
  EXPECT_EQ(a.samples(), 6u);
  EXPECT_EQ(a.lost(), 4u);
}
